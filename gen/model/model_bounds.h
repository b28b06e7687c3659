// model_bounds.h: the bounds wheelgen holds a model to. They are the
// runtime's own limits (runtime/model/model_limits.h, plain C), which it
// holds a run's parameters to: one statement of each for both sides; and the
// sizes the generator can be driven to, each checked before the work.
#ifndef GEN_MODEL_BOUNDS_H
#define GEN_MODEL_BOUNDS_H

#include "model_limits.h"

#include <cstddef>

// Magnitudes beyond this are no physical quantity in SI units.
constexpr double magnitude_limit = WS_MODEL_ABSURD;

// A reduced mass matrix is definite while each pivot of its L D L^T exceeds
// this fraction of its largest diagonal entry.
constexpr double definiteness_threshold = WS_MODEL_PIVOT_TOL;

// One expression's text. Its length and nesting keep GiNaC's recursive-descent
// parser off the end of its stack; the shipped models' longest expression has
// 76 characters, 2 levels and about 26 nodes (numbers, names, operators, calls).
constexpr size_t expression_max_length = 4096;
constexpr int expression_max_depth = 64;
constexpr int expression_max_nodes = 256;

// An exact number (a literal, or a power of one) is at most 10^this in its
// numerator and its denominator: 1e300 is far beyond any quantity, and
// 2^(3^(4^5)) or 10^(10^10) would be multiplied out digit by digit, without
// bound.
constexpr int number_max_digits = 300;

// The exponent of a power of anything but a number: the shipped models square
// at most, and an integer power of a sum is multiplied out, (a + b)^k into
// k + 1 terms, where every later step of the derivation multiplies again.
constexpr int power_max_exponent = 32;

// The terms a subexpression may expand into (a product of sums, a power of a
// sum): m*(u1+u2+u3+u4+u5)^300 would expand into 3.7e8 terms; the shipped
// models' largest expansion has 2. Terms multiply again in the derivation: a
// wheel distance of 126 terms derives in 5 s, one of 495 in 55 s.
constexpr double expansion_max_terms = 100;

// The counts of a model. Real wheeled robots have up to 8 wheels; modular
// heavy-load transporters a few dozen, and the scaling benchmark's largest
// synthetic robot has 48 (7 s and 9.5 MB of C; cost grows faster than n,
// 60 wheels took 43 s and 822 MB, 200 passed 3 GB). A steering coordinate
// turns a wheel, so there are no more of them than wheels; the body twist
// has 3 components, so at most 3 independent velocities; the largest shipped
// model names 15 parameters.
constexpr size_t max_wheels = 48;
constexpr size_t max_steering = max_wheels;
constexpr size_t max_velocities = 3;
constexpr size_t max_parameters = 256;

#endif
