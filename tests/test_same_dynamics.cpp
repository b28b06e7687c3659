// test_same_dynamics: two ways of writing a robot give the same dynamics.
//   test_same_dynamics --orders MODEL.toml...: each model derived as written
//     and with its wheels reversed and rotated by one; the rhs of each
//     permuted model equals the original's at random states, and costs
//     within 20 % of its operations.
//   test_same_dynamics --pairs A.toml B.toml ...: the rhs of each A equals
//     its B's at random states (the same robot in other expressions).
// Coordinates, velocities, inputs and parameters are matched by name; a
// parameter only one side has keeps its default.
#include "emit_c.h"
#include "evaluate.h"
#include "functions.h"
#include "mechanics.h"
#include "model_file.h"

#include <algorithm>
#include <cln/rational.h>
#include <cln/real.h>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

using namespace GiNaC;

namespace {

// Both sides are evaluated in CLN at 40 digits: dynamics that are equal as
// functions differ there by the rounding of a few thousand operations, far
// below 1e-25 of rhs's size; a wrong row choice or a misplaced coordinate
// differs in the leading digits.
const int digits = 40;
const double value_bound = 1e-25;
// Two forms of one model: a parameter only one side has (a_f =
// atan2(W/2, Lw)) holds its default as a double, 1e-16 off the exact angle,
// and moves the rhs by about that; 1e-12 is the brief's bound.
const double pair_bound = 1e-12;
// The same dynamics written on other kept rows may differ in form; the
// brief's bound on the cost of a wheel order.
const double ops_ratio = 0.2;
// States per comparison: the brief's 100 for two forms of one model, fewer
// per wheel order, where every shipped model is compared twice.
const int pair_points = 100, order_points = 20;

size_t rhs_ops(const Model &m, const Mechanics &k)
{
    std::set<std::string> only{"rhs"};
    std::vector<std::string> names{"rhs"};
    EmittedC c = emit_c(m, k, model_functions(m, k, nullptr, &only), &names);
    for (auto &[name, ops] : c.ops)
        if (name == "rhs") return ops.total();
    return 0;
}

std::vector<std::string> names_of(const std::vector<symbol> &s)
{
    std::vector<std::string> out;
    for (auto &x : s) out.push_back(x.get_name());
    return out;
}

// Index in `to` of each name of `from`; -1 if one is missing.
std::vector<long> matching(const std::vector<std::string> &from, const std::vector<std::string> &to)
{
    std::vector<long> out;
    for (auto &n : from) {
        auto it = std::find(to.begin(), to.end(), n);
        out.push_back(it == to.end() ? -1 : it - to.begin());
    }
    return out;
}

numeric exact(double d) { return numeric(cln::cl_N(cln::rational(cln::cl_R(cln::cl_DF(d))))); }

// A random state away from the steering angles where a planar car's S is
// singular (a steering coordinate at pi/2): steering within 0.6 rad.
EvalPoint random_point(const Model &m, const Mechanics &k, std::mt19937_64 &rng)
{
    std::uniform_real_distribution<double> unit(-1, 1);
    EvalPoint x;
    for (size_t i = 0; i < k.nq(); ++i) {
        bool steer = std::find(k.steer_q.begin(), k.steer_q.end(), i) != k.steer_q.end();
        x.q.push_back(exact((steer ? 0.6 : 3.0) * unit(rng)));
    }
    for (size_t i = 0; i < k.nnu(); ++i) x.nu.push_back(exact(unit(rng)));
    for (size_t i = 0; i < k.ntau(); ++i) x.tau.push_back(exact(unit(rng)));
    for (auto &p : m.params) x.params.push_back(exact(p.value));
    return x;
}

struct Derived {
    Model m;
    Mechanics k;
};

// Largest relative difference of the rhs of b from a's over random states;
// -1 if their coordinates, velocities or inputs differ by name.
double difference(const Derived &a, const Derived &b, int points)
{
    const Mechanics &k0 = a.k, &k1 = b.k;
    std::vector<long> qmap = matching(k0.q_names, k1.q_names), numap = matching(names_of(k0.nu), names_of(k1.nu)),
                      taumap = matching(names_of(k0.tau), names_of(k1.tau));
    if (std::count(qmap.begin(), qmap.end(), -1) || std::count(numap.begin(), numap.end(), -1) ||
        std::count(taumap.begin(), taumap.end(), -1) || k1.nq() != k0.nq() || k1.nnu() != k0.nnu() || k1.ntau() != k0.ntau())
        return -1;
    Reference ref0(a.m, k0), ref1(b.m, k1);
    std::mt19937_64 rng(20);
    double worst = 0;
    for (int n = 0; n < points; ++n) {
        EvalPoint x0 = random_point(a.m, k0, rng), x1 = x0;
        for (size_t i = 0; i < k0.nq(); ++i) x1.q[qmap[i]] = x0.q[i];
        for (size_t i = 0; i < k0.nnu(); ++i) x1.nu[numap[i]] = x0.nu[i];
        for (size_t i = 0; i < k0.ntau(); ++i) x1.tau[taumap[i]] = x0.tau[i];
        x1.params.clear();
        for (auto &p : b.m.params) {
            auto it = std::find_if(a.m.params.begin(), a.m.params.end(), [&](const Parameter &o) { return o.name == p.name; });
            x1.params.push_back(it == a.m.params.end() ? exact(p.value) : x0.params[it - a.m.params.begin()]);
        }
        std::vector<numeric> r0 = ref0.rhs(x0, digits), r1 = ref1.rhs(x1, digits);
        double scale = 0, err = 0;
        for (size_t i = 0; i < r0.size(); ++i) {
            size_t j = i < k0.nq() ? qmap[i] : k0.nq() + numap[i - k0.nq()];
            scale = std::max(scale, std::fabs(r0[i].to_double()));
            err = std::max(err, std::fabs((r0[i] - r1[j]).to_double()));
        }
        worst = std::max(worst, scale > 0 ? err / scale : err);
    }
    return worst;
}

std::string wheel_list(const Model &m)
{
    std::string out;
    for (auto &w : m.wheels) out += (out.empty() ? "" : ",") + w.name;
    return out;
}

int orders(const std::string &path)
{
    Derived a;
    a.m = load_model(path);
    a.k = derive(a.m);
    size_t ops0 = rhs_ops(a.m, a.k), nw = a.m.wheels.size();
    std::vector<std::vector<size_t>> perms(2, std::vector<size_t>(nw));
    for (size_t i = 0; i < nw; ++i) {
        perms[0][i] = nw - 1 - i;
        perms[1][i] = (i + 1) % nw;
    }
    int failed = 0;
    for (auto &perm : perms) {
        Derived b;
        b.m = a.m;
        for (size_t i = 0; i < nw; ++i) b.m.wheels[i] = a.m.wheels[perm[i]];
        b.k = derive(b.m);
        double worst = difference(a, b, order_points);
        size_t ops1 = rhs_ops(b.m, b.k);
        double ratio = double(ops1) / double(ops0);
        bool ok = worst >= 0 && worst <= value_bound && std::fabs(ratio - 1) <= ops_ratio;
        std::printf("%s: %s [%s]: rhs relative difference %.2e over %d states (bound %.0e), rhs ops %zu vs %zu (%+.0f %%)\n",
                    ok ? "ok" : "FAIL", a.m.name.c_str(), wheel_list(b.m).c_str(), worst, order_points, value_bound, ops1, ops0,
                    100 * (ratio - 1));
        failed += !ok;
    }
    return failed;
}

int pair(const std::string &pa, const std::string &pb)
{
    Derived a, b;
    a.m = load_model(pa);
    a.k = derive(a.m);
    b.m = load_model(pb);
    b.k = derive(b.m);
    double worst = difference(a, b, pair_points);
    bool ok = worst >= 0 && worst <= pair_bound;
    std::printf("%s: %s as %s: rhs relative difference %.2e over %d states (bound %.0e), rhs ops %zu and %zu\n",
                ok ? "ok" : "FAIL", b.m.name.c_str(), a.m.name.c_str(), worst, pair_points, pair_bound, rhs_ops(b.m, b.k),
                rhs_ops(a.m, a.k));
    return !ok;
}

}  // namespace

int main(int argc, char **argv)
{
    std::string mode = argc > 1 ? argv[1] : "";
    if ((mode != "--orders" && mode != "--pairs") || argc < 3 || (mode == "--pairs" && argc % 2 != 0)) {
        std::fprintf(stderr, "usage: test_same_dynamics --orders MODEL.toml... | --pairs A.toml B.toml...\n");
        return 2;
    }
    int failed = 0;
    for (int i = 2; i < argc; i += mode == "--pairs" ? 2 : 1) {
        try {
            failed += mode == "--pairs" ? pair(argv[i], argv[i + 1]) : orders(argv[i]);
        } catch (const std::exception &e) {
            std::printf("FAIL: %s: %s\n", argv[i], e.what());
            ++failed;
        }
    }
    return failed ? 1 : 0;
}
