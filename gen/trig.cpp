// trig.cpp: reduction modulo s^2 + c^2 = 1, and derivatives through (s, c).
#include "trig.h"

using namespace GiNaC;

namespace {

ex reduce_polynomial(const ex &p, const std::vector<Angle> &angles)
{
    ex e = p.expand();
    for (const Angle &a : angles) {
        if (!e.has(a.s)) continue;
        int deg = e.degree(a.s);
        if (deg < 2) continue;
        ex out = 0;
        for (int k = 0; k <= deg; ++k) {
            ex coeff = e.coeff(a.s, k);
            if (coeff.is_zero()) continue;
            out += coeff * pow(a.s, k % 2) * pow(1 - a.c * a.c, k / 2);
        }
        e = out.expand();
    }
    return e;
}

// True if every denominator in the expanded e is a monomial (1/r, 1/d^2):
// then e is a Laurent polynomial, whose expanded form is canonical, and no
// normal() (the costly part of a derivation) is needed.
bool laurent(const ex &e)
{
    if (is_a<power>(e)) {
        const ex &x = e.op(1);
        if (is_a<numeric>(x) && ex_to<numeric>(x).is_negative()) return !is_a<add>(e.op(0)) && laurent(e.op(0));
    }
    for (size_t i = 0; i < e.nops(); ++i)
        if (!laurent(e.op(i))) return false;
    return true;
}

}  // namespace

ex trig_reduce(const ex &e, const std::vector<Angle> &angles)
{
    ex x = e.expand();
    if (laurent(x)) return reduce_polynomial(x, angles);
    ex nd = e.normal().numer_denom();
    ex n = reduce_polynomial(nd.op(0), angles);
    ex d = reduce_polynomial(nd.op(1), angles);
    if (n.is_zero()) return 0;
    return (n / d).normal();
}

bool trig_is_zero(const ex &e, const std::vector<Angle> &angles)
{
    ex x = e.expand();
    if (laurent(x)) return reduce_polynomial(x, angles).is_zero();
    ex n = e.normal().numer();
    return reduce_polynomial(n, angles).is_zero();
}

// Derivatives are the costly part of a derivation: skip the symbols e lacks.
ex partial(const ex &e, size_t k, const std::vector<symbol> &q, const std::vector<Angle> &angles)
{
    ex d = e.has(q[k]) ? e.diff(q[k]) : ex(0);
    for (const Angle &a : angles) {
        if (a.index != k) continue;
        if (e.has(a.s)) d += a.c * e.diff(a.s);
        if (e.has(a.c)) d -= a.s * e.diff(a.c);
    }
    return d;
}

ex along(const ex &e, const std::vector<symbol> &q, const std::vector<Angle> &angles, const exvector &qdot)
{
    ex d = 0;
    for (size_t k = 0; k < q.size(); ++k)
        if (!qdot[k].is_zero()) d += partial(e, k, q, angles) * qdot[k];
    return d;
}
