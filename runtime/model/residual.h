/* residual.h: how far a state is from satisfying the constraints A(q) q dot = 0.
 *
 * wheelsim integrates the reduced form, q dot = S(q) nu with A S = 0 at
 * every q, so the residual of a row is rounding, not integration error: it
 * measures whether the generated A and S agree at the state reached. */
#ifndef WS_RESIDUAL_H
#define WS_RESIDUAL_H

#include "wheel_model.h"

/* The Euclidean norm of A(q) qdot over the model's nc rows (m/s: every row
 * is a contact point's velocity), at parameters p[nparam]. */
double ws_constraint_residual(const ws_model *m, const double p[], const double q[],
                              const double qdot[]);

#endif
