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

// The expressions to evaluate, prepared once per model: rhs's entries and
// the expanded terms of H and h, whose expansion costs more than any one
// evaluation.
class Reference {
public:
    Reference(const Model &m, const Mechanics &k);
    // Both throw std::runtime_error if a size does not match the model.
    EvalResult evaluate(const EvalPoint &x, int digits) const;
    std::vector<GiNaC::numeric> rhs(const EvalPoint &x, int digits) const;

private:
    const Model &m_;
    const Mechanics &k_;
    GiNaC::exvector rhs_;
    std::vector<GiNaC::exvector> H_terms_, h_terms_;  // one list of terms per entry

    GiNaC::exmap inputs(const EvalPoint &x) const;
    std::vector<GiNaC::numeric> rhs_at(const GiNaC::exmap &at) const;
};

#endif
