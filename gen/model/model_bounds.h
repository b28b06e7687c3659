// model_bounds.h: the bounds wheelgen holds a model to, which the runtime holds a
// run's parameters to as well.
#ifndef GEN_MODEL_BOUNDS_H
#define GEN_MODEL_BOUNDS_H

// Magnitudes beyond this are no physical quantity in SI units, and would wreck
// the conditioning of the generated equations.
constexpr double magnitude_limit = 1e12;

// A reduced mass matrix is definite while each Cholesky pivot exceeds this
// fraction of its largest diagonal entry: below it, a solve with H keeps
// fewer than 4 of double's 16 digits.
constexpr double definiteness_threshold = 1e-12;

#endif
