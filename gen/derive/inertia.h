// inertia.h: the model check that needs the derivation: every velocity must
// carry inertia, or the reduced equations H nudot = E tau - h cannot be
// solved for nudot.
#ifndef GEN_INERTIA_H
#define GEN_INERTIA_H

#include "mechanics.h"
#include "model.h"

// Throws gen_error at the model file, naming the first velocity without
// inertia, unless H is positive definite at the default parameters for
// several generic castor angles.
void check_inertia(const Model &m, const Mechanics &k);

#endif
