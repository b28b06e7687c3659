// functions.h: the list of C functions a model gets, as data: each one's
// inputs (which array element is which symbol), its outputs and its doc. The
// C emitter, the report and the high-precision evaluator all read this list.
#ifndef GEN_FUNCTIONS_H
#define GEN_FUNCTIONS_H

#include "cse.h"
#include "mechanics.h"
#include "model.h"

#include <ginac/ginac.h>
#include <string>
#include <vector>

struct InputArray {
    std::string name;                    // C argument name: q, qdot, nu, state, tau
    std::vector<GiNaC::symbol> symbols;  // element i is symbols[i]
    std::string layout;                  // for the doc comment
};

struct FunctionSpec {
    std::string name;   // without the model prefix: "mass_matrix"
    std::string doc;    // what it computes and where it is in the paper
    std::vector<InputArray> inputs;  // before the params argument
    std::string output;              // output array name; empty: returns a scalar
    size_t rows = 0, cols = 0;       // output shape, row-major
    std::string layout;              // output layout, for the doc comment
    std::vector<Assignment> values;  // "M[3]" = expr, or "return" = expr
};

// The functions of model m, their outputs shaped for printing (Horner nesting
// on the state symbols, see horner.h); k itself stays unshaped.
std::vector<FunctionSpec> model_functions(const Model &m, const Mechanics &k);

#endif
