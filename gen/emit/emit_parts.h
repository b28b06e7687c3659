// emit_parts.h: the printers that emit_c.cpp assembles into one model's C
// files: the header (emit_header.cpp), the functions' bodies and the .c file
// (emit_source.cpp), and the runtime glue (emit_glue.cpp).
#ifndef GEN_EMIT_PARTS_H
#define GEN_EMIT_PARTS_H

#include "c_printer.h"
#include "functions.h"
#include "mechanics.h"
#include "model.h"

#include <map>
#include <string>
#include <utility>
#include <vector>

// A variant of the files: the regular one takes the parameters as an
// argument; a baked one has them folded in and takes none.
struct Variant {
    bool params = true;
    std::string intro;  // the header's opening comment, after the provenance
    std::string extra;  // more declarations, after the sizes
    std::map<std::string, std::string> notes;  // per function: a last line of its doc comment
};

// The C prototype of f, without the semicolon.
std::string signature(const Model &m, const FunctionSpec &f, const Variant &v);

std::string header(const Model &m, const Mechanics &k, const std::vector<FunctionSpec> &fs, const Variant &v);

// The .c file: the includes, params_default when the variant has parameters,
// then every function; ops receives each one's count.
std::string source(const Model &m, const Mechanics &k, const std::vector<FunctionSpec> &fs, const Variant &v,
                   std::vector<std::pair<std::string, OpCount>> &ops);

// generated/<name>_model.c, which fills the runtime's ws_model descriptor.
std::string glue(const Model &m, const Mechanics &k, const std::vector<FunctionSpec> &fs, const CPrinter &pr);

#endif
