// trig.cpp: reduction modulo s^2 + c^2 = 1, and derivatives through (s, c).
#include "trig.h"

#include <map>

using namespace GiNaC;

namespace {

// Square roots and functions of the angle symbols (cos atan2(y, x) =
// x / sqrt(x^2 + y^2)) are atoms to the reduction: GiNaC has no degree in s
// of sqrt(1 - s^2). Each becomes a fresh symbol, keyed by its canonical form.
struct Atoms : map_function {
    exmap to_symbol, back;
    bool denominators = false;  // also 1/(a + b): trig_expand's atoms
    ex operator()(const ex &e) override
    {
        bool atom = is_a<function>(e) ||
                    (is_a<power>(e) && !(is_a<numeric>(e.op(1)) && ex_to<numeric>(e.op(1)).is_integer())) ||
                    (denominators && is_a<power>(e) && is_a<add>(e.op(0)) && is_a<numeric>(e.op(1)) &&
                     ex_to<numeric>(e.op(1)).is_negative());
        if (!atom) return e.map(*this);
        auto it = to_symbol.find(e);
        if (it != to_symbol.end()) return it->second;
        symbol t;
        to_symbol[e] = t;
        back[t] = e;
        return t;
    }
};

bool has_atoms(const ex &e)
{
    if (is_a<function>(e)) return true;
    if (is_a<power>(e) && !(is_a<numeric>(e.op(1)) && ex_to<numeric>(e.op(1)).is_integer())) return true;
    for (size_t i = 0; i < e.nops(); ++i)
        if (has_atoms(e.op(i))) return true;
    return false;
}

ex reduce_plain(const ex &p, const std::vector<Angle> &angles);

// The angles with, for each sine of a constant among the atoms (sin a_f of a
// parameter a_f), one more whose symbols are that sine's and its cosine's, so
// that sin(a_f)^2 + cos(a_f)^2 reduces like any angle's. They live only
// inside one reduction: their index names no coordinate.
std::vector<Angle> with_constant_angles(Atoms &atoms, const std::vector<Angle> &angles)
{
    std::vector<Angle> out = angles;
    // A radical's square enters the reduction: its atoms must be the same symbols.
    for (Angle &a : out)
        if (a.is_radical() && has_atoms(a.square)) a.square = atoms(a.square);
    exmap found = atoms.to_symbol;  // a copy: cosines may be added below
    for (auto &[e, t] : found) {
        if (!is_a<function>(e) || ex_to<function>(e).get_name() != "sin") continue;
        ex c = cos(e.op(0));
        if (!is_a<function>(c)) continue;  // GiNaC evaluated it: not an atom
        auto it = atoms.to_symbol.find(c);
        if (it == atoms.to_symbol.end()) {
            symbol u;
            it = atoms.to_symbol.emplace(c, u).first;
            atoms.back[u] = c;
        }
        out.push_back({Angle::radical - 1, ex_to<symbol>(t), ex_to<symbol>(it->second)});
    }
    return out;
}

ex reduce_polynomial(const ex &p, const std::vector<Angle> &angles)
{
    if (!has_atoms(p)) return reduce_plain(p, angles);
    Atoms atoms;
    ex hidden = atoms(p.expand());
    return reduce_plain(hidden, with_constant_angles(atoms, angles)).subs(atoms.back);
}

// The reduction is linear, so it runs term by term: a term holds few angles,
// and each costs a look at its own factors, never a coeff() walk of the whole
// sum per angle (which made the reduced H and h of a robot with n wheels cost
// n^2). The passes run in the order radicals first (their squares bring in the
// angles' sines), then the angles, each in the order of `angles`: a term that
// one pass rewrites goes on through the later passes only. Only the angles
// whose sines the expression holds, or the squares of the radicals it holds,
// get a pass: the others would change nothing, and a pass for each of the
// robot's angles would make each of M's entries cost n.
struct Passes {
    std::vector<const Angle *> order;
    std::map<ex, size_t, ex_is_less> of_sine;  // sine or radical symbol -> its pass

