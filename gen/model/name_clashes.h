// name_clashes.h: every name the generated code declares for a model, from
// every source, must differ: parameters, coordinates and their rates, sines
// and cosines, inputs, velocities; and each must be free (names.h).
#ifndef GEN_NAME_CLASHES_H
#define GEN_NAME_CLASHES_H

#include "model.h"

#include <string>

// Throws gen_error at the later of two clashing names, or at a reserved one.
void check_distinct_names(const std::string &file, const Model &m);

#endif
