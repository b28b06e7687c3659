// glue_spec.h: what generated/<name>_model.c hands the runtime beyond the
// generated functions, computed from the model and its mechanics so that the
// glue printer only prints. Names cross into C as the runtime's constants
// (runtime/model/wheel_model.h: WS_WHEEL_*, WS_BOUND_*), so that a mismatch
// fails to compile.
#ifndef GEN_GLUE_SPEC_H
#define GEN_GLUE_SPEC_H

#include "mechanics.h"
#include "model.h"

#include <ginac/ginac.h>
#include <optional>
#include <string>
#include <vector>

struct GlueSpec {
    // Per wheel, in model-file order (the layout of wheel_model.h): axis x,
    // axis y, the wheel's angle, castor offset, radius, roller angle; in the
    // parameters, so that a run's parameters move the wheels too.
    std::vector<GiNaC::ex> wheel_geometry;
    std::vector<std::string> wheel_type;  // WS_WHEEL_FIXED, ...
    // 1 + the index into q of a castor's steering angle, and 1 + the index of
    // a steerable wheel's angle in steering_angles(); 0 for other wheels.
    std::vector<size_t> wheel_steer_q1, wheel_steerable1;
    // The trailing steering angle of each castor for the body twist below, in
    // the parameters; the twist's symbols are the glue's argument entries.
    GiNaC::symbol twist[3] = {GiNaC::symbol("twist[0]"), GiNaC::symbol("twist[1]"), GiNaC::symbol("twist[2]")};
    GiNaC::exvector castor_trail;
    std::vector<std::string> check_bound;  // per model check: WS_BOUND_POSITIVE, ...
    // The eta rows on the body twist, delta_m x 3, when they are constants.
    std::optional<std::vector<double>> nu_body;
    // Where S is singular (singular_set.h), in the model's names and on the
    // glue's argument q[]: the runtime refuses a start where one vanishes.
    std::vector<std::string> singular_text;
    GiNaC::exvector singular_value;
    // Whether H, E are built from the parameters alone (the same at every state).
    bool reduced_mass_constant = false, input_map_constant = false;
};

GlueSpec glue_spec(const Model &m, const Mechanics &k);

// A condition of the singular set as one line in the model's names and
// functions ("cos(delta)"), the same in every run: the C printer's canonical
// text with its macros written back as the model file's functions.
std::string condition_text(const GiNaC::ex &condition);

#endif
