// evaluate.h: the derivation's own results evaluated in CLN arithmetic at
// many digits: the reference that the generated double and float code is
// checked against. It reads Mechanics, not the printed form, so mistakes of
// the shaping, CSE and printing stages show up as differences.
#ifndef GEN_EVALUATE_H
#define GEN_EVALUATE_H

#include "mechanics.h"
#include "model.h"

#include <ginac/ginac.h>
#include <vector>

struct EvalPoint {
    std::vector<GiNaC::numeric> q, nu, tau, params;  // exact inputs
};

struct EvalResult {
    std::vector<GiNaC::numeric> rhs, H, h;  // as the generated functions lay them out
    // Largest sum of |terms| of an entry of H, of h, in expanded form: the
    // size of what floating point adds up, which bounds its rounding error
    // even where terms cancel (h nearly vanishes near a trailing castor).
    double H_terms = 0, h_terms = 0;
};

// Throws std::runtime_error if a size does not match the model.
EvalResult evaluate_reference(const Model &m, const Mechanics &k, const EvalPoint &x, int digits);

#endif
