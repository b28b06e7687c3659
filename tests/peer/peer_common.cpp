/* peer_common.cpp: the shared command line and integration of the Simbody
 * peers (see peer_common.h). */
#include "peer_common.h"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <cstring>
#include <exception>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

using namespace SimTK;

namespace peer {
namespace {

enum Method { MERSON, FELDBERG, RK3 };

struct Options {
    std::vector<double> p, x0, tau;
    std::string inputs;  /* --inputs: an input history, else the constant tau */
    double duration = 1.0;
    double accuracy = 1e-10;
    Method method = MERSON;
    bool stats = false;
    bool qdot_only = false;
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

/* A comma-separated list of exactly out.size() finite numbers. */
void parse_list(const char *opt, const char *text, std::vector<double> &out)
{
    const size_t n = out.size();
    std::string s(text);
    size_t k = 0, start = 0;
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

void parse_param(const Robot &r, const char *text, std::vector<double> &p)
{
    const char *eq = std::strchr(text, '=');
    if (!eq)
        throw UsageError{std::string("--param: expected NAME=VALUE: '") + text + "'"};
    const std::string name(text, eq - text);
    const std::vector<std::string> &names = r.param_names();
    std::string known;
    for (size_t i = 0; i < names.size(); i++) {
        if (name == names[i]) {
            p[i] = parse_number("--param", eq + 1);
            return;
        }
        known += (i ? " " : "") + names[i];
    }
    throw UsageError{"--param: unknown parameter '" + name + "' (" + known + ")"};
}

void usage(const Robot &r)
{
    std::printf("usage: %s [--param NAME=VALUE]... [--init X (%d values: q then nu)]\n"
                "       [--torque TAU (%d values) | --inputs CSV] [--duration T] [--accuracy A]\n"
                "       [--integrator merson|feldberg|rk3] [--stats] [--qdot]\n"
                "  Simulates the robot in Simbody and prints the final state x = [q; nu] and the\n"
                "  kinetic energy T on one line. --qdot prints the initial q dot instead and does\n"
                "  not integrate. --inputs replays an input history: a CSV with a header line\n"
                "  naming t and every input (wheelsim's own CSV), interpolated linearly in t and\n"
                "  held beyond its ends. --stats prints steps, realizations, the initial energy and the\n"
                "  wall time on stderr. Parameters:",
                r.prog(), r.nq() + r.nnu(), r.ntau());
    for (const std::string &n : r.param_names())
        std::printf(" %s", n.c_str());
    std::printf("; each --param sets one value only.\n");
}

Options parse_args(const Robot &r, int argc, char **argv)
{
    Options o;
    o.p.resize(r.param_names().size());
    r.params_default(o.p.data());
    o.x0.assign(r.nq() + r.nnu(), 0.0);
    o.tau.assign(r.ntau(), 0.0);
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        auto value = [&]() -> const char * {
            if (i + 1 >= argc)
                throw UsageError{std::string(a) + ": missing value"};
            return argv[++i];
        };
        if (!std::strcmp(a, "--param"))
            parse_param(r, value(), o.p);
        else if (!std::strcmp(a, "--init"))
            parse_list(a, value(), o.x0);
        else if (!std::strcmp(a, "--torque"))
            parse_list(a, value(), o.tau);
        else if (!std::strcmp(a, "--inputs"))
            o.inputs = value();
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
            usage(r);
            std::exit(0);
        } else
            throw UsageError{std::string("unknown option '") + a + "' (try --help)"};
    }
    r.check_params(o.p.data());
    return o;
}

/* An input history: rows of t and the inputs, t increasing. */
struct History {
    std::vector<double> t;
    std::vector<std::vector<double>> tau;  /* per row, ntau */
};

History load_history(const Robot &r, const std::string &path)
{
    std::ifstream in(path);
    if (!in)
        throw UsageError{"--inputs " + path + ": cannot open"};
    auto split = [](const std::string &line) {
        std::vector<std::string> cells;
        std::stringstream ss(line);
        for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
        return cells;
    };
    std::string line;
    if (!std::getline(in, line))
        throw UsageError{"--inputs " + path + ": empty"};
    const std::vector<std::string> head = split(line);
    auto column = [&](const std::string &name) {
        for (size_t i = 0; i < head.size(); i++)
            if (head[i] == name) return i;
        throw UsageError{"--inputs " + path + ":1: no column '" + name + "'"};
    };
    const size_t ct = column("t");
    std::vector<size_t> ck;
    for (const std::string &n : r.tau_names()) ck.push_back(column(n));
    History h;
    for (int lineno = 2; std::getline(in, line); lineno++) {
        const std::vector<std::string> cells = split(line);
        const std::string where = "--inputs " + path + ":" + std::to_string(lineno);
        if (cells.size() != head.size())
            throw UsageError{where + ": " + std::to_string(cells.size()) + " fields, the header has " +
                             std::to_string(head.size())};
        const double t = parse_number(where.c_str(), cells[ct].c_str());
        if (!h.t.empty() && !(t > h.t.back()))
            throw UsageError{where + ": t does not increase"};
        h.t.push_back(t);
        h.tau.emplace_back();
        for (size_t c : ck) h.tau.back().push_back(parse_number(where.c_str(), cells[c].c_str()));
    }
    if (h.t.empty())
        throw UsageError{"--inputs " + path + ": no rows"};
    return h;
}

/* The history's inputs at time t on the driven mobilities: linear between
 * rows, held beyond the ends, as wheelsim --inputs does by default. */
class ReplayedInputs : public Force::Custom::Implementation {
public:
    ReplayedInputs(History h, std::vector<const MobilizedBody *> driven) : h_(std::move(h)), driven_(std::move(driven)) {}
    void calcForce(const State &s, Vector_<SpatialVec> &, Vector_<Vec3> &, Vector &mobility) const override
    {
        const double t = s.getTime();
        const size_t n = h_.t.size();
        size_t hi = std::upper_bound(h_.t.begin(), h_.t.end(), t) - h_.t.begin();
        for (size_t k = 0; k < driven_.size(); k++) {
            double tau;
            if (hi == 0) tau = h_.tau[0][k];
            else if (hi == n) tau = h_.tau[n - 1][k];
            else {
                const double w = (t - h_.t[hi - 1]) / (h_.t[hi] - h_.t[hi - 1]);
                tau = (1 - w) * h_.tau[hi - 1][k] + w * h_.tau[hi][k];
            }
            driven_[k]->applyOneMobilityForce(s, 0, tau, mobility);
        }
    }
    Real calcPotentialEnergy(const State &) const override { return 0; }

private:
    History h_;
    std::vector<const MobilizedBody *> driven_;
};

/* After set_known, the remaining speeds from Simbody's own constraint
 * Jacobian G: with the known columns moved to the right, G_rest u_rest =
 * -G_known u_known must have a unique solution. So Simbody, not the model's
 * S, decides the wheel speeds (the peer tests compare them with S). */
void set_initial_state(const Robot &r, State &s, const double x0[])
{
    s.updU() = 0;
    r.set_known(s, x0);
    r.system.realize(s, Stage::Velocity);

    Matrix G;
    r.matter.calcG(s, G);
    const int nu = s.getNU(), m = G.nrow();
    std::vector<int> rest;
    Vector rhs(m, 0.0);
    for (int j = 0; j < nu; j++) {
        if (r.known_u(s, j))
            rhs -= G.col(j) * s.getU()[j];
        else
            rest.push_back(j);
    }
    Matrix G_rest(m, (int)rest.size());
    for (size_t k = 0; k < rest.size(); k++)
        G_rest.updCol((int)k) = G.col(rest[k]);
    FactorQTZ qtz(G_rest);
    if (qtz.getRank() != (int)rest.size())
        throw std::runtime_error("constraint Jacobian: the dependent speeds are not determined");
    Vector u_rest;
    qtz.solve(rhs, u_rest);
    for (size_t k = 0; k < rest.size(); k++)
        s.updU()[rest[k]] = u_rest[(int)k];
    r.system.realize(s, Stage::Velocity);
}

std::unique_ptr<Integrator> make_integrator(const Robot &r, Method m)
{
    switch (m) {
    case FELDBERG: return std::unique_ptr<Integrator>(new RungeKuttaFeldbergIntegrator(r.system));
    case RK3: return std::unique_ptr<Integrator>(new RungeKutta3Integrator(r.system));
    case MERSON: break;
    }
    return std::unique_ptr<Integrator>(new RungeKuttaMersonIntegrator(r.system));
}

void print_row(const std::vector<double> &v)
{
    for (size_t i = 0; i < v.size(); i++)
        std::printf("%s%.17g", i ? " " : "", v[i]);
    std::printf("\n");
}

int run(Robot &r, const Options &o)
{
    r.build(o.p.data());
    const std::vector<const MobilizedBody *> driven = r.driven();
    std::vector<double> breaks;  /* a history's row times, where its inputs kink */
    if (o.inputs.empty()) {
        for (size_t k = 0; k < driven.size(); k++)
            Force::MobilityConstantForce(r.forces, *driven[k], 0, o.tau[k]);
    } else {
        History h = load_history(r, o.inputs);
        breaks = h.t;
        Force::Custom(r.forces, new ReplayedInputs(std::move(h), driven));
    }
    r.system.realizeTopology();
    State s = r.system.getDefaultState();
    set_initial_state(r, s, o.x0.data());

    const int nx = r.nq() + r.nnu();
    std::vector<double> x(nx), qdot(r.nq());
    if (o.qdot_only) {
        r.model_state(s, x.data(), qdot.data());
        print_row(qdot);
        return 0;
    }
    const double T0 = r.system.calcKineticEnergy(s);

    /* Stop exactly at the final time (no interpolated end state); constraint
     * drift is held to the same tolerance as the integration error. */
    std::unique_ptr<Integrator> integ = make_integrator(r, o.method);
    integ->setAccuracy(o.accuracy);
    integ->setConstraintTolerance(o.accuracy);
    integ->setFinalTime(o.duration);
    integ->setAllowInterpolation(false);

    const auto t0 = std::chrono::steady_clock::now();
    integ->initialize(s);
    /* The replayed inputs are linear between rows: their slope jumps at each
     * row, and a step across one has an error its own estimate misses (4e-8
     * on the bicycle's closed-loop log at accuracy 1e-12). Without
     * interpolation, stepTo ends a step exactly on each row, as wheelsim
     * lands on them. */
    for (double tb : breaks)
        if (tb > integ->getTime() && tb < o.duration)
            while (!integ->isSimulationOver() && integ->getTime() < tb)
                integ->stepTo(tb);
    while (!integ->isSimulationOver())
        integ->stepTo(o.duration);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (integ->getTerminationReason() != Integrator::ReachedFinalTime)
        throw std::runtime_error("integration ended at t=" + std::to_string(integ->getTime()) + ": " +
                                 Integrator::getTerminationReasonString(integ->getTerminationReason()));

    const State &sf = integ->getState();
    r.system.realize(sf, Stage::Velocity);
    r.model_state(sf, x.data(), qdot.data());
    x.push_back(r.system.calcKineticEnergy(sf));
    for (double v : x)
        if (!std::isfinite(v))
            throw std::runtime_error("non-finite final state");
    print_row(x);
    if (o.stats)
        std::fprintf(stderr, "%s: steps %d realizations %d projections %d T0 %.17g wall %.6f s\n", r.prog(),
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

int main(Robot &r, int argc, char **argv)
{
    try {
        return run(r, parse_args(r, argc, argv));
    } catch (const UsageError &e) {
        std::fprintf(stderr, "%s: %s\n", r.prog(), e.msg.c_str());
        return 2;
    } catch (const std::exception &e) {
        std::fprintf(stderr, "%s: %s\n", r.prog(), first_line(e.what()).c_str());
        return 1;
    }
}

} // namespace peer
