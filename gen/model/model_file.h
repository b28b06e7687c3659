// model_file.h: the first stage. Reads a TOML model file into a Model and
// validates everything that can be checked without the mechanics.
#ifndef GEN_MODEL_FILE_H
#define GEN_MODEL_FILE_H

#include "model.h"

// Throws gen_error("FILE:LINE: message") on any fault in the file.
Model load_model(const std::string &path);

#endif
