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
 * body frame, as wheelgen places it (gen/mechanics.cpp). Massless is fine: the fork always carries the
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
 * Inputs: Force::MobilityConstantForce on the right and left pins, so the
 * generalised force on phi1 and phi2 is +tau, as in the paper's B.
 *
 * Output (stdout, one line, %.17g): x y theta beta3 phi1 phi2 phi3 v omega T
 * at the final time, where v is the forward speed along body +y, omega =
 * theta dot and T the kinetic energy. --stats adds a line on stderr. */

#include <Simbody.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>

using namespace SimTK;

namespace {

const char *const PROG = "simbody_hilare";

/* ------------------------------------------------------------------------ */
/* Parameters and options                                                    */
/* ------------------------------------------------------------------------ */

/* HILARE's parameters in model-file order, with the model's defaults. Each
 * --param sets one value; nothing is re-derived from the others, as in
 * wheelsim's flat parameter vector. */
const int NPARAM = 8;
const char *const PARAM_NAMES[NPARAM] = {"m_c", "I_c", "m_w", "I_w", "I_d", "r", "L", "d"};
enum { P_MC, P_IC, P_MW, P_IW, P_ID, P_R, P_L, P_D };

void params_default(double p[NPARAM])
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
const int NX = 9;

enum Method { MERSON, FELDBERG, RK3 };

struct Options {
    double p[NPARAM];
    double x0[NX] = {0, 0, 0, Pi / 2, 0, 0, 0, 0, 0};  /* castor trailing, at rest */
    double tau[2] = {0, 0};
    double duration = 1.0;
    double accuracy = 1e-10;
    Method method = MERSON;
    bool stats = false;
    bool qdot_only = false;
};

const char *const USAGE =
    "usage: simbody_hilare [--param NAME=VALUE]... [--init x,y,theta,beta3,phi1,phi2,phi3,v,omega]\n"
    "                      [--torque TAU_RIGHT,TAU_LEFT] [--duration T] [--accuracy A]\n"
    "                      [--integrator merson|feldberg|rk3] [--stats] [--qdot]\n"
    "  Simulates HILARE in Simbody and prints the final x y theta beta3 phi1 phi2 phi3 v omega T.\n"
    "  --qdot prints the initial qdot (paper order) instead and does not integrate.\n"
    "  --stats prints steps, realizations, initial energy and wall time on stderr.\n"
    "  Parameters (defaults): m_c=94 I_c=2.9375 m_w=5.2 I_w=0.5*m_w*r^2 I_d=0.25*m_w*r^2\n"
    "  r=0.08 L=0.13 d=0.1; each --param sets one value only.\n";

/* Thrown for bad command-line input; main reports it and exits 2. */
struct UsageError {
    std::string msg;
};

double parse_number(const char *opt, const char *text)
{
    char *end = nullptr;
    errno = 0;
    const double v = std::strtod(text, &end);
    if (end == text || *end != '\0' || errno == ERANGE || !std::isfinite(v))
        throw UsageError{std::string(opt) + ": not a finite number: '" + text + "'"};
    return v;
}

double parse_positive(const char *opt, const char *text)
{
    const double v = parse_number(opt, text);
    if (!(v > 0))
        throw UsageError{std::string(opt) + ": must be positive: '" + text + "'"};
    return v;
}

/* A comma-separated list of exactly n finite numbers. */
void parse_list(const char *opt, const char *text, int n, double out[])
{
    std::string s(text);
    int k = 0;
    size_t start = 0;
    for (;;) {
        const size_t comma = s.find(',', start);
        const std::string item = s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        if (k == n)
            throw UsageError{std::string(opt) + ": expected " + std::to_string(n) + " values, got more"};
        out[k++] = parse_number(opt, item.c_str());
        if (comma == std::string::npos)
            break;
        start = comma + 1;
    }
    if (k != n)
        throw UsageError{std::string(opt) + ": expected " + std::to_string(n) + " values, got " + std::to_string(k)};
}

void parse_param(const char *text, double p[NPARAM])
{
    const char *eq = std::strchr(text, '=');
    if (!eq)
        throw UsageError{std::string("--param: expected NAME=VALUE: '") + text + "'"};
    const std::string name(text, eq - text);
    for (int i = 0; i < NPARAM; i++) {
        if (name == PARAM_NAMES[i]) {
            p[i] = parse_number("--param", eq + 1);
            return;
        }
    }
    throw UsageError{"--param: unknown parameter '" + name + "' (m_c I_c m_w I_w I_d r L d)"};
}

/* Simbody needs a non-singular mass matrix and physically valid inertias, so
 * every parameter must be positive and the wheel (spin I_w, transverse I_d)
 * must satisfy the triangle inequality I_w <= 2 I_d. */
void check_params(const double p[NPARAM])
{
    for (int i = 0; i < NPARAM; i++)
        if (!(p[i] > 0))
            throw UsageError{std::string("--param: ") + PARAM_NAMES[i] + " must be positive for Simbody"};
    if (!Inertia::isValidInertiaMatrix(SymMat33(p[P_ID], 0, p[P_ID], 0, 0, p[P_IW])))
        throw UsageError{"--param: wheel inertia is not physical: need I_w <= 2*I_d"};
}

Options parse_args(int argc, char **argv)
{
    Options o;
    params_default(o.p);
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const bool has_value = i + 1 < argc;
        auto value = [&]() -> const char * {
            if (!has_value)
                throw UsageError{std::string(a) + ": missing value"};
            return argv[++i];
        };
        if (!std::strcmp(a, "--param"))
            parse_param(value(), o.p);
        else if (!std::strcmp(a, "--init"))
            parse_list(a, value(), NX, o.x0);
        else if (!std::strcmp(a, "--torque"))
            parse_list(a, value(), 2, o.tau);
        else if (!std::strcmp(a, "--duration"))
            o.duration = parse_positive(a, value());
        else if (!std::strcmp(a, "--accuracy"))
            o.accuracy = parse_positive(a, value());
        else if (!std::strcmp(a, "--integrator")) {
            const char *m = value();
            if (!std::strcmp(m, "merson")) o.method = MERSON;
            else if (!std::strcmp(m, "feldberg")) o.method = FELDBERG;
            else if (!std::strcmp(m, "rk3")) o.method = RK3;
            else throw UsageError{std::string("--integrator: unknown method '") + m + "'"};
        } else if (!std::strcmp(a, "--stats"))
            o.stats = true;
        else if (!std::strcmp(a, "--qdot"))
            o.qdot_only = true;
        else if (!std::strcmp(a, "--help") || !std::strcmp(a, "-h")) {
            std::fputs(USAGE, stdout);
            std::exit(0);
        } else
            throw UsageError{std::string("unknown option '") + a + "' (try --help)"};
    }
    check_params(o.p);
    return o;
}

