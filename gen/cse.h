// cse.h: common-subexpression elimination. GiNaC has none; this pass turns
// every non-trivial subexpression that occurs more than once across a
// function's outputs into a named temporary (tmp0, tmp1, ...).
#ifndef GEN_CSE_H
#define GEN_CSE_H

#include <ginac/ginac.h>
#include <string>
#include <utility>
#include <vector>

struct Assignment {
    std::string target;  // "A[3]", or "return"
    GiNaC::ex value;
};

struct Block {
    std::vector<std::pair<GiNaC::symbol, GiNaC::ex>> temps;  // in dependency order
    std::vector<Assignment> outputs;                          // in terms of temps
};

// Deterministic: temporaries are numbered in the order of first use.
Block eliminate_common(const std::vector<Assignment> &outputs);

#endif
