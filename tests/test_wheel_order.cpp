// test_wheel_order: the order of the [[wheel]] blocks does not change the
// dynamics. Each model given on the command line is derived as written and
// with its wheels reversed and rotated by one; at random states the rhs of
// each permuted model, its coordinates and inputs matched by name, equals the
// original's, and its rhs costs within 20 % of the original's operations.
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
// The same dynamics written on other kept rows may differ in form; the
// brief's bound on the cost of a wheel order.
const double ops_ratio = 0.2;
const int points = 20;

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

int check(const std::string &path)
{
    Model m0 = load_model(path);
    Mechanics k0 = derive(m0);
    Reference ref0(m0, k0);
    size_t ops0 = rhs_ops(m0, k0), nw = m0.wheels.size();
    std::vector<std::vector<size_t>> perms(2, std::vector<size_t>(nw));
    for (size_t i = 0; i < nw; ++i) {
        perms[0][i] = nw - 1 - i;
        perms[1][i] = (i + 1) % nw;
    }
    int failed = 0;
    std::mt19937_64 rng(20);
    for (auto &perm : perms) {
        Model m1 = m0;
        for (size_t i = 0; i < nw; ++i) m1.wheels[i] = m0.wheels[perm[i]];
        std::string order;
        for (auto &w : m1.wheels) order += (order.empty() ? "" : ",") + w.name;
        Mechanics k1 = derive(m1);
        Reference ref1(m1, k1);
        std::vector<long> qmap = matching(k0.q_names, k1.q_names), numap = matching(names_of(k0.nu), names_of(k1.nu)),
                          taumap = matching(names_of(k0.tau), names_of(k1.tau));
        if (std::count(qmap.begin(), qmap.end(), -1) || std::count(numap.begin(), numap.end(), -1) ||
            std::count(taumap.begin(), taumap.end(), -1) || k1.nq() != k0.nq() || k1.nnu() != k0.nnu() ||
            k1.ntau() != k0.ntau()) {
            std::printf("FAIL: %s [%s]: coordinates, velocities or inputs differ by name\n", m0.name.c_str(), order.c_str());
            ++failed;
            continue;
        }
        double worst = 0;
        for (int n = 0; n < points; ++n) {
            EvalPoint x0 = random_point(m0, k0, rng), x1 = x0;
            for (size_t i = 0; i < k0.nq(); ++i) x1.q[qmap[i]] = x0.q[i];
            for (size_t i = 0; i < k0.nnu(); ++i) x1.nu[numap[i]] = x0.nu[i];
            for (size_t i = 0; i < k0.ntau(); ++i) x1.tau[taumap[i]] = x0.tau[i];
            std::vector<numeric> r0 = ref0.rhs(x0, digits), r1 = ref1.rhs(x1, digits);
            double scale = 0, err = 0;
            for (size_t i = 0; i < r0.size(); ++i) {
                size_t j = i < k0.nq() ? qmap[i] : k0.nq() + numap[i - k0.nq()];
                scale = std::max(scale, std::fabs(r0[i].to_double()));
                err = std::max(err, std::fabs((r0[i] - r1[j]).to_double()));
            }
            worst = std::max(worst, scale > 0 ? err / scale : err);
        }
        size_t ops1 = rhs_ops(m1, k1);
        double ratio = double(ops1) / double(ops0);
        bool ok = worst <= value_bound && std::fabs(ratio - 1) <= ops_ratio;
        std::printf("%s: %s [%s]: rhs relative difference %.2e over %d states (bound %.0e), rhs ops %zu vs %zu (%+.0f %%)\n",
                    ok ? "ok" : "FAIL", m0.name.c_str(), order.c_str(), worst, points, value_bound, ops1, ops0,
                    100 * (ratio - 1));
        failed += !ok;
    }
    return failed;
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc < 2) {
        std::fprintf(stderr, "usage: test_wheel_order MODEL.toml...\n");
        return 2;
    }
    int failed = 0;
    for (int i = 1; i < argc; ++i) {
        try {
            failed += check(argv[i]);
        } catch (const std::exception &e) {
            std::printf("FAIL: %s: %s\n", argv[i], e.what());
            ++failed;
        }
    }
    return failed ? 1 : 0;
}