/* ------------------------------------------------------------------------ */
/* The multibody model                                                       */
/* ------------------------------------------------------------------------ */

struct Hilare {
    MultibodySystem system;
    SimbodyMatterSubsystem matter;
    GeneralForceSubsystem forces;
    MobilizedBody::Planar platform;
    MobilizedBody::Pin fork, right, left, castor;

    Hilare() : matter(system), forces(system) {}
};

/* An axisymmetric wheel: spin inertia I_w about its frame's z (the axle) and
 * I_d about both diameters, so its inertia about the vertical is I_d whatever
 * its spin angle. Mass m_w at the centre. */
Body::Rigid wheel_body(const double p[NPARAM])
{
    return Body::Rigid(MassProperties(p[P_MW], Vec3(0), Inertia(p[P_ID], p[P_ID], p[P_IW])));
}

/* A pin at `centre` of `parent` spinning about `axle` (parent frame). */
MobilizedBody::Pin wheel_pin(MobilizedBody &parent, const Vec3 &centre, const UnitVec3 &axle, const double p[NPARAM])
{
    return MobilizedBody::Pin(parent, Transform(Rotation(axle, ZAxis), centre), wheel_body(p), Transform());
}

void build(Hilare &h, const double p[NPARAM], const double tau[2])
{
    const double r = p[P_R], L = p[P_L], d = p[P_D];
    MobilizedBody &ground = h.matter.Ground();

    /* Platform: mass m_c at C. Only the yaw inertia I_c acts under a Planar
     * mobilizer; the other two moments make a flat disc, a valid inertia. */
    h.platform = MobilizedBody::Planar(ground, Transform(),
        Body::Rigid(MassProperties(p[P_MC], Vec3(0), Inertia(p[P_IC] / 2, p[P_IC] / 2, p[P_IC]))), Transform());

    h.right = wheel_pin(h.platform, Vec3(L, 0, r), UnitVec3(1, 0, 0), p);
    h.left = wheel_pin(h.platform, Vec3(-L, 0, r), UnitVec3(-1, 0, 0), p);
    h.fork = MobilizedBody::Pin(h.platform, Transform(Vec3(0, -L, 0)), Body::Massless(), Transform());
    h.castor = wheel_pin(h.fork, Vec3(-d, 0, r), UnitVec3(0, -1, 0), p);

    /* Rolling, at the contact points below each centre. */
    Constraint::NoSlip1D(h.platform, Vec3(L, 0, 0), UnitVec3(0, 1, 0), ground, h.right);
    Constraint::NoSlip1D(h.platform, Vec3(-L, 0, 0), UnitVec3(0, 1, 0), ground, h.left);
    Constraint::NoSlip1D(h.fork, Vec3(-d, 0, 0), UnitVec3(1, 0, 0), ground, h.castor);
    /* Lateral no-slip, at the wheel centres on the carrying bodies. */
    Constraint::NoSlip1D(h.platform, Vec3(L, 0, r), UnitVec3(1, 0, 0), ground, h.platform);
    Constraint::NoSlip1D(h.platform, Vec3(-L, 0, r), UnitVec3(1, 0, 0), ground, h.platform);
    Constraint::NoSlip1D(h.fork, Vec3(-d, 0, r), UnitVec3(0, 1, 0), ground, h.fork);

    Force::MobilityConstantForce(h.forces, h.right, 0, tau[0]);
    Force::MobilityConstantForce(h.forces, h.left, 0, tau[1]);

    h.system.realizeTopology();
}

