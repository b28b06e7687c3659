/* option_table.h: the one table of wheelsim's options. Each entry names an
 * option, parses and checks its value into ws_options and holds its --help
 * text; options.c reads the command line and writes --help from it. */
#ifndef WS_OPTION_TABLE_H
#define WS_OPTION_TABLE_H

#include <stddef.h>

#include "options.h"

/* One option as given: val is NULL for a flag; at is the field of *o that
 * the table names for it. */
typedef struct ws_option_given {
    ws_options *o;
    const char *name, *val;
    void *at;
    char *err;
    size_t errlen;
} ws_option_given;

/* Parses and checks one option's value. Returns 0, or -1 with a message in
 * err. */
typedef int ws_option_parse_fn(const ws_option_given *g);

typedef struct ws_option {
    const char *name;
    const char *alias;          /* another spelling, or NULL */
    const char *value;          /* the value's name in --help; NULL: a flag */
    ws_option_parse_fn *parse;
    size_t at;                  /* the field parse writes, as offsetof(ws_options, ...) */
    /* --help's text, '\n' between its lines; NULL: the next entry's text
     * describes this option too, on the same line. */
    const char *help;
} ws_option;

/* The help text that stands for the list of steppers, written from their
 * table (sim.h) when --help is. */
#define WS_STEPPER_HELP "%STEPPERS%"

extern const ws_option ws_option_table[];
extern const size_t ws_option_count;

/* The entry of option name, or of another spelling arg; NULL for none. */
const ws_option *ws_option_find(const char *name);
const ws_option *ws_option_find_alias(const char *arg);

#endif
