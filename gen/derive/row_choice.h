// row_choice.h: which constraint rows derive S. Rows that stay independent
// where the robot starts (the defaults, every steering coordinate and castor
// angle at 0) are kept before rows that are independent only elsewhere, and
// rows with constant entries before rows that turn with an angle, so that S
// has no singularity the constraints do not have, whatever the wheel order.
#ifndef GEN_ROW_CHOICE_H
#define GEN_ROW_CHOICE_H

#include "linear.h"
#include "model.h"

#include <ginac/ginac.h>
#include <vector>

// The nominal point: parameters at their defaults, every angle at 0 (its
// sine 0, its cosine 1), every radical at the square root of its square there.
GiNaC::exmap nominal_point(const Model &m, const std::vector<GiNaC::symbol> &q, const std::vector<Angle> &angles);

// The value of e at `at`, NaN where it is undefined there.
double value_at(const GiNaC::ex &e, const GiNaC::exmap &at);

// The order in which row_structure considers the rows of a: rows whose
// entries hold no angle first, then by size, then in the file's order.
std::vector<size_t> row_order(const Rows &a, const std::vector<Angle> &angles);

#endif