/* Set q from the paper's state, the platform's speeds from (v, omega), and the
 * fork and wheel speeds from Simbody's own constraint Jacobian G: with the
 * platform columns moved to the right, G_rest u_rest = -G_platform u_platform
 * has a unique solution (four unknowns, rank four). So Simbody, not the
 * paper's S, decides the wheel speeds; the test compares them with eq. 12. */
void set_initial_state(const Hilare &h, State &s, const double x0[NX])
{
    const double theta = x0[2], v = x0[7], omega = x0[8];
    h.platform.setQ(s, Vec3(theta, x0[0], x0[1]));
    h.fork.setQ(s, x0[3]);
    h.right.setQ(s, x0[4]);
    h.left.setQ(s, x0[5]);
    h.castor.setQ(s, x0[6]);
    s.updU() = 0;
    h.platform.setU(s, Vec3(omega, -v * std::sin(theta), v * std::cos(theta)));
    h.system.realize(s, Stage::Velocity);

    Matrix G;
    h.matter.calcG(s, G);
    const int nu = s.getNU(), m = G.nrow();
    const int p0 = h.platform.getFirstUIndex(s), np = h.platform.getNumU(s);
    Matrix G_rest(m, nu - np);
    Vector rhs(m, 0.0);
    for (int j = 0, k = 0; j < nu; j++) {
        if (j >= p0 && j < p0 + np)
            rhs -= G.col(j) * s.getU()[j];
        else
            G_rest.updCol(k++) = G.col(j);
    }
    FactorQTZ qtz(G_rest);
    if (qtz.getRank() != nu - np)
        throw std::runtime_error("constraint Jacobian: wheel and fork speeds are not determined");
    Vector u_rest;
    qtz.solve(rhs, u_rest);
    for (int j = 0, k = 0; j < nu; j++)
        if (!(j >= p0 && j < p0 + np))
            s.updU()[j] = u_rest[k++];
    h.system.realize(s, Stage::Velocity);
}

