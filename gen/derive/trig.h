// trig.h: sines and cosines as symbols. GiNaC has no trig simplifier, so each
// angle coordinate gets symbols s, c and expressions are reduced modulo
// s^2 + c^2 = 1, which gives a canonical form for polynomials in (s, c).
#ifndef GEN_TRIG_H
#define GEN_TRIG_H

#include <ginac/ginac.h>
#include <map>
#include <set>
#include <vector>

// An angle coordinate with its sine and cosine symbols; or a radical: a
// symbol s standing for sqrt(square), square a polynomial in the angle
// symbols (cos atan2(y, x) = x / s), reduced modulo s^2 = square.
struct Angle {
    static constexpr size_t radical = static_cast<size_t>(-1);
    size_t index;  // position of the angle in q; radical for a radical
    GiNaC::symbol s, c;
    GiNaC::ex square = 0;
    bool is_radical() const { return index == radical; }
};

// Reduce e (a rational function) so that no s (sine or radical) appears with degree above 1;
// numerator and denominator are reduced separately, then cancelled.
GiNaC::ex trig_reduce(const GiNaC::ex &e, const std::vector<Angle> &angles);

// e expanded and reduced modulo s^2 + c^2 = 1 without normal(): square roots
// and reciprocals of sums are kept as atoms. Equal to trig_reduce for Laurent
// polynomials; otherwise valid but not canonical, so never a zero test: for
// the large products S^T M S, where normal()'s gcds would cost seconds.
GiNaC::ex trig_expand(const GiNaC::ex &e, const std::vector<Angle> &angles);

// True if e vanishes identically on the circles s^2 + c^2 = 1.
bool trig_is_zero(const GiNaC::ex &e, const std::vector<Angle> &angles);

// The symbols e holds, found in one walk of it (a has() per symbol walks e
// once for each).
using Symbols = std::set<GiNaC::ex, GiNaC::ex_is_less>;
Symbols symbols_in(const GiNaC::ex &e);

// The coordinates, ascending, that an expression holding `held` varies with:
// those it holds, and those of the angles whose sine or cosine it holds. A
// radical (a square root of angle functions) may hold any: then all of them.
std::vector<size_t> varies_with(const Symbols &held, const std::vector<GiNaC::symbol> &q,
                                const std::vector<Angle> &angles);

// A sum's or product's pairs (rest, numeric coefficient or exponent), which
// GiNaC keeps protected: op() would build each recombined term anew.
class PairsOf : GiNaC::expairseq {
public:
    static const GiNaC::epvector &of(const GiNaC::expairseq &s) { return s.*(&PairsOf::seq); }
};
inline const GiNaC::epvector &pairs_of(const GiNaC::expairseq &s) { return PairsOf::of(s); }

// d e / d x, the value of e.diff(x), differentiating only the terms and
// factors that hold x.
GiNaC::ex derivative(const GiNaC::ex &e, const GiNaC::symbol &x);

// derivative(e, x) for each x of xs that e holds, in one walk of e rather
// than one per symbol: the locals of a straight-line program read dozens of
// others, and a local can be a sum of thousands of terms.
using Gradient = std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less>;
Gradient derivatives(const GiNaC::ex &e, const Symbols &xs);

// The partial derivative with respect to coordinate q_k, angles by the chain
// rule: d/dtheta = c d/ds - s d/dc.
GiNaC::ex partial(const GiNaC::ex &e, size_t k, const std::vector<GiNaC::symbol> &q,
                  const std::vector<Angle> &angles);

// The time derivative of e(q) along qdot (rates other than qdot held fixed).
GiNaC::ex along(const GiNaC::ex &e, const std::vector<GiNaC::symbol> &q, const std::vector<Angle> &angles,
                const GiNaC::exvector &qdot);

#endif
