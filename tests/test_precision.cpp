// test_precision: the generated C against the derivation evaluated in CLN at
// 50 digits (gen/derive/evaluate.h), for every model in models/, double and float.
// A printer or CSE mistake that two double computations would share shows
// here. Each probe ($BUILD/tests/probe_<model>_<precision>) prints its exact
// inputs and outputs as hex floats.
#include "evaluate.h"
#include "mechanics.h"
#include "model_file.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
extern "C" {  // cmocka 1.1's header declares C linkage only for MSVC
#include <cmocka.h>
}

#include <cln/rational.h>
#include <cln/real.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <glob.h>
#include <map>
#include <memory>
#include <sstream>
#include <string>

using namespace GiNaC;

namespace {

// Bounds on the relative error max|got - ref| / scale of one function at one
// point. For rhs the scale is max|ref|. For H and h it is the largest sum of
// |terms| of an entry: h vanishes at a trailing castor while its terms do not,
// so relative to |h| itself no floating-point evaluation could be accurate,
// and the classical bound of a sum is n eps sum|terms|. Each entry is a few
// hundred operations at most: 1e-13 is 900 double roundings (eps 1.1e-16),
// 1e-5 is 170 float roundings (eps 6e-8).
const double double_bound = 1e-13;
const double float_bound = 1e-5;

numeric exact(double d) { return numeric(cln::cl_N(cln::rational(cln::cl_R(cln::cl_DF(d))))); }

struct Probe {
    std::map<std::string, std::vector<double>> fields;
};

std::vector<Probe> run_probe(const std::string &path)
{
    std::vector<Probe> out;
    FILE *f = popen(path.c_str(), "r");
    if (!f) fail_msg("cannot run %s", path.c_str());
    char line[1 << 16];
    while (fgets(line, sizeof line, f)) {
        std::istringstream in(line);
        std::string tok, field;
        Probe p;
        while (in >> tok) {
            if (tok == "q" || tok == "nu" || tok == "tau" || tok == "p" || tok == "rhs" || tok == "H" || tok == "h" ||
                tok == "Jx" || tok == "Jtau")
                field = tok;
            else
                p.fields[field].push_back(std::strtod(tok.c_str(), nullptr));
        }
        out.push_back(p);
    }
    if (pclose(f) != 0) fail_msg("%s failed", path.c_str());
    return out;
}

double worst_error(const std::vector<double> &got, const std::vector<numeric> &ref, double scale = 0)
{
    double err = 0;
    if (scale == 0)
        for (size_t i = 0; i < ref.size(); ++i) scale = std::max(scale, std::fabs(ref[i].to_double()));
    for (size_t i = 0; i < ref.size(); ++i) err = std::max(err, std::fabs((exact(got[i]) - ref[i]).to_double()));
    return scale > 0 ? err / scale : err;
}

// The Jacobian of rhs at 50 digits, by central differences of the reference
// with the step 1e-20: the truncation error is about 1e-40 of rhs's third
// derivative and the rounding 1e-50 / 1e-20 = 1e-30, both far below double
// precision. Row-major NX x (NX + NTAU): the state columns, then the inputs.
std::vector<numeric> reference_jacobian(const Mechanics &k, const Reference &ref, const EvalPoint &x)
{
    const numeric step = numeric(1) / numeric("100000000000000000000");
    size_t nq = k.nq(), nx = nq + k.nnu(), ncol = nx + k.ntau();
    std::vector<numeric> J(nx * ncol);
    for (size_t j = 0; j < ncol; ++j) {
        EvalPoint lo = x, hi = x;
        numeric &l = j < nq ? lo.q[j] : j < nx ? lo.nu[j - nq] : lo.tau[j - nx];
        numeric &h = j < nq ? hi.q[j] : j < nx ? hi.nu[j - nq] : hi.tau[j - nx];
        l -= step;
        h += step;
        std::vector<numeric> a = ref.rhs(lo, 50), b = ref.rhs(hi, 50);
        for (size_t i = 0; i < nx; ++i) J[i * ncol + j] = (b[i] - a[i]) / (2 * step);
    }
    return J;
}

// Every model derived once, for both precisions' tests.
struct Derived {
    Model m;
    Mechanics k;
    std::unique_ptr<Reference> ref;
};

const std::vector<std::unique_ptr<Derived>> &derived_models()
{
    static std::vector<std::unique_ptr<Derived>> all;
    if (!all.empty()) return all;
    glob_t g;
    assert_int_equal(glob("models/*.toml", 0, nullptr, &g), 0);
    for (size_t n = 0; n < g.gl_pathc; ++n) {
        auto d = std::make_unique<Derived>();
        d->m = load_model(g.gl_pathv[n]);
        d->k = derive(d->m);
        d->ref = std::make_unique<Reference>(d->m, d->k);
        all.push_back(std::move(d));
    }
    globfree(&g);
    return all;
}

void check_precision(const char *precision, double bound)
{
    const char *build = std::getenv("BUILD") ? std::getenv("BUILD") : "build";
    for (const auto &d : derived_models()) {
        const Model &m = d->m;
        const Mechanics &k = d->k;
        std::vector<Probe> probes = run_probe(std::string(build) + "/tests/probe_" + m.name + "_" + precision);
        assert_true(probes.size() >= 100);
        // WS_PRECISION_POINTS caps the points, and the Jacobian's at 2 (the
        // sanitized suite sets it); the plain suite checks them all.
        const char *cap = std::getenv("WS_PRECISION_POINTS");
        const bool capped = cap && std::atoi(cap) > 0;
        if (capped && probes.size() > static_cast<size_t>(std::atoi(cap))) probes.resize(static_cast<size_t>(std::atoi(cap)));
        double worst[3] = {0, 0, 0}, worst_jacobian = 0;
        size_t point = 0, jacobian_points = capped ? 2 : 10;  // each costs 2 (NX + NTAU) reference evaluations
        for (auto &pr : probes) {
            EvalPoint x;
            for (double v : pr.fields["q"]) x.q.push_back(exact(v));
            for (double v : pr.fields["nu"]) x.nu.push_back(exact(v));
            for (double v : pr.fields["tau"]) x.tau.push_back(exact(v));
            for (double v : pr.fields["p"]) x.params.push_back(exact(v));
            EvalResult r = d->ref->evaluate(x, 50);
            assert_int_equal(pr.fields["rhs"].size(), r.rhs.size());
            worst[0] = std::max(worst[0], worst_error(pr.fields["rhs"], r.rhs));
            worst[1] = std::max(worst[1], worst_error(pr.fields["H"], r.H, r.H_terms));
            worst[2] = std::max(worst[2], worst_error(pr.fields["h"], r.h, r.h_terms));
            if (point++ < jacobian_points) {
                // Jx and Jtau side by side, as the reference lays them out.
                size_t nx = k.nq() + k.nnu(), nt = k.ntau();
                std::vector<double> got;
                assert_int_equal(pr.fields["Jx"].size(), nx * nx);
                for (size_t i = 0; i < nx; ++i) {
                    for (size_t j = 0; j < nx; ++j) got.push_back(pr.fields["Jx"][i * nx + j]);
                    for (size_t j = 0; j < nt; ++j) got.push_back(pr.fields["Jtau"][i * nt + j]);
                }
                worst_jacobian = std::max(worst_jacobian, worst_error(got, reference_jacobian(k, *d->ref, x)));
            }
        }
        std::printf("%s %s: worst relative error over %zu points: rhs %.2e, H %.2e, h %.2e (bound %.0e); "
                    "rhs_jacobian over %zu points %.2e (bound %.0e)\n",
                    m.name.c_str(), precision, probes.size(), worst[0], worst[1], worst[2], bound, jacobian_points,
                    worst_jacobian, bound);
        if (!(worst_jacobian <= bound))
            fail_msg("%s %s: rhs_jacobian error %.3e exceeds %.0e", m.name.c_str(), precision, worst_jacobian, bound);
        for (double w : worst)
            if (!(w <= bound)) fail_msg("%s %s: error %.3e exceeds %.0e", m.name.c_str(), precision, w, bound);
    }
}

void test_double_build_matches_50_digit_reference(void **) { check_precision("double", double_bound); }
void test_float_build_matches_50_digit_reference(void **) { check_precision("float", float_bound); }

}  // namespace

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_double_build_matches_50_digit_reference),
        cmocka_unit_test(test_float_build_matches_50_digit_reference),
    };
    return cmocka_run_group_tests_name("precision", tests, nullptr, nullptr);
}
