// constraints.h: Campion's constraint rows of the wheels in the body frame,
// and the degrees of mobility and steerability they give, with the refusals
// of the models those degrees make degenerate.
#ifndef GEN_CONSTRAINTS_H
#define GEN_CONSTRAINTS_H

#include "linear.h"
#include "mechanics.h"
#include "model.h"
#include "wheel_angles.h"

#include <vector>

// Campion's rows in the body frame, on (eta, betadot, sigmadot, phidot): all
// rolling rows first (a Swedish wheel has only that one), then all no-slip rows.
struct Constraints {
    Rows rows;
    std::vector<size_t> c1, c1_wheel;  // no-slip rows of fixed and steerable wheels, and their wheels
    std::vector<size_t> fixed_wheel;   // the fixed ones among them
};

Constraints body_constraints(const Model &m, Mechanics &k, const std::vector<WheelAngle> &ang);

// The wheel and kind of each row of body_constraints, in its order: every
// wheel's rolling row, then the no-slip row of each wheel that has one (a
// Swedish wheel has none).
std::vector<ConstraintRow> constraint_rows(const Model &m);

// Campion's degree of mobility: 3 - rank C1*, C1* the no-slip rows of the
// fixed and steerable wheels, into k.delta_m; and the refusals that need
// only those rows.
void mobility_class(const Model &m, const Constraints &c, Mechanics &k);

// Campion's degree of steerability into k.delta_s, from the null space in
// the body frame; refuses more steering coordinates than it, and a class
// that is none of Campion's five.
void steerability(const Model &m, const Constraints &c, const Rows &s_body, Mechanics &k);

#endif
