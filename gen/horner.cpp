// horner.cpp: recursive Horner nesting.
#include "horner.h"
#include "expr_ir.h"

#include <algorithm>
#include <map>

using namespace GiNaC;

namespace {

// A monomial as number * product of base^exponent.
struct Monomial {
    numeric coeff = 1;
    std::map<size_t, std::pair<ex, numeric>> powers;  // canonical node id -> (base, exponent)
};

// Bases are told apart by their canonical node, which GiNaC's run-dependent
// operand order does not change. The order of powers is GiNaC's to impose
// (their product is canonical), so ids may be visited in any order.
Monomial split(const ex &term, Arena &arena)
{
    Monomial m;
    exvector factors = is_a<mul>(term) ? exvector(term.begin(), term.end()) : exvector{term};
    for (const ex &f : factors) {
        if (is_a<numeric>(f)) {
            m.coeff *= ex_to<numeric>(f);
        } else if (is_a<power>(f) && is_a<numeric>(f.op(1))) {
            m.powers[arena.as_node(arena.convert(f.op(0)))->id] = {f.op(0), ex_to<numeric>(f.op(1))};
        } else {
            m.powers[arena.as_node(arena.convert(f))->id] = {f, 1};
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
    for (auto &[id, bp] : ms[0].powers) {
        numeric lo = bp.second;
        bool shared = true;
        for (auto &m : ms) {
            auto it = m.powers.find(id);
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

// A term with the positions in vars of the variables it holds, ascending.
struct Term {
    ex e;
    std::vector<size_t> vars;
};

// The terms of an expanded polynomial are grouped by their degree in each
// variable in turn: one pass over the terms per level, instead of a coeff()
// walk of the whole expression per degree. A level whose variable no term
// holds would group them all at degree 0 and change nothing: the terms go
// straight to the next variable one of them holds, so a term costs a look per
// variable of its own, not one per variable of vars (as many as the angles).
ex nest(const std::vector<Term> &terms, const std::vector<symbol> &vars, size_t i)
{
    auto leaf = [&] {
        ex sum = 0;
        for (const Term &t : terms) sum += t.e;
        return common_factors(sum);
    };
    size_t next = vars.size();
    for (const Term &t : terms) {
        auto it = std::lower_bound(t.vars.begin(), t.vars.end(), i);
        if (it != t.vars.end()) next = std::min(next, *it);
    }
    if (next == vars.size() || terms.empty()) return leaf();
    i = next;
    const symbol &x = vars[i];
    std::map<int, std::vector<Term>> by_degree;
    for (const Term &t : terms) {
        int k = t.e.degree(x);
        if (k < 0 || t.e.ldegree(x) != k) return leaf();  // not a monomial in x: leave the rest as it is
        by_degree[k].push_back({k == 0 ? t.e : t.e.coeff(x, k), t.vars});
    }
    int lo = by_degree.begin()->first, hi = by_degree.rbegin()->first;
    ex result = 0;
    for (int k = hi; k >= lo; --k) {
        auto it = by_degree.find(k);
        result = result * x + (it == by_degree.end() ? ex(0) : nest(it->second, vars, i + 1));
    }
    return lo > 0 ? result * pow(x, lo) : result;
}

void symbols_of(const ex &e, const std::map<ex, size_t, ex_is_less> &index, std::vector<size_t> &out)
{
    if (is_a<symbol>(e)) {
        auto it = index.find(e);
        if (it != index.end()) out.push_back(it->second);
        return;
    }
    for (const ex &o : e) symbols_of(o, index, out);
}

}  // namespace

ex horner(const ex &e, const std::vector<symbol> &vars)
{
    ex x = e.expand();
    exvector terms;
    if (is_a<add>(x))
        terms.assign(x.begin(), x.end());
    else if (!x.is_zero())
        terms.push_back(x);
    std::map<ex, size_t, ex_is_less> index;
    for (size_t i = 0; i < vars.size(); ++i) index.emplace(vars[i], i);  // a repeated variable: its first place
    std::vector<Term> held;
    for (const ex &t : terms) {
        Term h{t, {}};
        symbols_of(t, index, h.vars);
        std::sort(h.vars.begin(), h.vars.end());
        h.vars.erase(std::unique(h.vars.begin(), h.vars.end()), h.vars.end());
        held.push_back(h);
    }
    return nest(held, vars, 0);
}
