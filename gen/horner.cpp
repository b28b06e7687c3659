// horner.cpp: recursive Horner nesting.
#include "horner.h"
#include "expr_ir.h"

#include <map>

using namespace GiNaC;

namespace {

// A monomial as number * product of base^exponent.
struct Monomial {
    numeric coeff = 1;
    std::map<std::string, std::pair<ex, numeric>> powers;  // canonical key -> (base, exponent)
};

// Keys come from the canonical form, so the choices below do not depend on
// GiNaC's run-dependent operand order.
Monomial split(const ex &term, Arena &arena)
{
    Monomial m;
    exvector factors = is_a<mul>(term) ? exvector(term.begin(), term.end()) : exvector{term};
    for (const ex &f : factors) {
        if (is_a<numeric>(f)) {
            m.coeff *= ex_to<numeric>(f);
        } else if (is_a<power>(f) && is_a<numeric>(f.op(1))) {
            m.powers[arena.as_node(arena.convert(f.op(0)))->key] = {f.op(0), ex_to<numeric>(f.op(1))};
        } else {
            m.powers[arena.as_node(arena.convert(f))->key] = {f, 1};
        }
    }
    return m;
}

// Pull the factors every term shares out of a sum: 2 L m_w/d + 2 L I_w/(r^2 d)
// -> 2 L/d (m_w + I_w/r^2). GiNaC's collect_common_factors does this too, but
// its sign choice follows GiNaC's run-dependent term order; here the sum's
// canonical orientation decides, so files are byte-stable.
ex common_factors(const ex &e)
{
    if (!is_a<add>(e)) return e;
    Arena arena;
    exvector terms(e.begin(), e.end());
    std::vector<Monomial> ms;
    for (auto &t : terms) ms.push_back(split(t, arena));
    ex common = 1;
    for (auto &[key, bp] : ms[0].powers) {
        numeric lo = bp.second;
        bool shared = true;
        for (auto &m : ms) {
            auto it = m.powers.find(key);
            if (it == m.powers.end() || it->second.second.is_negative() != lo.is_negative() ||
                !it->second.second.is_integer()) {
                shared = false;
                break;
            }
            numeric x = it->second.second;
            if (abs(x) < abs(lo)) lo = x;
        }
        if (shared) common *= pow(bp.first, lo);
    }
    numeric g = 0;
    bool rational = true;
    for (auto &m : ms) rational = rational && m.coeff.is_rational();
    if (rational) {
        numeric num = 0, den = 1;
        for (auto &m : ms) {
            num = gcd(num, m.coeff.numer());
            den = lcm(den, m.coeff.denom());
        }
        g = num / den;
    } else {
        g = 1;
    }
    if (arena.convert(e).coeff.is_negative()) g = -g;
    common *= g;
    if (common.is_equal(1)) return e;
    ex rest = 0;
    for (auto &t : terms) rest += (t / common).expand();
    return common * rest;
}

ex nest(const ex &e, const std::vector<symbol> &vars, size_t i)
{
    if (i == vars.size()) return common_factors(e);
    const symbol &x = vars[i];
    if (!e.has(x)) return nest(e, vars, i + 1);
    int lo = e.ldegree(x), hi = e.degree(x);
    if (lo < 0) return common_factors(e);  // not a polynomial in x: leave it
    ex result = 0;
    for (int k = hi; k >= lo; --k) result = result * x + nest(e.coeff(x, k), vars, i + 1);
    return lo > 0 ? result * pow(x, lo) : result;
}

}  // namespace

ex horner(const ex &e, const std::vector<symbol> &vars)
{
    return nest(e.expand(), vars, 0);
}
