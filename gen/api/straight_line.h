// straight_line.h: expressions as straight-line programs of named locals, so
// that a function built on another one (the Jacobian on rhs, the multipliers
// on rhs's accelerations) reads that function's shared subexpressions by name
// instead of multiplying them out. Symbolic differentiation or elimination of
// the expanded forms grows with the product of their sizes; on the locals it
// grows with their number.
#ifndef GEN_STRAIGHT_LINE_H
#define GEN_STRAIGHT_LINE_H

#include "cse.h"
#include "linear.h"

#include <functional>
#include <ginac/ginac.h>
#include <map>
#include <string>
#include <vector>

// Locals of one generated function, named loc0, loc1, ... in definition
// order; each value reads inputs and earlier locals only.
class Locals {
public:
    // A new local for e, or e itself when it is a number or a symbol.
    GiNaC::ex define(const GiNaC::ex &e);
    const std::vector<Assignment> &all() const { return defs_; }
    static constexpr size_t npos = static_cast<size_t>(-1);
    // The position of local e in all(), or npos when e is not one.
    size_t index_of(const GiNaC::ex &e) const;
    const GiNaC::symbol &symbol_of(size_t i) const { return syms_[i]; }
    // The locals that `values` read, directly or through other locals, in
    // definition order: what a function built on these locals declares.
    std::vector<Assignment> needed_by(const std::vector<Assignment> &values) const;

private:
    std::vector<Assignment> defs_;
    std::vector<GiNaC::symbol> syms_;
    std::map<std::string, size_t> index_;
};

// The outputs of `values` rewritten on new locals: every subexpression the
// CSE would name becomes a local; returns the outputs.
GiNaC::exvector straight_line(const std::vector<Assignment> &values, Locals &locals);

// Forward-mode derivatives of `outputs` (expressions of inputs and of the
// locals defined from `first_local` on) with respect to nvar variables:
// direct(e, j) is the partial derivative of e by variable j with every local
// held fixed. Derivatives of locals become locals; entry (i, j) of the result
// is d outputs[i] / d var j.
GiNaC::matrix forward_derivatives(const GiNaC::exvector &outputs, size_t first_local, size_t nvar,
                                  const std::function<GiNaC::ex(const GiNaC::ex &, size_t)> &direct, Locals &locals);

// G = L D L^T for symmetric positive definite G, on locals: what the
// generated code computes numerically, in O(n^3) small steps.
struct Ldl {
    Rows L;                  // unit lower triangle
    GiNaC::exvector inv_d;   // 1 / D
};
Ldl ldl_factor(const Rows &G, Locals &locals);
// X with G X = R, from G's factors.
Rows ldl_solve(const Ldl &f, const Rows &R, Locals &locals);
inline Rows spd_solve(const Rows &G, const Rows &R, Locals &locals) { return ldl_solve(ldl_factor(G, locals), R, locals); }

#endif
