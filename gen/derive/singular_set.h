// singular_set.h: where the velocities stop spanning the admissible motions
// (S is singular): the factors of S's denominators written on the
// coordinates and in the model's names, and the refusal of a model whose
// start lies there.
#ifndef GEN_SINGULAR_SET_H
#define GEN_SINGULAR_SET_H

#include "mechanics.h"
#include "model.h"

#include <ginac/ginac.h>
#include <string>
#include <vector>

// Each factor of k.singular_where on the coordinates themselves: an angle's
// sine and cosine symbols as sin and cos of it, a radical as the square root
// of its square.
std::vector<GiNaC::ex> singular_conditions(const Mechanics &k);

// Throws gen_error at the model file naming the first condition that
// vanishes at the defaults with every steering coordinate and castor angle
// at 0, where a run starts unless told otherwise.
void refuse_singular_start(const Model &m, const Mechanics &k);

#endif
