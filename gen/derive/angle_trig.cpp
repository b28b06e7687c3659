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

// sqrt(p) for a polynomial p in the angle symbols: a numeric factor times a
// radical symbol whose square is p made canonical and primitive, so that one
// square root has one symbol however it arose.
ex radical(const ex &p, std::vector<Angle> &angles, const std::string &where)
{
    ex r = trig_reduce(p, angles);
    if (!r.info(info_flags::polynomial)) throw gen_error(where, "square root of a non-polynomial '" + text(r) + "': write atan(y/x) as atan2(y, x)");
    if (is_a<numeric>(r)) return sqrt(r);
    numeric scale = r.integer_content();
    ex prim = (r / scale).expand();
    for (auto &a : angles)
        if (a.is_radical() && (a.square - prim).expand().is_zero()) return sqrt(scale) * a.s;
    Angle a{Angle::radical, symbol(temporary_name(Temporary::Radical, angles.size())), symbol(), prim};
    angles.push_back(a);
    return sqrt(scale) * a.s;
}

CS sum_of(const CS &a, const CS &b)
{
    return {(a.first * b.first - a.second * b.second).expand(), (a.second * b.first + a.first * b.second).expand()};
}

}  // namespace

CS cos_sin(const ex &u, const std::vector<SteerSymbol> &steer, std::vector<Angle> &angles, const std::string &where)
{
    if (!steered(u, steer)) return {algebraic(cos(u), angles, where), algebraic(sin(u), angles, where)};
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
        return constant.is_zero() ? out : sum_of(out, {cos(constant), sin(constant)});
    }
    if (is_a<mul>(u)) {
        ex coeff = 1, rest = 1;
        for (size_t i = 0; i < u.nops(); ++i) (is_a<numeric>(u.op(i)) ? coeff : rest) *= u.op(i);
        if (is_a<numeric>(coeff) && ex_to<numeric>(coeff).is_integer() && !coeff.is_zero()) {
            long n = ex_to<numeric>(coeff).to_long();
            CS one = cos_sin(rest, steer, angles, where);
            if (n < 0) {
                one.second = -one.second;
                n = -n;
            }
            if (n > 8) throw gen_error(where, "multiple angle " + text(u) + " is too large to expand");
            CS out = one;
            for (long k = 1; k < n; ++k) out = sum_of(out, one);
            return out;
        }
    }
    if (is_a<function>(u)) {
        std::string name = ex_to<function>(u).get_name();
        if (name == "atan") {
            ex x = on_trig_symbols(u.op(0), steer, angles, where);
            ex r = radical(1 + x * x, angles, where);
            return {1 / r, x / r};
        }
        if (name == "atan2") {
            ex y = on_trig_symbols(u.op(0), steer, angles, where), x = on_trig_symbols(u.op(1), steer, angles, where);
            ex r = radical(x * x + y * y, angles, where);
            return {x / r, y / r};
        }
    }
    throw gen_error(where, "no exact sine and cosine of '" + text(u) +
                               "': write steering angles as sums, integer multiples, atan or atan2 of the coordinates");
}

ex algebraic(const ex &e, std::vector<Angle> &angles, const std::string &where)
{
    if (is_a<power>(e) && is_a<numeric>(e.op(1))) {
        numeric n = ex_to<numeric>(e.op(1));
        if (!n.is_integer() && (2 * n).is_integer()) {
            ex base = algebraic(e.op(0), angles, where);
            return pow(radical(base, angles, where), (2 * n).to_int());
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

ex on_trig_symbols(const ex &e, const std::vector<SteerSymbol> &steer, std::vector<Angle> &angles, const std::string &where)
{
    if (!steered(e, steer)) return algebraic(e, angles, where);
    for (auto &s : steer)
        if (e.is_equal(s.sigma))
            throw gen_error(where, "steering coordinate '" + s.sigma.get_name() + "' appears outside sin, cos, tan, atan or atan2 in '" +
                                       text(e) + "'");
    if (is_a<function>(e)) {
        std::string name = ex_to<function>(e).get_name();
        if (name == "sin" || name == "cos" || name == "tan") {
            CS cs = cos_sin(e.op(0), steer, angles, where);
            if (name == "cos") return cs.first;
            if (name == "sin") return cs.second;
            return cs.second / cs.first;
        }
        throw gen_error(where, "function '" + name + "' of a steering coordinate is not supported here: '" + text(e) + "'");
    }
    struct Each : map_function {
        const std::vector<SteerSymbol> &steer;
        std::vector<Angle> &angles;
        const std::string &where;
        Each(const std::vector<SteerSymbol> &s, std::vector<Angle> &a, const std::string &w) : steer(s), angles(a), where(w) {}
        ex operator()(const ex &x) override { return on_trig_symbols(x, steer, angles, where); }
    } each(steer, angles, where);
    return e.map(each);
}
