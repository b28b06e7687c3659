// drivetrain.h: the joints' gearmotors and friction in the mechanics. A motor
// adds its rotor's kinetic energy 1/2 J_m (n qdot_j)^2 to the Lagrangian and
// turns the joint's input into a voltage u_j: the current is algebraic,
// i_j = (u_j - k_e n qdot_j) / R, and the joint's generalised force is
// n k_t i_j = (n k_t / R) u_j - (n^2 k_t k_e / R) qdot_j. The first term is
// column j of B, the second a joint force in D, where friction adds
// b qdot_j + c qdot_j / sqrt(qdot_j^2 + s^2).
#ifndef GEN_DRIVETRAIN_H
#define GEN_DRIVETRAIN_H

#include "mechanics.h"
#include "model.h"

#include <ginac/ginac.h>
#include <vector>

// One joint of q with a Drive, in the order of k's inputs: the wheels'
// spins, the steering coordinates, the castors' steering angles.
struct DriveJoint {
    const Drive *drive;
    size_t q;
};
std::vector<DriveJoint> drive_joints(const Model &m, const Mechanics &k);

// Whether any joint of m has a motor or friction.
bool has_drivetrain(const Model &m);

// The rotors' kinetic energies, one term per motor.
std::vector<GiNaC::ex> rotor_energies(const Model &m, const Mechanics &k);

// The motor on input's joint, or nullptr (a torque input).
const Motor *input_motor(const Model &m, const Mechanics &k, size_t input);

// The entry of B of an input on its joint: n k_t / R with a motor, else 1.
GiNaC::ex input_gain(const Model &m, const Mechanics &k, size_t input);

// D (nq x 1, in qdot): each joint's friction and motor back-EMF force, on
// the left of M qdd + V + D = B tau - A^T lambda; zero without any.
GiNaC::matrix joint_forces(const Model &m, const Mechanics &k);

#endif
