/* torque_law.c: the calls every torque law shares (see torque_law.h). */
#include "torque_law.h"

#include <stddef.h>

const double *ws_torque_law_pose(const ws_torque_law *law, double t, double pose[3])
{
    if (!law->reference_pose)
        return NULL;
    law->reference_pose(law->ctx, t, pose);
    return pose;
}

void ws_torque_law_free(ws_torque_law *law)
{
    static const ws_torque_law none = { 0 };
    if (law->free)
        law->free(law->ctx);
    *law = none;
}
