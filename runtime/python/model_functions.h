/* model_functions.h: the descriptor's functions (wheel_model.h) as data for
 * the Python interface: each one's name, argument and output shapes, and
 * one batch loop per calling convention, so that a caller evaluates a
 * function on many points in one call, the loop in C.
 *
 * Shapes are given in the model's sizes: wdpy_shape resolves an argument's
 * or output's rows and columns for one model (a vector has 1 column). */
#ifndef WDPY_MODEL_FUNCTIONS_H
#define WDPY_MODEL_FUNCTIONS_H

#include "wheel_model.h"

/* The number of functions in the table, and function k's name, its
 * arguments before the parameter vector (space-separated: "x tau") and its
 * outputs ("Jx Jtau"), or NULL beyond the table. */
int wdpy_function_count(void);
const char *wdpy_function_name(int k);
const char *wdpy_function_args(int k);
const char *wdpy_function_outputs(int k);

/* 1 if model m has function k (a NULL pointer is a function the model
 * lacks, see its report), else 0. */
int wdpy_has_function(const ws_model *m, int k);

/* Rows and columns of slot j of function k for model m: the arguments
 * first, then the parameter vector, then the outputs. Returns 0, or -1
 * for a slot beyond the function's. */
int wdpy_shape(const ws_model *m, int k, int j, int *rows, int *cols);

/* n evaluations of function k: in[a] is argument a's first point (the
 * parameter vector last), the next one in_stride[a] doubles further on (0:
 * the same point for all n); out[o] receives output o's n results one after
 * the other. Returns 0, or -1 if m lacks the function or k is out of range. */
int wdpy_call(const ws_model *m, int k, long n, const double *const in[], const long in_stride[],
              double *const out[]);

#endif
