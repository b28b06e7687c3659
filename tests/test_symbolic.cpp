// test_symbolic: the generator's own tests. Each derives a model file through
// the same stages as wheelgen and checks a property symbolically, exactly
// (zero tests modulo s^2 + c^2 = 1), against the paper's printed matrices and
// the closed forms at the trailing castor (H, E) and of Fierro & Lewis (1997).
#include "angle_trig.h"
#include "checks.h"
#include "horner.h"
#include "mechanics.h"
#include "model_file.h"
#include "trig.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
extern "C" {  // cmocka 1.1's header declares C linkage only for MSVC
#include <cmocka.h>
}
#include <glob.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>

using namespace GiNaC;

namespace {

struct Derived {
    Model model;
    Mechanics k;
};

// Each model is derived once and shared by the tests that read it.
const Derived &derived(const std::string &path)
{
    static std::map<std::string, Derived> cache;
    auto it = cache.find(path);
    if (it == cache.end()) {
        Derived d;
        d.model = load_model(path);
        d.k = derive(d.model);
        it = cache.emplace(path, d).first;
    }
    return it->second;
}

ex param(const Model &m, const std::string &name)
{
    for (auto &p : m.params)
        if (p.name == name) return p.sym;
    fail_msg("model has no parameter %s", name.c_str());
    return 0;
}

void assert_same(const ex &got, const ex &want, const std::vector<Angle> &angles, const char *what, int i, int j)
{
    if (!trig_is_zero(got - want, angles)) {
        std::ostringstream os;
        os << what << "(" << i << "," << j << "): derived " << got << ", expected " << want;
        fail_msg("%s", os.str().c_str());
    }
}

// The paper's symbols in our (sin, cos) representation.
struct Paper {
    ex st, ct, sb, cb, L, r, d;
    explicit Paper(const Derived &h)
    {
        st = h.k.angles[0].s;
        ct = h.k.angles[0].c;
        sb = h.k.angles[1].s;
        cb = h.k.angles[1].c;
        L = param(h.model, "L");
        r = param(h.model, "r");
        d = param(h.model, "d");
    }
    ex cos_sum() const { return ct * cb - st * sb; }  // cos(theta + beta3)
    ex sin_sum() const { return st * cb + ct * sb; }  // sin(theta + beta3)
};

// The paper's numbers and equations are those of the frozen copy.
const char *hilare = "tests/models/hilare_paper.toml";

// Every model the tests must follow: models/ and tests/models/.
std::vector<std::string> every_model()
{
    std::vector<std::string> paths;
    for (const char *pattern : {"models/*.toml", "tests/models/*.toml"}) {
        glob_t g;
        if (glob(pattern, 0, nullptr, &g) == 0)
            for (size_t i = 0; i < g.gl_pathc; ++i) paths.push_back(g.gl_pathv[i]);
        globfree(&g);
    }
    return paths;
}

void test_A_equals_paper_eq11(void **)
{
    const Derived &h = derived(hilare);
    Paper p(h);
    ex eq11[6][7] = {
        {-p.st, p.ct, p.L, 0, p.r, 0, 0},
        {p.st, -p.ct, p.L, 0, 0, p.r, 0},
        {p.cos_sum(), p.sin_sum(), p.L * p.cb, 0, 0, 0, p.r},
        {p.ct, p.st, 0, 0, 0, 0, 0},
        {-p.ct, -p.st, 0, 0, 0, 0, 0},
        {p.sin_sum(), -p.cos_sum(), p.d + p.L * p.sb, p.d, 0, 0, 0},
    };
    assert_int_equal(h.k.A.rows(), 6);
    assert_int_equal(h.k.A.cols(), 7);
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 7; ++j) assert_same(h.k.A(i, j), eq11[i][j], h.k.angles, "A", i, j);
}

void test_S_equals_paper_eq12(void **)
{
    const Derived &h = derived(hilare);
    Paper p(h);
    ex eq12[7][2] = {
        {-p.st, 0},
        {p.ct, 0},
        {0, 1},
        {p.cb / p.d, (-p.d - p.L * p.sb) / p.d},
        {-1 / p.r, -p.L / p.r},
        {1 / p.r, -p.L / p.r},
        {-p.sb / p.r, -p.L * p.cb / p.r},
    };
    for (int i = 0; i < 7; ++i)
        for (int j = 0; j < 2; ++j) assert_same(h.k.S(i, j), eq12[i][j], h.k.angles, "S", i, j);
}

