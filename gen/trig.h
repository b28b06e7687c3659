// trig.h: sines and cosines as symbols. GiNaC has no trig simplifier, so each
// angle coordinate gets symbols s, c and expressions are reduced modulo
// s^2 + c^2 = 1, which gives a canonical form for polynomials in (s, c).
#ifndef GEN_TRIG_H
#define GEN_TRIG_H

#include <ginac/ginac.h>
#include <vector>

struct Angle {
    size_t index;  // position of the angle in q
    GiNaC::symbol s, c;
};

// Reduce e (a rational function) so that no s appears with degree above 1;
// numerator and denominator are reduced separately, then cancelled.
GiNaC::ex trig_reduce(const GiNaC::ex &e, const std::vector<Angle> &angles);

// True if e vanishes identically on the circles s^2 + c^2 = 1.
bool trig_is_zero(const GiNaC::ex &e, const std::vector<Angle> &angles);

// The partial derivative with respect to coordinate q_k, angles by the chain
// rule: d/dtheta = c d/ds - s d/dc.
GiNaC::ex partial(const GiNaC::ex &e, size_t k, const std::vector<GiNaC::symbol> &q,
                  const std::vector<Angle> &angles);

// The time derivative of e(q) along qdot (rates other than qdot held fixed).
GiNaC::ex along(const GiNaC::ex &e, const std::vector<GiNaC::symbol> &q, const std::vector<Angle> &angles,
                const GiNaC::exvector &qdot);

#endif
