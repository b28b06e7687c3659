// lagrangian.h: the Lagrangian form M qdd + V = B tau - A^T lambda of the
// mechanics: the kinetic energy of each body, its Hessian M in qdot, the
// Coriolis and centrifugal forces V, and the input map B.
#ifndef GEN_LAGRANGIAN_H
#define GEN_LAGRANGIAN_H

#include "mechanics.h"
#include "model.h"
#include "wheel_angles.h"

#include <ginac/ginac.h>
#include <vector>

// k.M, k.V and k.B, given k's coordinates and inputs, each wheel's angles and
// the body twist eta in qdot.
void lagrangian(const Model &m, Mechanics &k, const std::vector<WheelAngle> &ang, const GiNaC::exvector &eta);

#endif
