// checks.h: symbolic proofs that the derivation is self-consistent. They run
// on every generation; a failure is a bug in wheelgen, not in the model.
#ifndef GEN_CHECKS_H
#define GEN_CHECKS_H

#include "mechanics.h"

// Throws gen_error at `source` naming the first property that does not hold:
// A S = 0, N S = I, H symmetric, H and h free of theta. (M is symmetric
// by construction: mechanics fills both halves from one Hessian entry.)
void check_mechanics(const Mechanics &k, const std::string &source);

#endif