void test_A_times_S_is_zero(void **)
{
    for (const std::string &path : every_model()) {
        const Derived &d = derived(path.c_str());
        matrix as = d.k.A.mul(d.k.S);
        for (unsigned i = 0; i < as.rows(); ++i)
            for (unsigned j = 0; j < as.cols(); ++j) assert_same(as(i, j), 0, d.k.angles, "A S", i, j);
    }
}

void test_hilare_rank_dependent_rows_mobility(void **)
{
    const Derived &h = derived(hilare);
    assert_int_equal(h.k.rank, 5);
    assert_int_equal(h.k.mobility, 2);
    assert_int_equal(h.k.dependent_rows.size(), 2);
    assert_int_equal(h.k.dependent_rows[0] + 1, 4);
    assert_int_equal(h.k.dependent_rows[1] + 1, 5);
}

void test_H_diagonal_at_trailing_castor(void **)
{
    const Derived &h = derived(hilare);
    Paper p(h);
    const Model &m = h.model;
    ex m_c = param(m, "m_c"), m_w = param(m, "m_w"), I_c = param(m, "I_c"), I_w = param(m, "I_w"), I_d = param(m, "I_d");
    exmap trailing{{h.k.angles[1].s, 1}, {h.k.angles[1].c, 0}};
    ex L = p.L, r = p.r, d = p.d;
    ex want[2][2] = {{m_c + 3 * m_w + 3 * I_w / (r * r), 0},
                     {0, I_c + 2 * I_d + I_d * L * L / (d * d) + 2 * I_w * L * L / (r * r) + 2 * m_w * L * L}};
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) assert_same(h.k.H(i, j).subs(trailing), want[i][j], h.k.angles, "H(beta3=pi/2)", i, j);
}

void test_input_map_at_the_paper_s_wheels(void **)
{
    const Derived &h = derived(hilare);
    Paper p(h);
    ex want[2][2] = {{-1 / p.r, 1 / p.r}, {-p.L / p.r, -p.L / p.r}};
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) assert_same(h.k.E(i, j), want[i][j], h.k.angles, "E", i, j);
}

void test_massless_castors_give_fierro_lewis_closed_form(void **)
{
    const Derived &f = derived("tests/models/diffdrive_massless.toml");
    const Model &m = f.model;
    ex m_c = param(m, "m_c"), m_w = param(m, "m_w"), I_c = param(m, "I_c"), I_w = param(m, "I_w"),
       I_d = param(m, "I_d"), a = param(m, "a"), L = param(m, "L"), r = param(m, "r");
    ex H[2][2] = {{m_c + 2 * m_w + 2 * I_w / (r * r), 0},
                  {0, I_c + m_c * a * a + 2 * m_w * L * L + 2 * I_d + 2 * I_w * L * L / (r * r)}};
    ex v = f.k.nu[0], w = f.k.nu[1];
    ex h[2] = {-m_c * a * w * w, m_c * a * v * w};
    for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) assert_same(f.k.H(i, j), H[i][j], f.k.angles, "H", i, j);
        assert_same(f.k.h(i, 0), h[i], f.k.angles, "h", i, 0);
    }
}

void test_every_model_passes_the_derivation_checks(void **)
{
    for (const std::string &path : every_model()) {
        const Derived &d = derived(path.c_str());
        check_mechanics(d.k, path);  // throws, failing the test, if a proof fails
    }
}

// Campion's class of every model is consistent with its velocities: nu holds
// delta_m platform velocities and one rate per steering coordinate, and the
// steering coordinates number delta_s.
void test_every_model_has_a_campion_class(void **)
{
    for (const std::string &path : every_model()) {
        const Derived &d = derived(path.c_str());
        size_t dm = d.k.delta_m, ds = d.k.delta_s;
        assert_int_equal(d.k.nnu(), dm + d.k.steer_q.size());
        assert_int_equal(d.k.steer_q.size(), ds);
        assert_true((dm == 3 && ds == 0) || (dm == 2 && ds <= 1) || (dm == 1 && (ds == 1 || ds == 2)));
    }
}

