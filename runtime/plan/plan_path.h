/* plan_path.h: the flat planner's geometric path p(s), s in [0, 1], per
 * axis of the world plane, and its derivatives in s (see plan.h).
 *
 * The default is De Luca, Oriolo and Vendittelli's cubic, whose end
 * tangents are k f(theta); its curvature at the ends is whatever the poses
 * make it, so a car starts and ends the plan steered. With straight ends it
 * is the quintic Hermite curve with the same end points and tangents and
 * p'' = 0 at both ends: the curvature, and with it a car's steering, is 0
 * at the start and at the goal. */
#ifndef WS_PLAN_PATH_H
#define WS_PLAN_PATH_H

#include "plan.h"

/* Set the path's coefficients in pl from the flat point's start ci and goal
 * cf, the forward axes fi and ff in the world, the gain k and
 * pl->straight_ends. */
void ws_plan_path_init(ws_plan *pl, const double ci[2], const double cf[2], const double fi[2],
                       const double ff[2], double k);

/* p(s) and its first four derivatives with respect to s, world axis i. */
void ws_plan_path(const ws_plan *pl, int i, double s, double d[5]);

#endif
