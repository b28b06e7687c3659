// linear.h: exact linear algebra on symbolic matrices whose entries hold
// sine/cosine symbols. Zero tests go through trig_is_zero, which GiNaC's own
// matrix::rank and matrix::solve cannot do.
#ifndef GEN_LINEAR_H
#define GEN_LINEAR_H

#include "trig.h"

#include <ginac/ginac.h>
#include <vector>

using Rows = std::vector<GiNaC::exvector>;

// Generic rank (a symbolic pivot counts as nonzero).
size_t symbolic_rank(Rows rows, const std::vector<Angle> &angles);

// Solve K X = R for square K; returns false if K is singular.
bool symbolic_solve(Rows K, Rows R, const std::vector<Angle> &angles, Rows &X);

#endif
