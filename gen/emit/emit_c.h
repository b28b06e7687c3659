// emit_c.h: the C files of one model: generated/<name>.h, <name>.c (pure,
// standalone C99) and <name>_model.c (the glue that fills the runtime's
// ws_model descriptor).
#ifndef GEN_EMIT_C_H
#define GEN_EMIT_C_H

#include "c_printer.h"
#include "functions.h"
#include "mechanics.h"
#include "model.h"

#include <string>
#include <vector>

struct EmittedC {
    std::string header, source, glue;
    std::vector<std::pair<std::string, OpCount>> ops;  // per function, as emitted
};

// With only (wheelgen --only), fs holds the functions those names selected:
// the header says so, and there is no glue (the runtime's descriptor needs
// every function).
EmittedC emit_c(const Model &m, const Mechanics &k, const std::vector<FunctionSpec> &fs,
                const std::vector<std::string> *only = nullptr);

// The baked variant generated/<name>_baked.h and .c (no glue): the functions
// `baked` (see bake.h) under the prefix <name>_baked, without a params
// argument. regular_ops, emit_c's counts, go beside each function's own in
// the header.
EmittedC emit_baked_c(const Model &m, const Mechanics &k, const std::vector<FunctionSpec> &baked,
                      const std::vector<std::pair<std::string, OpCount>> &regular_ops);

#endif
