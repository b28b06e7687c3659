// angle_trig.h: model-file expressions of the steering coordinates written on
// their sine and cosine symbols, exactly. cos and sin of an angle sum expand by
// the addition formulas, those of atan and atan2 become algebraic
// (cos atan2(y, x) = x / sqrt(x^2 + y^2)), and tan sigma becomes s / c, so
// that trig_reduce sees rational functions of (s, c) and square roots of them.
#ifndef GEN_ANGLE_TRIG_H
#define GEN_ANGLE_TRIG_H

#include "trig.h"

#include <ginac/ginac.h>
#include <string>
#include <utility>
#include <vector>

// A steering coordinate and its (s, c) symbols.
struct SteerSymbol {
    GiNaC::symbol sigma;
    Angle angle;
};

// New radicals (sqrt of a polynomial in the angle symbols) are appended to
// `angles` as Angle::radical entries, one per distinct square, named sqrtN.

// (cos u, sin u); also for constant u, where cos atan2(y, x) still has the
// algebraic form and plain angles (pi/2, alpha) are left to GiNaC. Where u
// has no exact algebraic form (sigma^2, exp sigma, a root of a quotient),
// cos u and sin u as written: the derivatives go through the coordinate.
std::pair<GiNaC::ex, GiNaC::ex> cos_sin(const GiNaC::ex &u, const std::vector<SteerSymbol> &steer,
                                        std::vector<Angle> &angles, const std::string &where);

// e with every sin, cos and tan of a steering-dependent argument rewritten
// on the symbols. A steering coordinate outside a trigonometric function
// stays as it is with `bare` (a wheel's expressions); without it (a
// velocity's row) it is refused with gen_error at `where`.
GiNaC::ex on_trig_symbols(const GiNaC::ex &e, const std::vector<SteerSymbol> &steer, std::vector<Angle> &angles,
                          const std::string &where, bool bare = false);

// e with every square root (and its odd powers) of a polynomial written on
// radical symbols, so that sqrt(Lw^2 + W^2/4) in a model file and the one
// behind cos atan2(W/2, Lw) are one symbol.
GiNaC::ex algebraic(const GiNaC::ex &e, std::vector<Angle> &angles, const std::string &where);

#endif
