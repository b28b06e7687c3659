// horner.h: the printed form of an output. A polynomial in the state symbols
// (sines, cosines, velocities, torques) is nested Horner-fashion on them, one
// symbol after the other, and each innermost coefficient (parameters only)
// has its common factors pulled out: 2 L m_w/d + 2 L I_w/(r^2 d) becomes
// 2 L (m_w + I_w/r^2)/d. A single fraction over a common denominator, which
// normal() would give, multiplies the work instead.
#ifndef GEN_HORNER_H
#define GEN_HORNER_H

#include <ginac/ginac.h>
#include <vector>

GiNaC::ex horner(const GiNaC::ex &e, const std::vector<GiNaC::symbol> &vars);

// Whether x occurs under a non-integer power (a root): there e has no degree
// in x, so it is no polynomial in x to nest or collect on.
bool under_root(const GiNaC::ex &e, const GiNaC::symbol &x);

#endif
