/* model_info.h: the descriptor's sizes and names by key, for the Python
 * interface, which reads a model through these rather than through the
 * struct's layout. */
#ifndef WDPY_MODEL_INFO_H
#define WDPY_MODEL_INFO_H

#include "wheel_model.h"

/* The models linked in: ws_models[i], or NULL for i beyond them. */
const ws_model *wdpy_model_at(int i);

/* The size called key ("nq", "nnu", ..., "mobility_degree"), or -1 for an
 * unknown key; key k of the list (NULL beyond it). */
int wdpy_size(const ws_model *m, const char *key);
const char *wdpy_size_key(int k);

/* Name i of list ("q", "nu", "tau", "param", "param_unit", "param_doc",
 * "wheel", "check"), or NULL for an unknown list or i out of range. */
const char *wdpy_name(const ws_model *m, const char *list, int i);

/* The index into q of the coordinate input j drives, or -1 beyond the inputs. */
int wdpy_driven_q(const ws_model *m, int j);

/* The model's name and model file. */
const char *wdpy_model_name(const ws_model *m);
const char *wdpy_model_source(const ws_model *m);

/* The defaults into p[nparam]. */
void wdpy_params_default(const ws_model *m, double p[]);

/* wheelsim --describe's text, malloc'd (free with wdpy_text_free), or NULL. */
char *wdpy_describe(const ws_model *m);
void wdpy_text_free(char *text);

/* sizeof(wdpy_summary), sizeof(wdpy_output): the Python side checks its
 * copy of their layout against them. */
int wdpy_layout(int which);

#endif