// The bicycle with massless wheels and steering inertia J_s, t = tan delta:
//   H = [[m + (m b^2 + I_z + J_s) t^2 / Lw^2, J_s t / Lw], [J_s t / Lw, J_s]],
//   h = [(m b^2 + I_z + J_s) t sec^2(delta) ddelta v / Lw^2, J_s sec^2(delta) ddelta v / Lw].
void test_bicycle_closed_form(void **)
{
    const Derived &b = derived("tests/models/bicycle_massless.toml");
    const Model &m = b.model;
    assert_int_equal(b.k.delta_m, 1);
    assert_int_equal(b.k.delta_s, 1);
    ex mc = param(m, "m_c"), Iz = param(m, "I_z"), bb = param(m, "b"), Lw = param(m, "Lw"), Js = param(m, "J_s");
    const Angle &delta = b.k.angles[b.k.angles.size() - 1];
    assert_true(delta.index == b.k.steer_q[0]);
    ex t = delta.s / delta.c, sec2 = 1 / (delta.c * delta.c);
    ex v = b.k.nu[0], dd = b.k.nu[1];
    ex K = mc * bb * bb + Iz + Js;
    ex H[2][2] = {{mc + K * t * t / (Lw * Lw), Js * t / Lw}, {Js * t / Lw, Js}};
    ex h[2] = {K * t * sec2 * dd * v / (Lw * Lw), Js * sec2 * dd * v / Lw};
    for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) assert_same(b.k.H(i, j), H[i][j], b.k.angles, "H", i, j);
        assert_same(b.k.h(i, 0), h[i], b.k.angles, "h", i, 0);
    }
}

// Mecanum, rollers massless, wheels at (+-a, +-b): in the model's signs
// phi_dot = (1/r)[v_x -+ v_y -+ (a + b) omega], and
// H = diag(m + 4 m_w + 4 I_w/r^2, the same, I + 4 I_d + 4 m_w (a^2 + b^2) + 4 I_w (a + b)^2 / r^2).
void test_mecanum_inverse_kinematics_and_H(void **)
{
    const Derived &d = derived("tests/models/mecanum4_frozen.toml");
    const Model &m = d.model;
    assert_int_equal(d.k.delta_m, 3);
    ex a = param(m, "a"), bb = param(m, "b"), r = param(m, "r"), mc = param(m, "m_c"), Ic = param(m, "I_c"),
       mw = param(m, "m_w"), Iw = param(m, "I_w"), Id = param(m, "I_d");
    // front_left, front_right, rear_left, rear_right: signs of v_y and of (a + b) omega
    int sy[4] = {-1, 1, 1, -1}, sw[4] = {-1, 1, -1, 1};
    size_t first_phi = 3;
    for (int w = 0; w < 4; ++w) {
        ex want[3] = {1 / r, sy[w] / r, sw[w] * (a + bb) / r};
        for (int j = 0; j < 3; ++j) assert_same(d.k.S(first_phi + w, j), want[j], d.k.angles, "S phi", w, j);
    }
    ex H[3] = {mc + 4 * mw + 4 * Iw / (r * r), mc + 4 * mw + 4 * Iw / (r * r),
               Ic + 4 * Id + 4 * mw * (a * a + bb * bb) + 4 * Iw * pow(a + bb, 2) / (r * r)};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) assert_same(d.k.H(i, j), i == j ? H[i] : ex(0), d.k.angles, "H", i, j);
}

// cos and sin of atan2(y, x) are x / rho and y / rho with rho^2 = x^2 + y^2,
// so that cos^2 + sin^2 reduces to 1 exactly.
void test_atan2_has_exact_sine_and_cosine(void **)
{
    symbol s("s"), c("c"), sigma("sigma"), L("L");
    std::vector<Angle> angles{{0, s, c}};
    std::vector<SteerSymbol> steer{{sigma, angles[0]}};
    auto cs = cos_sin(atan2(L * sin(sigma), L * cos(sigma) + 2), steer, angles, "test");
    assert_int_equal(angles.size(), 2);
    assert_true(angles[1].is_radical());
    assert_true(trig_is_zero(cs.first * cs.first + cs.second * cs.second - 1, angles));
    assert_true(trig_is_zero(cs.first * angles[1].s - (L * c + 2), angles));
    assert_false(trig_is_zero(cs.first - c, angles));
}

