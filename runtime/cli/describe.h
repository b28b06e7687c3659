/* describe.h: the models linked into wheelsim, by name: --list-models,
 * --describe, and --model's look-up. */
#ifndef WS_DESCRIBE_H
#define WS_DESCRIBE_H

#include <stdio.h>

#include "wheel_model.h"

/* The model called name, or NULL with the message that names the option
 * and the models there are printed. */
const ws_model *ws_model_named(const char *option, const char *name);

/* One line per model: name, source, sizes and Campion class. */
void ws_list_models(FILE *f);

/* --describe: everything a user needs to write --param, --init and
 * --torque for the model, and its Campion class. */
void ws_describe(FILE *f, const ws_model *m);

#endif
