// angle_trig.cpp: exact trigonometry of steering angle expressions.
#include "angle_trig.h"
#include "error.h"
#include "names.h"

#include <algorithm>
#include <sstream>

using namespace GiNaC;

namespace {

bool has_arctangent(const ex &e)
{
    if (is_a<function>(e)) {
        std::string name = ex_to<function>(e).get_name();
        if (name == "atan" || name == "atan2") return true;
    }
    for (size_t i = 0; i < e.nops(); ++i)
        if (has_arctangent(e.op(i))) return true;
    return false;
}

// True if e needs the rewriting: it holds a steering coordinate, or an
// arctangent whose cosine and sine have an algebraic form.
bool steered(const ex &e, const std::vector<SteerSymbol> &steer)
{
    for (auto &s : steer)
        if (e.has(s.sigma)) return true;
    return has_arctangent(e);
}

std::string text(const ex &e)
{
    std::ostringstream os;
    os << e;
    return os.str();
}

using CS = std::pair<ex, ex>;

bool holds_angle(const ex &e, const std::vector<Angle> &angles)
{
    for (auto &a : angles)
        if (e.has(a.s) || (!a.is_radical() && e.has(a.c))) return true;
    return false;
}

// Parameter-only functions and roots (cos a_f, sqrt(m/k)) as symbols, so that
// a polynomial in the angle symbols with such coefficients counts as one.
struct Constants : map_function {
    const std::vector<Angle> &angles;
    exmap to_symbol, back;
    explicit Constants(const std::vector<Angle> &a) : angles(a) {}
    ex operator()(const ex &e) override
    {
        bool atom = is_a<function>(e) ||
                    (is_a<power>(e) && !(is_a<numeric>(e.op(1)) && ex_to<numeric>(e.op(1)).is_integer()));
        if (!atom || holds_angle(e, angles)) return e.map(*this);
        auto it = to_symbol.find(e);
        if (it != to_symbol.end()) return it->second;
        symbol t;
        to_symbol[e] = t;
        back[t] = e;
        return t;
    }
};

// sqrt(p) for a polynomial p in the angle symbols: a numeric factor times a
// radical symbol whose square is p made canonical and primitive, so that one
// square root has one symbol however it arose. Any other p stays a square
// root as written: a constant of the model where it holds no angle, and an
// expression the derivatives go through where it does.
ex radical(const ex &p, std::vector<Angle> &angles)
{
    ex r = trig_reduce(p, angles);
    if (is_a<numeric>(r)) return sqrt(r);
    Constants hide(angles);
    ex hidden = hide(r);
    if (!hidden.info(info_flags::polynomial)) return sqrt(r);
    if (!holds_angle(r, angles) && !hide.back.empty()) return sqrt(r);
    numeric scale = hidden.integer_content();
    ex prim = (hidden / scale).expand().subs(hide.back, subs_options::no_pattern);
    for (auto &a : angles)
        if (a.is_radical() && (a.square - prim).expand().is_zero()) return sqrt(scale) * a.s;
    Angle a{Angle::radical, symbol(temporary_name(Temporary::Radical, angles.size())), symbol(), prim};
    angles.push_back(a);
    return sqrt(scale) * a.s;
}

// cos u and sin u of a constant u, even and odd: GiNaC keeps cos(-a_f) and
// cos(a_f) apart, and the reduction must see one sine and cosine per angle.
CS plain(const ex &u)
{
    if (is_a<mul>(u))
        for (const ex &f : u)
            if (is_a<numeric>(f) && ex_to<numeric>(f).is_negative()) return {cos(-u), -sin(-u)};
    return {cos(u), sin(u)};
}

CS sum_of(const CS &a, const CS &b)
{
    return {(a.first * b.first - a.second * b.second).expand(), (a.second * b.first + a.first * b.second).expand()};
}

}  // namespace