void test_trig_reduce_is_canonical(void **)
{
    symbol s("s"), c("c");
    std::vector<Angle> a{{0, s, c}};
    assert_true(trig_is_zero(s * s + c * c - 1, a));
    assert_true(trig_is_zero(pow(s, 4) - pow(c, 4) - s * s + c * c, a));
    assert_false(trig_is_zero(s * s - c * c, a));
    assert_false(trig_is_zero(s, a));
}


// The value of e at `at` (r given by its square), to compare two forms of one
// expression numerically, apart from the reduction under test.
double value_at(const ex &e, const exmap &at) { return ex_to<numeric>(evalf(e.subs(at))).to_double(); }

// The reduction runs term by term and passes over the angles each term holds:
// here only the radical's square brings in s1, whose pass must still run.
void test_trig_reduce_through_radical_squares(void **)
{
    symbol s1("s1"), c1("c1"), s2("s2"), c2("c2"), r("r"), L("L");
    std::vector<Angle> a{{0, s1, c1}, {1, s2, c2}};
    a.push_back({Angle::radical, r, symbol(), L * L + s1});  // r = sqrt(L^2 + s1)
    ex e = pow(r, 4) * s2 * s2 + pow(r, 3) / L + pow(s2, 4) * c1;
    ex red = trig_reduce(e, a);
    for (const symbol &x : {s1, s2, r}) assert_true(red.degree(x) <= 1);
    exmap at{{L, numeric(3, 2)}, {s1, sin(numeric(3, 10))}, {c1, cos(numeric(3, 10))},
             {s2, sin(numeric(-11, 10))}, {c2, cos(numeric(-11, 10))}};
    at[r] = sqrt(evalf((L * L + s1).subs(at)));
    // Terms of order 10 at evalf's default 17 digits: 1e-12 is rounding, not form.
    assert_true(std::fabs(value_at(e, at) - value_at(red, at)) < 1e-12 * std::fabs(value_at(e, at)));
}

// Horner nesting skips the variables no term holds and passes the terms that
// lack a level's variable down unchanged, merged with those that hold it only
// inside a function (degree 0): the nested form is the polynomial it nests.
void test_horner_keeps_the_polynomial(void **)
{
    symbol x("x"), y("y"), z("z"), w("w"), p("p");
    ex e = 3 * x * x * y * p + x * z / p + 2 * z * z + cos(y) * z * z + 5 * p + y * pow(z, 3) * x + 7 * x * x;
    ex h = horner(e, {x, w, y, z});
    assert_true((h - e).expand().is_zero());
    assert_false(h.has(w));
    assert_false(h.is_equal(e.expand()));  // nested, not the expanded sum handed back
}

}  // namespace

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_A_equals_paper_eq11),
        cmocka_unit_test(test_S_equals_paper_eq12),
        cmocka_unit_test(test_A_times_S_is_zero),
        cmocka_unit_test(test_hilare_rank_dependent_rows_mobility),
        cmocka_unit_test(test_H_diagonal_at_trailing_castor),
        cmocka_unit_test(test_input_map_at_the_paper_s_wheels),
        cmocka_unit_test(test_massless_castors_give_fierro_lewis_closed_form),
        cmocka_unit_test(test_every_model_passes_the_derivation_checks),
        cmocka_unit_test(test_every_model_has_a_campion_class),
        cmocka_unit_test(test_bicycle_closed_form),
        cmocka_unit_test(test_mecanum_inverse_kinematics_and_H),
        cmocka_unit_test(test_atan2_has_exact_sine_and_cosine),
        cmocka_unit_test(test_trig_reduce_is_canonical),
        cmocka_unit_test(test_trig_reduce_through_radical_squares),
        cmocka_unit_test(test_horner_keeps_the_polynomial),
    };
    return cmocka_run_group_tests_name("symbolic", tests, nullptr, nullptr);
}