    Passes(const ex &e, const std::vector<Angle> &angles)
    {
        Symbols held = symbols_in(e);
        std::vector<bool> taken(angles.size(), false);
        for (bool grew = true; grew;) {  // a radical's square may hold another radical
            grew = false;
            for (size_t i = 0; i < angles.size(); ++i) {
                const Angle &a = angles[i];
                if (!a.is_radical() || taken[i] || !held.count(a.s)) continue;
                taken[i] = grew = true;
                Symbols more = symbols_in(a.square);
                held.insert(more.begin(), more.end());
            }
        }
        for (int radicals = 1; radicals >= 0; --radicals)
            for (const Angle &a : angles)
                if (a.is_radical() == bool(radicals) && held.count(a.s)) {
                    of_sine.emplace(a.s, order.size());
                    order.push_back(&a);
                }
    }

    // The first pass from `from` on that finds a sine squared or higher in the
    // monomial t, and that power; none: order.size().
    size_t next(const ex &t, size_t from, int &degree) const
    {
        size_t best = order.size();
        auto look = [&](const ex &f) {
            if (!is_a<power>(f) || !is_a<numeric>(f.op(1)) || !ex_to<numeric>(f.op(1)).is_pos_integer()) return;
            auto it = of_sine.find(f.op(0));
            if (it == of_sine.end() || it->second < from || it->second >= best) return;
            int k = ex_to<numeric>(f.op(1)).to_int();
            if (k < 2) return;
            best = it->second;
            degree = k;
        };
        if (is_a<mul>(t))
            for (const ex &f : t) look(f);
        else
            look(t);
        return best;
    }

    // t reduced by the passes from `from` on, its terms appended to out.
    void reduce(const ex &t, size_t from, exvector &out) const
    {
        int k = 0;
        size_t i = next(t, from, k);
        if (i == order.size()) {
            out.push_back(t);
            return;
        }
        const Angle &a = *order[i];
        ex square = a.is_radical() ? a.square : 1 - a.c * a.c;
        ex e = (t.coeff(a.s, k) * pow(a.s, k % 2) * pow(square, k / 2)).expand();
        if (is_a<add>(e))
            for (const ex &u : e) reduce(u, i + 1, out);
        else
            reduce(e, i + 1, out);
    }
};

ex reduce_plain(const ex &p, const std::vector<Angle> &angles)
{
    ex e = p.expand();
    if (is_a<numeric>(e)) return e;
    Passes passes(e, angles);
    exvector terms;
    if (is_a<add>(e))
        for (const ex &t : e) passes.reduce(t, 0, terms);
    else
        passes.reduce(e, 0, terms);
    return ex(add(terms)).expand();
}

// True if every denominator in the expanded e is a monomial (1/r, 1/d^2):
// then e is a Laurent polynomial, whose expanded form is canonical, and no
// normal() (the costly part of a derivation) is needed.
// A negative power of a radical is not: 1/rho^2 = 1/(its square), a sum.
bool laurent(const ex &e, const std::vector<Angle> &angles)
{
    if (is_a<power>(e)) {
        const ex &x = e.op(1);
        if (is_a<numeric>(x) && ex_to<numeric>(x).is_negative()) {
            for (const Angle &a : angles)
                if (a.is_radical() && e.op(0).is_equal(a.s)) return false;
            return !is_a<add>(e.op(0)) && laurent(e.op(0), angles);
        }
    }
    for (size_t i = 0; i < e.nops(); ++i)
        if (!laurent(e.op(i), angles)) return false;
    return true;
}

}  // namespace

ex trig_reduce(const ex &e, const std::vector<Angle> &angles)
{
    ex x = e.expand();
    if (laurent(x, angles)) return reduce_polynomial(x, angles);
    ex nd = e.normal().numer_denom();
    ex n = reduce_polynomial(nd.op(0), angles);
    ex d = reduce_polynomial(nd.op(1), angles);
    if (n.is_zero()) return 0;
    return (n / d).normal();
}

ex trig_expand(const ex &e, const std::vector<Angle> &angles)
{
    ex x = e.expand();
    if (laurent(x, angles)) return reduce_polynomial(x, angles);
    Atoms atoms;
    atoms.denominators = true;
    ex hidden = atoms(x);
    return reduce_plain(hidden, with_constant_angles(atoms, angles)).subs(atoms.back);
}

bool trig_is_zero(const ex &e, const std::vector<Angle> &angles)
{
    ex x = e.expand();
    if (laurent(x, angles)) return reduce_polynomial(x, angles).is_zero();
    ex n = e.normal().numer();
    return reduce_polynomial(n, angles).is_zero();
}

