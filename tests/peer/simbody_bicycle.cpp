/* simbody_bicycle.cpp: the bicycle of tests/models/bicycle_peer.toml (Campion
 * class (1,1)) built from bodies and joints in Simbody, to cross-check wheelsim
 * on a steered robot. It shares no code with wheelgen or the runtime: only the
 * parameter values and the model's state convention are common.
 *
 * Frames. Simbody's ground is the world frame with z up, the ground plane
 * z = 0. The platform frame is the model's body frame: origin at the rear
 * wheel's centre, x forward. A Planar mobilizer between ground and platform
 * has q = (theta, x, y), exactly the model's posture. The mass centre sits at
 * (b, 0) with yaw inertia I_z about it.
 *
 * Wheels. Each wheel is a rigid disc (spin inertia I_w about its axle, I_d
 * about its diameters, mass m_w) on a Pin whose angle is the model's phi with
 * the model's sign: rolling is (velocity of the wheel centre along the
 * rolling direction e) + r phi_dot = 0, which holds for a spin axis a with
 * a x z_up = -e. Both wheels roll along their carrier's +x, so both spin
 * about its -y. The rear wheel's carrier is the platform.
 *
 * Steering. A fork on a Pin about the vertical through (Lw, 0), whose angle is
 * the model's delta (the front wheel's beta = delta - pi/2 makes its rolling
 * direction the fork's +x). It carries the front wheel at its axis. The
 * steering assembly's inertia J_s about that axis turns at theta dot + delta
 * dot, as the front wheel's vertical diameter does; Simbody refuses a body
 * with inertia and no mass, so the fork is massless and J_s is added to both
 * diametral moments of the front wheel, whose vertical one it then is
 * whatever the spin angle: the same energy 1/2 J_s (theta dot + delta dot)^2.
 *
 * Constraints (Constraint::NoSlip1D): rolling at each contact point along the
 * rolling direction, and lateral no-slip at each wheel centre, a material
 * point of the carrier, so that both rows are exact (see simbody_hilare.cpp).
 *
 * Inputs: generalized forces on the rear wheel's pin (tau_rear) and
 * on the fork's pin (tau_delta), the generalized forces on phi_rear and delta.
 *
 * Output: x y theta delta phi_rear phi_front v ddelta T at the final time, v
 * the forward speed of the rear axle along body +x. The command line is
 * peer_common's. */
#include "peer_common.h"

#include <cmath>

using namespace SimTK;

namespace {

enum { P_MC, P_IZ, P_B, P_LW, P_R, P_MW, P_IW, P_ID, P_JS, NPARAM };

class Bicycle : public peer::Robot {
public:
    MobilizedBody::Planar platform;
    MobilizedBody::Pin fork, rear, front;

    const char *prog() const override { return "simbody_bicycle"; }
    const std::vector<std::string> &param_names() const override
    {
        static const std::vector<std::string> names = {"m_c", "I_z", "b", "Lw", "r", "m_w", "I_w", "I_d", "J_s"};
        return names;
    }
    void params_default(double p[]) const override
    {
        p[P_MC] = 60;
        p[P_IZ] = 8;
        p[P_B] = 0.45;
        p[P_LW] = 1.05;
        p[P_R] = 0.34;
        p[P_MW] = 1.8;
        p[P_IW] = p[P_MW] * p[P_R] * p[P_R];
        p[P_ID] = 0.5 * p[P_MW] * p[P_R] * p[P_R];
        p[P_JS] = 0.05;
    }
    /* q = [x y theta delta phi_rear phi_front], nu = [v ddelta]. */
    int nq() const override { return 6; }
    int nnu() const override { return 2; }
    int ntau() const override { return 2; }
    const std::vector<std::string> &tau_names() const override
    {
        static const std::vector<std::string> names = {"tau_rear", "tau_delta"};
        return names;
    }
    std::vector<const MobilizedBody *> driven() const override { return {&rear, &fork}; }

