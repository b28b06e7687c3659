// drivetrain_file.h: a joint's motor and friction tables of the model file.
#ifndef GEN_DRIVETRAIN_FILE_H
#define GEN_DRIVETRAIN_FILE_H

#include "model_reader.h"

// Reads t's `motor_key` and `friction_key` tables (each optional) into d; a
// motor on a joint that is not `driven` is refused at its line.
void read_drive(const Reader &rd, Model &m, const toml::table &t, const char *motor_key, const char *friction_key,
                const std::string &owner, bool driven, Drive &d);

#endif
