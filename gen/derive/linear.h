// linear.h: exact linear algebra on symbolic matrices whose entries hold
// sine/cosine symbols. Zero tests go through trig_is_zero, which GiNaC's own
// matrix::rank and matrix::solve cannot do.
#ifndef GEN_LINEAR_H
#define GEN_LINEAR_H

#include "trig.h"

#include <ginac/ginac.h>
#include <vector>

using Rows = std::vector<GiNaC::exvector>;

// Row structure of a: the rows kept greedily (each raises the generic rank: a
// symbolic pivot counts as nonzero), ascending, and the rows that lie in the
// span of the others (the union of the supports of the left null space). One
// forward elimination, tracking row combinations.
struct RowStructure {
    std::vector<size_t> kept, dependent;
};

// How to choose among rows that raise the rank: in `order`, first only the
// rows whose pivot is nonzero at `point` (the substitution of every symbol
// by a number), then the others (where those are kept, the rows lose rank at
// the point, and S's denominators vanish there: singular_set.h refuses that
// point as a start). Without one: in the rows' order.
struct RowPreference {
    std::vector<size_t> order;
    GiNaC::exmap point;
};
RowStructure row_structure(const Rows &a, const std::vector<Angle> &angles, const RowPreference *prefer = nullptr);

// Solve K X = R for square K; returns false if K is singular.
bool symbolic_solve(Rows K, Rows R, const std::vector<Angle> &angles, Rows &X);

#endif
