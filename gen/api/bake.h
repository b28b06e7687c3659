// bake.h: the baked variant of a model's functions: every parameter replaced
// by its default value, so that what depends on the parameters alone becomes
// one constant, computed here instead of at run time.
#ifndef GEN_BAKE_H
#define GEN_BAKE_H

#include "functions.h"
#include "mechanics.h"
#include "model.h"

#include <vector>

struct Baked {
    // k with the radicals' squares folded too (the printer reads them); a
    // radical whose square folds to a number is itself folded away.
    Mechanics k;
    // The functions a baked file carries: all of fs but those the registry
    // gives no baked form (a derivative by the very parameters baking removes). Locals that
    // fold to numbers are propagated into the locals and outputs after them.
    std::vector<FunctionSpec> fs;
};

Baked bake(const Model &m, const Mechanics &k, const std::vector<FunctionSpec> &fs);

#endif