CS cos_sin(const ex &u, const std::vector<SteerSymbol> &steer, std::vector<Angle> &angles, const std::string &where)
{
    if (!steered(u, steer)) {
        CS cs = plain(u);
        return {algebraic(cs.first, angles, where), algebraic(cs.second, angles, where)};
    }
    for (auto &s : steer)
        if (u.is_equal(s.sigma)) return {s.angle.c, s.angle.s};
    if (is_a<add>(u)) {
        // The constant part stays one angle: cos(pi/2) is exact, cos(a + b) of
        // two parameters need not be split.
        // Terms in the order of their text, not GiNaC's run-dependent one:
        // radicals are numbered as they arise, and the output must not vary.
        ex constant = 0;
        CS out{1, 0};
        std::vector<std::pair<std::string, ex>> terms;
        for (size_t i = 0; i < u.nops(); ++i) {
            if (steered(u.op(i), steer))
                terms.emplace_back(text(u.op(i)), u.op(i));
            else
                constant += u.op(i);
        }
        std::sort(terms.begin(), terms.end(), [](const auto &a, const auto &b) { return a.first < b.first; });
        for (auto &t : terms) out = sum_of(out, cos_sin(t.second, steer, angles, where));
        if (constant.is_zero()) return out;
        // A multiple of pi beside a parameter angle (pi/2 - a_f) is split
        // off: cos(pi/2 - a_f) is sin(a_f), which GiNaC does not see.
        ex turns = constant.coeff(Pi, 1), rest = (constant - turns * Pi).expand();
        if (!is_a<numeric>(turns) || turns.is_zero() || rest.has(Pi) || rest.is_zero())
            return sum_of(out, plain(constant));
        return sum_of(sum_of(out, plain(rest)), {cos(turns * Pi), sin(turns * Pi)});
    }
    if (is_a<mul>(u)) {
        ex coeff = 1, rest = 1;
        for (size_t i = 0; i < u.nops(); ++i) (is_a<numeric>(u.op(i)) ? coeff : rest) *= u.op(i);
        // A coefficient of 1 leaves u as it is (g*delta): no multiple angle to expand.
        if (is_a<numeric>(coeff) && ex_to<numeric>(coeff).is_integer() && !coeff.is_zero() && !coeff.is_equal(1)) {
            long n = ex_to<numeric>(coeff).to_long();
            CS one = cos_sin(rest, steer, angles, where);
            if (n < 0) {
                one.second = -one.second;
                n = -n;
            }
            if (n > 8) return plain(u);  // as it stands: the expansion would outgrow it
            CS out = one;
            for (long k = 1; k < n; ++k) out = sum_of(out, one);
            return out;
        }
    }
    if (is_a<function>(u)) {
        std::string name = ex_to<function>(u).get_name();
        if (name == "atan") {
            ex x = on_trig_symbols(u.op(0), steer, angles, where, true);
            ex r = radical(1 + x * x, angles);
            return {1 / r, x / r};
        }
        if (name == "atan2") {
            ex y = on_trig_symbols(u.op(0), steer, angles, where, true);
            ex x = on_trig_symbols(u.op(1), steer, angles, where, true);
            ex r = radical(x * x + y * y, angles);
            return {x / r, y / r};
        }
    }
    // No exact algebraic form (delta^2, exp(delta)): cos and sin of the angle
    // as written, which the derivatives differentiate through the coordinate.
    return plain(u);
}

ex algebraic(const ex &e, std::vector<Angle> &angles, const std::string &where)
{
    if (is_a<power>(e) && is_a<numeric>(e.op(1))) {
        numeric n = ex_to<numeric>(e.op(1));
        if (!n.is_integer() && (2 * n).is_integer()) {
            ex base = algebraic(e.op(0), angles, where);
            return pow(radical(base, angles), (2 * n).to_int());
        }
    }
    struct Each : map_function {
        std::vector<Angle> &angles;
        const std::string &where;
        Each(std::vector<Angle> &a, const std::string &w) : angles(a), where(w) {}
        ex operator()(const ex &x) override { return algebraic(x, angles, where); }
    } each(angles, where);
    return e.map(each);
}

ex on_trig_symbols(const ex &e, const std::vector<SteerSymbol> &steer, std::vector<Angle> &angles, const std::string &where,
                   bool bare)
{
    if (!steered(e, steer)) return algebraic(e, angles, where);
    for (auto &s : steer)
        if (e.is_equal(s.sigma)) {
            if (bare) return e;
            throw gen_error(where, "steering coordinate '" + s.sigma.get_name() + "' appears outside sin, cos, tan, atan or atan2 in '" +
                                       text(e) + "'");
        }
    if (is_a<function>(e)) {
        std::string name = ex_to<function>(e).get_name();
        if (name == "sin" || name == "cos" || name == "tan") {
            CS cs = cos_sin(e.op(0), steer, angles, where);
            if (name == "cos") return cs.first;
            if (name == "sin") return cs.second;
            return cs.second / cs.first;
        }
        if (!bare) throw gen_error(where, "function '" + name + "' of a steering coordinate is not supported here: '" + text(e) + "'");
        // exp(delta), atan(delta) outside sin and cos: as written, its argument on the symbols
    }
    struct Each : map_function {
        const std::vector<SteerSymbol> &steer;
        std::vector<Angle> &angles;
        const std::string &where;
        bool bare;
        Each(const std::vector<SteerSymbol> &s, std::vector<Angle> &a, const std::string &w, bool b)
            : steer(s), angles(a), where(w), bare(b) {}
        ex operator()(const ex &x) override { return on_trig_symbols(x, steer, angles, where, bare); }
    } each(steer, angles, where, bare);
    return e.map(each);
}