/* The paper's state and q dot from a Simbody state realized to Velocity. */
void paper_state(const Hilare &h, const State &s, double x[NX], double qdot[7])
{
    const Vec3 &q = h.platform.getQ(s), &u = h.platform.getU(s);
    const double theta = q[0];
    const double pq[7] = {q[1], q[2], theta, h.fork.getAngle(s), h.right.getAngle(s), h.left.getAngle(s),
                          h.castor.getAngle(s)};
    const double pu[7] = {u[1], u[2], u[0], h.fork.getRate(s), h.right.getRate(s), h.left.getRate(s),
                          h.castor.getRate(s)};
    for (int i = 0; i < 7; i++) {
        x[i] = pq[i];
        qdot[i] = pu[i];
    }
    x[7] = -std::sin(theta) * pu[0] + std::cos(theta) * pu[1]; /* forward speed along body +y */
    x[8] = pu[2];
}

std::unique_ptr<Integrator> make_integrator(const Hilare &h, Method m)
{
    switch (m) {
    case FELDBERG: return std::unique_ptr<Integrator>(new RungeKuttaFeldbergIntegrator(h.system));
    case RK3: return std::unique_ptr<Integrator>(new RungeKutta3Integrator(h.system));
    case MERSON: break;
    }
    return std::unique_ptr<Integrator>(new RungeKuttaMersonIntegrator(h.system));
}

void print_row(const double *v, int n)
{
    for (int i = 0; i < n; i++)
        std::printf("%s%.17g", i ? " " : "", v[i]);
    std::printf("\n");
}

int run(const Options &o)
{
    Hilare h;
    build(h, o.p, o.tau);
    State s = h.system.getDefaultState();
    set_initial_state(h, s, o.x0);

    double x[NX], qdot[7];
    if (o.qdot_only) {
        paper_state(h, s, x, qdot);
        print_row(qdot, 7);
        return 0;
    }
    const double T0 = h.system.calcKineticEnergy(s);

    /* Stop exactly at the final time (no interpolated end state); constraint
     * drift is held to the same tolerance as the integration error. */
    std::unique_ptr<Integrator> integ = make_integrator(h, o.method);
    integ->setAccuracy(o.accuracy);
    integ->setConstraintTolerance(o.accuracy);
    integ->setFinalTime(o.duration);
    integ->setAllowInterpolation(false);

    const auto t0 = std::chrono::steady_clock::now();
    integ->initialize(s);
    while (!integ->isSimulationOver())
        integ->stepTo(o.duration);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (integ->getTerminationReason() != Integrator::ReachedFinalTime)
        throw std::runtime_error("integration ended at t=" + std::to_string(integ->getTime()) + ": " +
                                 Integrator::getTerminationReasonString(integ->getTerminationReason()));

    const State &sf = integ->getState();
    h.system.realize(sf, Stage::Velocity);
    paper_state(h, sf, x, qdot);
    double row[NX + 1];
    for (int i = 0; i < NX; i++)
        row[i] = x[i];
    row[NX] = h.system.calcKineticEnergy(sf);
    for (int i = 0; i <= NX; i++)
        if (!std::isfinite(row[i]))
            throw std::runtime_error("non-finite final state");
    print_row(row, NX + 1);
    if (o.stats)
        std::fprintf(stderr, "%s: steps %d realizations %d projections %d T0 %.17g wall %.6f s\n", PROG,
                     integ->getNumStepsTaken(), integ->getNumRealizations(), integ->getNumProjections(), T0, wall);
    return 0;
}

/* First line of a (possibly multi-line) Simbody message. */
std::string first_line(const char *msg)
{
    std::string s(msg);
    const size_t nl = s.find('\n');
    return nl == std::string::npos ? s : s.substr(0, nl);
}

} // namespace

int main(int argc, char **argv)
{
    try {
        return run(parse_args(argc, argv));
    } catch (const UsageError &e) {
        std::fprintf(stderr, "%s: %s\n", PROG, e.msg.c_str());
        return 2;
    } catch (const std::exception &e) {
        std::fprintf(stderr, "%s: %s\n", PROG, first_line(e.what()).c_str());
        return 1;
    }
}
