// drivetrain.cpp: see drivetrain.h.
#include "drivetrain.h"

using namespace GiNaC;

std::vector<DriveJoint> drive_joints(const Model &m, const Mechanics &k)
{
    std::vector<DriveJoint> out;
    size_t first_phi = 3 + k.castor_q.size() + k.steer_q.size();
    for (size_t i = 0; i < m.wheels.size(); ++i) out.push_back({&m.wheels[i].spin, first_phi + i});
    for (size_t i = 0; i < m.steering.size(); ++i) out.push_back({&m.steering[i].drive, k.steer_q[i]});
    for (size_t i = 0, c = 0; i < m.wheels.size(); ++i)
        if (m.wheels[i].type == WheelType::Castor) out.push_back({&m.wheels[i].pivot, k.castor_q[c++]});
    return out;
}

bool has_drivetrain(const Model &m)
{
    for (auto &w : m.wheels)
        if (w.spin.any() || w.pivot.any()) return true;
    for (auto &s : m.steering)
        if (s.drive.any()) return true;
    return false;
}

std::vector<ex> rotor_energies(const Model &m, const Mechanics &k)
{
    std::vector<ex> T;
    for (const DriveJoint &j : drive_joints(m, k)) {
        const Motor &mo = j.drive->motor;
        if (!mo.present || mo.rotor_inertia.is_zero()) continue;
        ex rotor = mo.ratio * k.qdot[j.q];
        T.push_back((numeric(1, 2) * mo.rotor_inertia * rotor * rotor).expand());
    }
    return T;
}

const Motor *input_motor(const Model &m, const Mechanics &k, size_t input)
{
    for (const DriveJoint &j : drive_joints(m, k))
        if (j.q == k.driven_q[input] && j.drive->motor.present) return &j.drive->motor;
    return nullptr;
}

ex input_gain(const Model &m, const Mechanics &k, size_t input)
{
    const Motor *mo = input_motor(m, k, input);
    return mo ? mo->ratio * mo->k_t / mo->resistance : ex(1);
}

matrix joint_forces(const Model &m, const Mechanics &k)
{
    matrix D(k.nq(), 1);
    for (const DriveJoint &j : drive_joints(m, k)) {
        const Motor &mo = j.drive->motor;
        const Friction &f = j.drive->friction;
        const ex &w = k.qdot[j.q];
        ex d = 0;
        if (mo.present) d += mo.ratio * mo.ratio * mo.k_t * mo.k_e / mo.resistance * w;
        if (f.present) d += f.viscous * w + f.coulomb * w / sqrt(w * w + f.speed_scale * f.speed_scale);
        D(j.q, 0) = d;
    }
    return D;
}
