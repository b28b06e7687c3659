/* simbody_hilare.cpp: HILARE built from bodies and joints in Simbody, an
 * independent multibody engine, to cross-check wheelsim and to time
 * against it (scripts/bench). It shares no code with wheelgen or the runtime: only
 * the parameter values and the paper's state convention are common.
 *
 * Frames. Simbody's ground is the world frame with z up; the ground plane is
 * z = 0. The platform frame is the paper's body frame: x along the axle (right
 * wheel at +x), y forward, origin at C, the mass centre. A Planar mobilizer
 * between ground and platform has q = (theta, x, y): a rotation about z, then
 * translations along world x and y, which are exactly the paper's theta, x_c,
 * y_c (its T(theta) rotates body axes by +theta about z). Its speeds are the
 * time derivatives of those q.
 *
 * Wheels. Each wheel is a rigid disc on a Pin whose z axis is chosen so that
 * the pin angle is the paper's phi with the paper's sign: rolling requires
 * (velocity of the wheel centre along the rolling direction e) + r phi_dot = 0,
 * which holds for a spin axis a with a x z_up = -e. So the right wheel spins
 * about body +x, the left about body -x (both roll along +y), and the castor
 * wheel about fork -y (it rolls along fork +x).
 *
 * Castor. A massless fork on a Pin about the vertical at (0, -L) with angle
 * beta3. Fork x points from the wheel centre to the steering axis, so the wheel
 * centre sits at fork (-d, 0), i.e. at axis - d (cos beta3, sin beta3) in the
 * body frame, as wheelgen places it (gen/derive/mechanics.cpp). Massless is fine: the fork always carries the
 * castor wheel (mass m_w, yaw inertia I_d), so the articulated inertia about
 * the steering axis, I_d + m_w d^2, is positive.
 *
 * Constraints (Constraint::NoSlip1D; it differentiates the velocity of the
 * *material* point coincident with the contact point, which is exact only for
 * a point fixed in the moving body):
 *   - rolling at each contact point, case = the body carrying the wheel, along
 *     the rolling direction. The wheel's material point slides round the rim,
 *     but the resulting acceleration error is lateral and vertical only, never
 *     along the rolling direction, so the rolling row is exact;
 *   - lateral no-slip at each wheel centre, on the body that carries the wheel
 *     (platform for the fixed wheels, fork for the castor): that point is
 *     material, so the row is exact. At the contact point it would not be, and
 *     free motion would lose energy.
 * The two fixed wheels' lateral rows are identical (eq. 11 rows 4 and 5);
 * Simbody's multiplier solve is rank-revealing, so the redundancy is kept as
 * in the paper.
 *
 * Inputs: generalized forces (constant, or replayed) on the right and left pins, so the
 * generalised force on phi1 and phi2 is +tau, as in the paper's B.
 *
 * Output (stdout, one line, %.17g): x y theta beta3 phi1 phi2 phi3 v omega T
 * at the final time, where v is the forward speed along body +y, omega =
 * theta dot and T the kinetic energy. The command line is peer_common's. */

#include "peer_common.h"

#include <cmath>

using namespace SimTK;

namespace {

/* HILARE's parameters in model-file order, with the model's defaults. Each
 * --param sets one value; nothing is re-derived from the others (wheelsim
 * recomputes its derived ones; the test passes the peer every value). */
enum { P_MC, P_IC, P_MW, P_IW, P_ID, P_R, P_L, P_D, NPARAM };

/* An axisymmetric wheel: spin inertia I_w about its frame's z (the axle) and
 * I_d about both diameters, so its inertia about the vertical is I_d whatever
 * its spin angle. Mass m_w at the centre. */
Body::Rigid wheel_body(const double p[])
{
    return Body::Rigid(MassProperties(p[P_MW], Vec3(0), Inertia(p[P_ID], p[P_ID], p[P_IW])));
}

/* A pin at `centre` of `parent` spinning about `axle` (parent frame). */
MobilizedBody::Pin wheel_pin(MobilizedBody &parent, const Vec3 &centre, const UnitVec3 &axle, const double p[])
{
    return MobilizedBody::Pin(parent, Transform(Rotation(axle, ZAxis), centre), wheel_body(p), Transform());
}

class Hilare : public peer::Robot {
public:
    MobilizedBody::Planar platform;
    MobilizedBody::Pin fork, right, left, castor;

