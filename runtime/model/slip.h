/* slip.h: the friction a motion requires of each wheel, from the generated
 * contact forces and normal loads (see generated/<name>.h). */
#ifndef WS_SLIP_H
#define WS_SLIP_H

#include "wheel_model.h"

/* mu[nwheel] = |F_w| / N_w at the state x under the torques tau, with the
 * horizontal ground force F_w of contact_forces (the minimum-norm share where
 * the constraints are dependent) and the vertical load N_w of normal_loads at
 * the nudot of rhs. A wheel with N_w <= 0 would lift: its mu is +infinity.
 * Returns 0, or -1 if the model has no contact_forces or normal_loads. */
int ws_slip_friction(const ws_model *m, const double p[], const double x[], const double tau[],
                     double mu[]);

/* The name of wheel w, as the model file gives it. */
const char *ws_wheel_name(const ws_model *m, int w);

#endif
