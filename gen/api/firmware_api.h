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

// In the order of the header: constraint_forces, contact_forces,
// normal_loads (ground_forces.cpp); inverse_dynamics (inverse_dynamics.cpp);
// rhs_jacobian, rhs_param_jacobian (jacobians.cpp); wheel_speeds, odometry
// (odometry.cpp).
// Only the functions `build` has are derived; those they are built on
// (functions.cpp: needed_for) are in fs already.
void firmware_functions(const Model &m, const Mechanics &k, const ApiInputs &in, const FunctionSelection &build,
                        std::vector<FunctionSpec> &fs, std::vector<OmittedFunction> &omitted);

// Each group appends its functions that `build` has to fs, or a reason to omitted.
void ground_force_functions(const Model &m, const Mechanics &k, const ApiInputs &in, const FunctionSelection &build,
                            std::vector<FunctionSpec> &fs, std::vector<OmittedFunction> &omitted);
void inverse_dynamics_function(const Mechanics &k, const ApiInputs &in, std::vector<FunctionSpec> &fs,
                               std::vector<OmittedFunction> &omitted);
void jacobian_functions(const Model &m, const Mechanics &k, const ApiInputs &in, const FunctionSelection &build,
                        std::vector<FunctionSpec> &fs);
void odometry_functions(const Mechanics &k, const ApiInputs &in, const FunctionSelection &build,
                        std::vector<FunctionSpec> &fs, std::vector<OmittedFunction> &omitted);

// Shared by the groups: qdd = Sdot nu + S nudot on the constraint manifold
// (qdot = S nu), for the given nudot.
GiNaC::matrix generalised_acceleration(const Mechanics &k, const GiNaC::exvector &nudot);

#endif
