/* start.h: where a run starts: the parameters of plant and controller, each
 * setting checked against the bounds wheelgen checked at the defaults, and
 * the initial state.
 *
 * Both report an error as one line of text in err, naming the setting that
 * broke a bound, and print nothing. */
#ifndef WS_START_H
#define WS_START_H

#include <stddef.h>

#include "wheel_model.h"

/* One --param or --plant-param, resolved against the model. */
typedef struct ws_param_setting {
    const char *option;   /* "--param" or "--plant-param", for messages */
    const char *text;     /* NAME=VALUE as given */
    int plant_only;       /* 1: the plant's only (a model mismatch) */
    int index;            /* the parameter's, in the model's order */
    double value;
} ws_param_setting;

/* p_ctrl, p_plant[nparam]: the defaults, then every setting in order, on
 * both or on the plant's only. Each is checked as it is applied (the model's
 * check table and a size limit), so that the message names the one that
 * broke a bound. Returns 0, or -1 with a message in err. */
int ws_start_params(const ws_model *m, const ws_param_setting set[], int nset, double p_ctrl[],
                    double p_plant[], char *err, size_t errlen);

/* x0[nq + nnu]: init when not NULL (refused where a component is beyond
 * WS_MODEL_ABSURD in size, the message naming init_from and the
 * component), else at rest at from[3] (x, y, theta)
 * with every castor trailing the first motion at p_plant and every other
 * coordinate 0. With any setting the reduced mass matrix at x0 must be
 * positive definite at both parameter vectors. Returns 0, or -1 with a
 * message in err. */
int ws_start_state(const ws_model *m, const double p_ctrl[], const double p_plant[],
                   const double init[], const char *init_from, const double from[3],
                   const ws_param_setting set[], int nset, double x0[], char *err, size_t errlen);

#endif
