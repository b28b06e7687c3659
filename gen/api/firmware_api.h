// firmware_api.h: the functions a firmware needs beside the forward dynamics:
// wheel-ground forces and loads, inverse dynamics, Jacobians, wheel speeds
// and odometry. Each group is derived in its own file from the general
// quantities of Mechanics (A and its row map, S, M, V, B, H, h, E), so that
// any wheel type with Campion rows gets them.
#ifndef GEN_FIRMWARE_API_H
#define GEN_FIRMWARE_API_H

#include "functions.h"
#include "mechanics.h"
#include "model.h"

#include <string>
#include <vector>

// The makers of the firmware API (the registry in functions.cpp names each
// one's doc and what it is built on): constraint_forces, contact_forces,
// normal_loads (ground_forces.cpp); inverse_dynamics (inverse_dynamics.cpp);
// rhs_jacobian, rhs_param_jacobian (jacobians.cpp); wheel_speeds, odometry
// (odometry.cpp).
Made make_constraint_forces(Derivation &d);
Made make_contact_forces(Derivation &d);
Made make_normal_loads(Derivation &d);
Made make_inverse_dynamics(Derivation &d);
Made make_rhs_jacobian(Derivation &d);
Made make_rhs_param_jacobian(Derivation &d);
Made make_wheel_speeds(Derivation &d);
Made make_odometry(Derivation &d);

// Shared by the groups: qdd = Sdot nu + S nudot on the constraint manifold
// (qdot = S nu), for the given nudot.
GiNaC::matrix generalised_acceleration(const Mechanics &k, const GiNaC::exvector &nudot);

#endif