    const char *prog() const override { return "simbody_hilare"; }
    const std::vector<std::string> &param_names() const override
    {
        static const std::vector<std::string> names = {"m_c", "I_c", "m_w", "I_w", "I_d", "r", "L", "d"};
        return names;
    }
    void params_default(double p[]) const override
    {
        p[P_MC] = 94.0;
        p[P_IC] = 0.5 * 94.0 * 0.25 * 0.25;
        p[P_MW] = 5.2;
        p[P_R] = 0.08;
        p[P_IW] = 0.5 * p[P_MW] * p[P_R] * p[P_R];
        p[P_ID] = 0.25 * p[P_MW] * p[P_R] * p[P_R];
        p[P_L] = 0.13;
        p[P_D] = 0.1;
    }
    /* The paper's state: q = [x y theta beta3 phi1 phi2 phi3], nu = [v omega]. */
    int nq() const override { return 7; }
    int nnu() const override { return 2; }
    int ntau() const override { return 2; }
    const std::vector<std::string> &tau_names() const override
    {
        static const std::vector<std::string> names = {"tau_right", "tau_left"};
        return names;
    }
    std::vector<const MobilizedBody *> driven() const override { return {&right, &left}; }

    /* Simbody needs a non-singular mass matrix and physically valid inertias,
     * so every parameter must be positive and the wheel (spin I_w, transverse
     * I_d) must satisfy the triangle inequality I_w <= 2 I_d. */
    void check_params(const double p[]) const override
    {
        for (int i = 0; i < NPARAM; i++)
            if (!(p[i] > 0))
                throw peer::UsageError{"--param: " + param_names()[i] + " must be positive for Simbody"};
        if (!Inertia::isValidInertiaMatrix(SymMat33(p[P_ID], 0, p[P_ID], 0, 0, p[P_IW])))
            throw peer::UsageError{"--param: wheel inertia is not physical: need I_w <= 2*I_d"};
    }

    void build(const double p[]) override
    {
        const double r = p[P_R], L = p[P_L], d = p[P_D];
        MobilizedBody &ground = matter.Ground();

        /* Platform: mass m_c at C. Only the yaw inertia I_c acts under a
         * Planar mobilizer; the other two moments make a flat disc, a valid
         * inertia. */
        platform = MobilizedBody::Planar(ground, Transform(),
            Body::Rigid(MassProperties(p[P_MC], Vec3(0), Inertia(p[P_IC] / 2, p[P_IC] / 2, p[P_IC]))), Transform());

        right = wheel_pin(platform, Vec3(L, 0, r), UnitVec3(1, 0, 0), p);
        left = wheel_pin(platform, Vec3(-L, 0, r), UnitVec3(-1, 0, 0), p);
        fork = MobilizedBody::Pin(platform, Transform(Vec3(0, -L, 0)), Body::Massless(), Transform());
        castor = wheel_pin(fork, Vec3(-d, 0, r), UnitVec3(0, -1, 0), p);

        /* Rolling, at the contact points below each centre. */
        Constraint::NoSlip1D(platform, Vec3(L, 0, 0), UnitVec3(0, 1, 0), ground, right);
        Constraint::NoSlip1D(platform, Vec3(-L, 0, 0), UnitVec3(0, 1, 0), ground, left);
        Constraint::NoSlip1D(fork, Vec3(-d, 0, 0), UnitVec3(1, 0, 0), ground, castor);
        /* Lateral no-slip, at the wheel centres on the carrying bodies. */
        Constraint::NoSlip1D(platform, Vec3(L, 0, r), UnitVec3(1, 0, 0), ground, platform);
        Constraint::NoSlip1D(platform, Vec3(-L, 0, r), UnitVec3(1, 0, 0), ground, platform);
        Constraint::NoSlip1D(fork, Vec3(-d, 0, r), UnitVec3(0, 1, 0), ground, fork);

    }

    /* The platform's speeds from (v, omega); the fork and wheel speeds are
     * the dependent ones. */
    void set_known(State &s, const double x0[]) const override
    {
        const double theta = x0[2], v = x0[7], omega = x0[8];
        platform.setQ(s, Vec3(theta, x0[0], x0[1]));
        fork.setQ(s, x0[3]);
        right.setQ(s, x0[4]);
        left.setQ(s, x0[5]);
        castor.setQ(s, x0[6]);
        platform.setU(s, Vec3(omega, -v * std::sin(theta), v * std::cos(theta)));
    }
    bool known_u(const State &s, int j) const override
    {
        const int p0 = platform.getFirstUIndex(s);
        return j >= p0 && j < p0 + platform.getNumU(s);
    }

    void model_state(const State &s, double x[], double qdot[]) const override
    {
        const Vec3 &q = platform.getQ(s), &u = platform.getU(s);
        const double theta = q[0];
        const double pq[7] = {q[1], q[2], theta, fork.getAngle(s), right.getAngle(s), left.getAngle(s),
                              castor.getAngle(s)};
        const double pu[7] = {u[1], u[2], u[0], fork.getRate(s), right.getRate(s), left.getRate(s),
                              castor.getRate(s)};
        for (int i = 0; i < 7; i++) {
            x[i] = pq[i];
            qdot[i] = pu[i];
        }
        x[7] = -std::sin(theta) * pu[0] + std::cos(theta) * pu[1]; /* forward speed along body +y */
        x[8] = pu[2];
    }
};

} // namespace

int main(int argc, char **argv)
{
    Hilare h;
    return peer::main(h, argc, argv);
}