// GiNaC differentiates every term of a sum and, in a product, every factor,
// building one product per factor even where its derivative is zero: on an
// expanded kinetic energy most terms lack x, and a term holds x in one factor.
ex derivative(const ex &e, const symbol &x)
{
    if (is_a<add>(e)) {
        exvector terms;
        for (const expair &p : pairs_of(ex_to<expairseq>(e)))
            if (p.rest.has(x)) terms.push_back(derivative(p.rest, x) * p.coeff);
        return add(terms);
    }
    if (is_a<mul>(e)) {
        exvector factors(e.begin(), e.end());
        size_t holder = factors.size();
        for (size_t i = 0; i < factors.size(); ++i)
            if (factors[i].has(x)) {
                if (holder != factors.size()) return e.diff(x);  // x in two factors: the product rule
                holder = i;
            }
        if (holder == factors.size()) return 0;
        factors[holder] = derivative(factors[holder], x);
        return mul(factors);
    }
    return e.diff(x);
}

Gradient derivatives(const ex &e, const Symbols &xs)
{
    Gradient out;
    if (is_a<add>(e)) {
        std::map<ex, exvector, ex_is_less> terms;
        for (const expair &p : pairs_of(ex_to<expairseq>(e)))
            for (auto &[x, d] : derivatives(p.rest, xs)) terms[x].push_back(d * p.coeff);
        for (auto &[x, t] : terms) out[x] = add(t);
        return out;
    }
    if (is_a<mul>(e)) {
        exvector factors(e.begin(), e.end());
        std::vector<Gradient> g(factors.size());
        std::map<ex, std::vector<size_t>, ex_is_less> holders;
        for (size_t i = 0; i < factors.size(); ++i) {
            g[i] = derivatives(factors[i], xs);
            for (auto &[x, d] : g[i]) holders[x].push_back(i);
        }
        for (auto &[x, at] : holders) {
            if (at.size() > 1) {  // as derivative(): the product rule
                out[x] = e.diff(ex_to<symbol>(x));
                continue;
            }
            exvector f = factors;
            f[at[0]] = g[at[0]][x];
            out[x] = mul(f);
        }
        return out;
    }
    if (is_a<symbol>(e)) {
        if (xs.count(e)) out[e] = 1;
        return out;
    }
    for (const ex &x : symbols_in(e))
        if (xs.count(x)) out[x] = e.diff(ex_to<symbol>(x));
    return out;
}

// Derivatives are the costly part of a derivation: skip the symbols e lacks.
ex partial(const ex &e, size_t k, const std::vector<symbol> &q, const std::vector<Angle> &angles)
{
    ex d = e.has(q[k]) ? derivative(e, q[k]) : ex(0);
    for (const Angle &a : angles) {
        if (a.is_radical()) {
            // d sqrt(p) = dp / (2 sqrt(p))
            if (e.has(a.s)) d += derivative(e, a.s) * partial(a.square, k, q, angles) / (2 * a.s);
            continue;
        }
        if (a.index != k) continue;
        if (e.has(a.s)) d += a.c * derivative(e, a.s);
        if (e.has(a.c)) d -= a.s * derivative(e, a.c);
    }
    return d;
}

namespace {

void collect(const ex &e, Symbols &out)
{
    if (is_a<symbol>(e)) out.insert(e);
    for (const ex &o : e) collect(o, out);
}

}  // namespace

Symbols symbols_in(const ex &e)
{
    Symbols out;
    collect(e, out);
    return out;
}

std::vector<size_t> varies_with(const Symbols &held, const std::vector<symbol> &q, const std::vector<Angle> &angles)
{
    std::vector<bool> in(q.size(), false);
    for (size_t i = 0; i < q.size(); ++i) in[i] = held.count(q[i]);
    for (const Angle &a : angles) {
        if (a.is_radical()) {
            if (held.count(a.s)) in.assign(q.size(), true);
            continue;
        }
        if (held.count(a.s) || held.count(a.c)) in[a.index] = true;
    }
    std::vector<size_t> out;
    for (size_t i = 0; i < in.size(); ++i)
        if (in[i]) out.push_back(i);
    return out;
}

// Only the coordinates e varies with: a partial() per coordinate of the robot
// would cost n^2 over S dot's entries.
ex along(const ex &e, const std::vector<symbol> &q, const std::vector<Angle> &angles, const exvector &qdot)
{
    ex d = 0;
    for (size_t k : varies_with(symbols_in(e), q, angles))
        if (!qdot[k].is_zero()) d += partial(e, k, q, angles) * qdot[k];
    return d;
}