    /* Simbody needs positive masses and inertias that a rigid body can have
     * (the wheel's I_w <= 2 I_d, a hoop's limit; Simbody allows rounding). */
    void check_params(const double p[]) const override
    {
        for (int i : {P_MC, P_IZ, P_LW, P_R, P_MW, P_IW, P_ID})
            if (!(p[i] > 0))
                throw peer::UsageError{"--param: " + param_names()[i] + " must be positive for Simbody"};
        if (!(p[P_JS] >= 0))
            throw peer::UsageError{"--param: J_s must not be negative"};
        if (!Inertia::isValidInertiaMatrix(SymMat33(p[P_ID], 0, p[P_ID], 0, 0, p[P_IW])))
            throw peer::UsageError{"--param: wheel inertia is not physical: need I_w <= 2*I_d"};
    }

    void build(const double p[]) override
    {
        const double r = p[P_R];
        MobilizedBody &ground = matter.Ground();
        const Vec3 com(p[P_B], 0, 0);
        /* Only the yaw inertia acts under a Planar mobilizer; the other two
         * moments make a flat disc, a valid inertia. MassProperties takes
         * the inertia about the body origin. */
        const Inertia about_com(p[P_IZ] / 2, p[P_IZ] / 2, p[P_IZ]);
        platform = MobilizedBody::Planar(ground, Transform(),
            Body::Rigid(MassProperties(p[P_MC], com, about_com.shiftFromMassCenter(com, p[P_MC]))), Transform());
        fork = MobilizedBody::Pin(platform, Transform(Vec3(p[P_LW], 0, 0)), Body::Massless(), Transform());
        auto wheel = [&](double diametral) {
            return Body::Rigid(MassProperties(p[P_MW], Vec3(0), Inertia(diametral, diametral, p[P_IW])));
        };
        const Transform spin_minus_y(Rotation(UnitVec3(0, -1, 0), ZAxis), Vec3(0, 0, r));
        rear = MobilizedBody::Pin(platform, spin_minus_y, wheel(p[P_ID]), Transform());
        front = MobilizedBody::Pin(fork, spin_minus_y, wheel(p[P_ID] + p[P_JS]), Transform());

        /* Rolling, at the contact points below each centre. */
        Constraint::NoSlip1D(platform, Vec3(0), UnitVec3(1, 0, 0), ground, rear);
        Constraint::NoSlip1D(fork, Vec3(0), UnitVec3(1, 0, 0), ground, front);
        /* Lateral no-slip, at the wheel centres on the carrying bodies. */
        Constraint::NoSlip1D(platform, Vec3(0, 0, r), UnitVec3(0, 1, 0), ground, platform);
        Constraint::NoSlip1D(fork, Vec3(0, 0, r), UnitVec3(0, 1, 0), ground, fork);

        lw_ = p[P_LW];
    }

    /* The platform's speeds from v and delta (omega = v tan(delta) / Lw, the
     * rear wheel's lateral row), the fork's from ddelta; the wheel speeds are
     * the dependent ones. */
    void set_known(State &s, const double x0[]) const override
    {
        const double theta = x0[2], delta = x0[3], v = x0[6];
        platform.setQ(s, Vec3(theta, x0[0], x0[1]));
        fork.setQ(s, delta);
        rear.setQ(s, x0[4]);
        front.setQ(s, x0[5]);
        platform.setU(s, Vec3(v * std::tan(delta) / lw_, v * std::cos(theta), v * std::sin(theta)));
        fork.setU(s, x0[7]);
    }
    bool known_u(const State &s, int j) const override
    {
        const int p0 = platform.getFirstUIndex(s), f0 = fork.getFirstUIndex(s);
        return (j >= p0 && j < p0 + platform.getNumU(s)) || j == f0;
    }

    void model_state(const State &s, double x[], double qdot[]) const override
    {
        const Vec3 &q = platform.getQ(s), &u = platform.getU(s);
        const double theta = q[0];
        const double mq[6] = {q[1], q[2], theta, fork.getAngle(s), rear.getAngle(s), front.getAngle(s)};
        const double mu[6] = {u[1], u[2], u[0], fork.getRate(s), rear.getRate(s), front.getRate(s)};
        for (int i = 0; i < 6; i++) {
            x[i] = mq[i];
            qdot[i] = mu[i];
        }
        x[6] = std::cos(theta) * mu[0] + std::sin(theta) * mu[1];
        x[7] = mu[3];
    }

private:
    double lw_ = 1;
};

} // namespace

int main(int argc, char **argv)
{
    Bicycle b;
    return peer::main(b, argc, argv);
}
