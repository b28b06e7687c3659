// cse.h: common-subexpression elimination. GiNaC has none; this pass works on
// the canonical form (expr_ir.h), where equal subexpressions are one node, and
// turns every non-trivial node used more than once across a function's
// outputs into a named temporary (tmp0, tmp1, ...).
#ifndef GEN_CSE_H
#define GEN_CSE_H

#include "expr_ir.h"

#include <ginac/ginac.h>
#include <map>
#include <string>
#include <vector>

struct Assignment {
    std::string target;  // "A[3]", or "return"
    GiNaC::ex value;
};

struct Block {
    Arena arena;
    std::vector<std::pair<std::string, const Node *>> temps;  // in dependency order
    std::vector<std::pair<std::string, Value>> outputs;
    std::map<const Node *, std::string> names;  // node -> its temporary
    std::vector<size_t> temps_end;  // temps.size() once outputs[i] is covered
};

// Deterministic: temporaries are numbered in the order of first use, walking
// outputs in order and operands in their canonical order.
void eliminate_common(const std::vector<Assignment> &outputs, Block &block);

#endif
