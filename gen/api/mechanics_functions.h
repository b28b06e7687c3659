// mechanics_functions.h: the makers of the functions printed from Mechanics
// itself: A, S, N, M, V, H, h, E, their solve, the energy, the body twist and
// the steering angles with their Jacobian (the registry in functions.cpp
// names each one's doc and what it is built on).
#ifndef GEN_MECHANICS_FUNCTIONS_H
#define GEN_MECHANICS_FUNCTIONS_H

#include "functions.h"

Made make_constraint_matrix(Derivation &d);
Made make_null_space(Derivation &d);
Made make_velocity_map(Derivation &d);
Made make_mass_matrix(Derivation &d);
Made make_bias_forces(Derivation &d);
Made make_joint_forces(Derivation &d);
Made make_reduced_mass(Derivation &d);
Made make_reduced_bias(Derivation &d);
Made make_input_map(Derivation &d);
Made make_dynamics(Derivation &d);
Made make_rhs(Derivation &d);
Made make_kinetic_energy(Derivation &d);
Made make_body_twist(Derivation &d);
Made make_steering_angles(Derivation &d);
Made make_steering_jacobian(Derivation &d);

#endif
