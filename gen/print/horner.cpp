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

// A term with the positions in vars of the variables it holds, ascending
// (shared by the coefficients split off it, which hold fewer: a position
// already nested on is never looked up again).
struct Term {
    ex e;
    const std::vector<size_t> *vars;
    // The first variable at or after position i that the term holds; none: n.
    size_t first(size_t i, size_t n) const
    {
        auto it = std::lower_bound(vars->begin(), vars->end(), i);
        return it == vars->end() ? n : *it;
    }
};

using Terms = std::vector<Term>;

void sort_by_first(Terms &t, size_t i, size_t n)
{
    std::stable_sort(t.begin(), t.end(), [&](const Term &a, const Term &b) { return a.first(i, n) < b.first(i, n); });
}

// The terms of an expanded polynomial are grouped by their degree in each
// variable in turn, terms [b, e) sorted by their first variable at or after
// vars[i]. A level whose variable a term lacks would put it at degree 0
// unchanged: so a level looks only at the terms that hold its variable (the
// front of the range), the rest go on to the next level as they are, and a
// level no term holds is skipped. A term costs a look per variable it holds,
// not one per variable of vars (as many as the angles).
ex nest(const Term *b, const Term *e, const std::vector<symbol> &vars, size_t i)
{
    size_t n = vars.size();
    auto leaf = [&] {
        ex sum = 0;
        for (const Term *t = b; t != e; ++t) sum += t->e;
        return common_factors(sum);
    };
    if (b == e || (i = b->first(i, n)) == n) return leaf();
    const symbol &x = vars[i];
    const Term *rest = b;
    while (rest != e && rest->first(i, n) == i) ++rest;
    std::map<int, Terms> by_degree;
    for (const Term *t = b; t != rest; ++t) {
        // x under a root (regularized friction) has no degree: no monomial either.
        if (under_root(t->e, x)) return leaf();
        int k = t->e.degree(x);
        if (k < 0 || t->e.ldegree(x) != k) return leaf();  // not a monomial in x: leave the rest as it is
        by_degree[k].push_back({k == 0 ? t->e : t->e.coeff(x, k), t->vars});
    }
    for (auto &[k, terms] : by_degree) sort_by_first(terms, i + 1, n);
    // Degree 0: the rest, already in order, and any term holding x only inside
    // an atom (degree 0), merged in.
    Terms zero;
    auto z = by_degree.find(0);
    if (z != by_degree.end()) {
        zero = z->second;
        zero.insert(zero.end(), rest, e);
        sort_by_first(zero, i + 1, n);
    }
    int lo = rest != e ? 0 : by_degree.begin()->first, hi = by_degree.rbegin()->first;
    ex result = 0;
    for (int k = hi; k >= lo; --k) {
        ex c;
        if (k == 0)
            c = z != by_degree.end() ? nest(zero.data(), zero.data() + zero.size(), vars, i + 1) : nest(rest, e, vars, i + 1);
        else {
            auto it = by_degree.find(k);
            c = it == by_degree.end() ? ex(0) : nest(it->second.data(), it->second.data() + it->second.size(), vars, i + 1);
        }
        result = result * x + c;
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

bool under_root(const ex &e, const symbol &x)
{
    if (is_a<power>(e) && !(is_a<numeric>(e.op(1)) && ex_to<numeric>(e.op(1)).is_integer())) return e.op(0).has(x);
    for (const ex &o : e)
        if (under_root(o, x)) return true;
    return false;
}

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
    std::vector<std::vector<size_t>> held(terms.size());
    Terms all;
    for (size_t j = 0; j < terms.size(); ++j) {
        symbols_of(terms[j], index, held[j]);
        std::sort(held[j].begin(), held[j].end());
        held[j].erase(std::unique(held[j].begin(), held[j].end()), held[j].end());
        all.push_back({terms[j], &held[j]});
    }
    sort_by_first(all, 0, vars.size());
    return nest(all.data(), all.data() + all.size(), vars, 0);
}
