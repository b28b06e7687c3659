/* run_table.h: a run table (wheelsim --table), read and checked against a
 * model, and each row's values, drawn where a column says so.
 *
 * The table is CSV: a header of column names, then one row per run. A cell
 * may be quoted ("..." with "" for a quote), and a comma inside parentheses
 * does not split, so that m_c~normal(94,5) needs no quotes. Blank lines are
 * skipped. An empty cell leaves the option's value. Errors are one line in
 * err naming the file's line, the row and the column, as ws_message gives. */
#ifndef WS_RUN_TABLE_H
#define WS_RUN_TABLE_H

#include <stddef.h>
#include <gsl/gsl_rng.h>

#include "wheel_model.h"

typedef enum ws_column_kind {
    WS_COL_RUN,          /* the row's free id */
    WS_COL_SEED,         /* the row's seed, in place of the table's */
    WS_COL_PARAM,        /* a parameter, of plant and controller */
    WS_COL_PLANT_PARAM,  /* plant.NAME: of the plant only */
    WS_COL_FROM,         /* from_x, from_y, from_theta: index 0..2 */
    WS_COL_TO,           /* to_x, to_y, to_theta */
    WS_COL_GAIN          /* a gain, index a ws_gain_slot */
} ws_column_kind;

/* The gains a column can set; their names are in run_table.c's one table. */
typedef enum ws_gain_slot { WS_GAIN_KX, WS_GAIN_KY, WS_GAIN_KTHETA, WS_GAIN_KV1, WS_GAIN_KV2,
                            WS_GAIN_KSIGMA } ws_gain_slot;

typedef enum ws_draw_kind { WS_DRAW_NONE, WS_DRAW_NORMAL, WS_DRAW_UNIFORM } ws_draw_kind;

typedef struct ws_table_column {
    const char *head;      /* as written */
    const char *name;      /* the parameter's name (kinds PARAM, PLANT_PARAM) */
    ws_column_kind kind;
    int index;             /* the parameter's, the pose component or the gain slot */
    ws_draw_kind draw;     /* NAME~normal(mean,sd) or NAME~uniform(low,high) */
    double a, b;
} ws_table_column;

/* A finite number spanning all of [s, end): 0, or -1 (wheelsim's ws_parse_number). */
typedef int ws_number_fn(const char *s, const char *end, double *v);

typedef struct ws_table {
    const char *path;
    ws_number_fn *number;
    char *text;            /* the file, its cells cut out in place */
    int ncol, nrows;
    ws_table_column *col;
    const char **cell;     /* nrows x ncol, row-major */
    int *line;             /* nrows: each row's line in the file */
    int *ncells;           /* nrows: the cells found; -1: an unterminated quote */
    int run_col, seed_col; /* -1: none */
    gsl_rng *rng;          /* reseeded for every row */
    char *names;           /* the column names, cut from the header */
} ws_table;

/* Read path against model m into *t. Refuses an unknown, repeated or
 * malformed column, a row of the wrong length and a table without rows.
 * Returns 0, or -1 with the message in err (nothing to free then). */
int ws_table_read(ws_table *t, const char *path, const ws_model *m, ws_number_fn *number,
                  char *err, size_t errlen);
void ws_table_free(ws_table *t);

/* Row row's (0-based) values into v[ncol], NaN where its cell is empty (and
 * for the run column), a drawn column's from the generator seeded by the
 * row's seed (its seed cell, else table_seed) and its id; its id into
 * id[idlen]: the run cell, else the row's number from 1. Returns 0, or -1
 * with the message in err. */
int ws_table_row(ws_table *t, int row, unsigned long table_seed, double v[], char *id, size_t idlen,
                 char *err, size_t errlen);

/* "PATH:LINE (row N)": where a row is, for messages, into buf[n]. */
void ws_table_where(const ws_table *t, int row, char *buf, size_t n);

#endif
