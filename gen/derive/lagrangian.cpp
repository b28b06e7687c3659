// lagrangian.cpp: see lagrangian.h.
#include "lagrangian.h"
#include "drivetrain.h"
#include "trig.h"

using namespace GiNaC;

namespace {

// The kinetic energy as one expanded term per body: the platform, each wheel,
// each steering mechanism. A body's term holds only its own coordinates.
std::vector<ex> kinetic_energy_bodies(const Model &m, Mechanics &k, const std::vector<WheelAngle> &ang, const exvector &eta)
{
    const ex half = numeric(1, 2);
    ex w = eta[2];
    std::vector<ex> T{(half * m.platform_mass * (pow(eta[0] - w * m.com_y, 2) + pow(eta[1] + w * m.com_x, 2)) +
                       half * m.platform_inertia * w * w)
                          .expand()};
    size_t castor = 0, first_phi = 3 + k.castor_q.size() + k.steer_q.size();
    for (size_t i = 0; i < m.wheels.size(); ++i) {
        const Wheel &wh = m.wheels[i];
        auto alpha = constant_angle(m, k, wh, wh.alpha, "alpha", wh.alpha_line);
        ex l = length(m, k, wh);
        ex px = (l * alpha.first).expand(), py = (l * alpha.second).expand();
        ex vx = 0, vy = 0, yaw = w;
        if (wh.type == WheelType::Castor) {
            ex betadot = k.qdot[k.castor_q[castor]];
            PlaneAngle ab = plane_angle(m, k, wh, ang[i].cb, ang[i].sb);
            // wheel centre = axis + d (sin(a+b), -cos(a+b)); it turns with beta
            px += wh.offset * ab.s;
            py -= wh.offset * ab.c;
            vx = wh.offset * ab.c * betadot;
            vy = wh.offset * ab.s * betadot;
            yaw += betadot;
            ++castor;
        } else if (wh.type == WheelType::Steerable) {
            for (size_t j = 0; j < k.steer_q.size(); ++j) yaw += ang[i].dbeta[j] * k.qdot[k.steer_q[j]];
        }
        vx += eta[0] - w * py;
        vy += eta[1] + w * px;
        ex phidot = k.qdot[first_phi + i];
        T.push_back((half * wh.mass * (vx * vx + vy * vy) + half * wh.spin_inertia * phidot * phidot +
                     half * wh.yaw_inertia * yaw * yaw)
                        .expand());
    }
    // A steering mechanism turns about a vertical axis fixed in the platform.
    for (size_t j = 0; j < m.steering.size(); ++j) {
        ex yaw = w + k.qdot[k.steer_q[j]];
        T.push_back((half * m.steering[j].inertia * yaw * yaw).expand());
    }
    return T;
}

}  // namespace

void lagrangian(const Model &m, Mechanics &k, const std::vector<WheelAngle> &ang, const exvector &eta)
{
    size_t nq = k.nq();
    exvector qd(k.qdot.begin(), k.qdot.end());
    std::vector<ex> bodies = kinetic_energy_bodies(m, k, ang, eta);
    for (const ex &t : rotor_energies(m, k)) bodies.push_back(t);
    // M and V summed over the bodies: each body's term holds few coordinates,
    // so its derivatives cost what its own terms cost, and the whole grows
    // linearly in the wheels. The sums are reduced once, entry by entry.
    matrix M(nq, nq);
    exvector V(nq, 0);
    for (const ex &t : bodies) {
        Symbols held = symbols_in(t);
        std::vector<size_t> rates, coords = varies_with(held, k.q, k.angles);
        for (size_t i = 0; i < nq; ++i)
            if (held.count(k.qdot[i])) rates.push_back(i);
        auto along_body = [&](const ex &e) {
            ex d = 0;
            for (size_t c : coords) d += partial(e, c, k.q, k.angles) * qd[c];
            return d;
        };
        for (size_t i : rates) {
            ex dT = derivative(t, k.qdot[i]), p = 0;
            for (size_t j : rates) {
                ex mij = derivative(dT, k.qdot[j]);
                if (j >= i) M(i, j) += mij;
                p += mij * k.qdot[j];
            }
            V[i] += along_body(p);
        }
        for (size_t c : coords) V[c] -= partial(t, c, k.q, k.angles);
    }
    k.M = matrix(nq, nq);
    for (size_t i = 0; i < nq; ++i)
        for (size_t j = i; j < nq; ++j) k.M(i, j) = k.M(j, i) = trig_reduce(M(i, j), k.angles);
    k.V = matrix(nq, 1);
    for (size_t i = 0; i < nq; ++i) k.V(i, 0) = trig_reduce(V[i], k.angles);
    k.B = matrix(nq, k.ntau());
    for (size_t j = 0; j < k.ntau(); ++j) k.B(k.driven_q[j], j) = input_gain(m, k, j);
    k.D = joint_forces(m, k);
}
