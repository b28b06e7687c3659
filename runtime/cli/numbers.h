/* numbers.h: numbers and lists of numbers as wheelsim's options give them.
 * Errors are one line in err naming the option and its value; the
 * functions that take err return 0 or -1, as ws_message does. */
#ifndef WS_NUMBERS_H
#define WS_NUMBERS_H

#include <stddef.h>

/* A finite number spanning all of [s, end). Returns 0 or -1. */
int ws_parse_number(const char *s, const char *end, double *v);

/* Exactly n comma-separated finite numbers into v. Returns n, the count
 * found when it is not n, or -1 for a malformed entry. */
int ws_parse_vector(const char *s, double *v, int n);

/* ws_parse_vector for option opt, with its message. */
int ws_vector_option(const char *opt, const char *val, double *v, int n,
                     char *err, size_t errlen);

/* A finite number with a lower bound: > 0 (positive) or >= 0. */
int ws_number_option(const char *opt, const char *val, double *v, int positive,
                     char *err, size_t errlen);

#endif
