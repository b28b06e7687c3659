// model_bounds.h: the bounds wheelgen holds a model to. They are the
// runtime's own limits (runtime/model/model_limits.h, plain C), which it
// holds a run's parameters to: one statement of each for both sides.
#ifndef GEN_MODEL_BOUNDS_H
#define GEN_MODEL_BOUNDS_H

#include "model_limits.h"

// Magnitudes beyond this are no physical quantity in SI units.
constexpr double magnitude_limit = WS_MODEL_ABSURD;

// A reduced mass matrix is definite while each pivot of its L D L^T exceeds
// this fraction of its largest diagonal entry.
constexpr double definiteness_threshold = WS_MODEL_PIVOT_TOL;

#endif
