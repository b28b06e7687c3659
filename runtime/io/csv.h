/* csv.h: the simulation's CSV output.
 *
 * Columns: t; the state [q; nu] under the model's names; q dot as d<name>
 * (but for the steering coordinates, whose rates zeta are state columns);
 * the inputs; x_ref, y_ref, theta_ref; energy; constraint_residual, the
 * norm of A(q) q dot at the plant's parameters (residual.h); with a slip
 * check, mu_<wheel> for every wheel, |F|/N (inf where the wheel would lift,
 * N <= 0). Numbers are printed as the shortest text that reads back as
 * the same double (shortest_double.h), with '.' as the decimal point
 * whatever the locale. Rows are printed straight into a buffer of their
 * own (ws_csv_rows), which goes to the stream's file descriptor in one
 * write call when full, not through a per-row fwrite and stdio's copy; the
 * caller says when to flush (wheelsim: at least every 0.1 s of wall time,
 * and ws_csv_finish at the end), and a write error shows at the latest
 * there. */
#ifndef WS_CSV_H
#define WS_CSV_H

#include <stdio.h>

#include "sim.h"
#include "wheel_model.h"

/* The columns, in order: column(ctx, prefix, name) for each, its name the
 * two concatenated ("d" and "x" for dx). */
typedef void ws_column_fn(void *ctx, const char *prefix, const char *name);
void ws_csv_columns(const ws_model *m, int with_mu, ws_column_fn *column, void *ctx);
int ws_csv_ncolumns(const ws_model *m, int with_mu);

/* One row's values, in column order, into v[ws_csv_ncolumns]; ref and mu
 * as for ws_csv_row. Returns their count. */
int ws_csv_values(const ws_model *m, const double p[], const ws_sim_row *row, const double *ref,
                  const double *mu, double v[]);

/* Write the header line. Returns 0, or GSL_EFAILED when the stream reports
 * a write error (errno says which). */
int ws_csv_header(FILE *out, const ws_model *m, int with_mu);

/* The rows of one stream not yet written. 16 KiB, as row_file.h's stdio
 * buffer: a write call every 40 rows of a three-wheel robot. */
#define WS_CSV_ROWS_BUF 16384
typedef struct ws_csv_rows {
    FILE *out;
    size_t n;       /* bytes held in b */
    int err;        /* a write failed (errno said why) */
    char b[WS_CSV_ROWS_BUF];
} ws_csv_rows;

/* Start rows to out, after its header. */
void ws_csv_rows_start(ws_csv_rows *w, FILE *out);

/* Add one row, and write out what is held and fflush the stream if flush;
 * p[nparam] are the plant's parameters, ref[3] the reference posture at the
 * row's time (NULL: none, the columns are NaN), mu[nwheel] is given when
 * the header has its columns (else NULL). Returns 0, or GSL_EFAILED once a
 * write has failed (errno says why). */
int ws_csv_row(ws_csv_rows *w, const ws_model *m, const double p[], const ws_sim_row *row,
               const double *ref, const double *mu, int flush);

/* Write out what is held and fflush the stream: at the end of a run, also
 * a failed one. Returns 0, or GSL_EFAILED if any write failed. */
int ws_csv_finish(ws_csv_rows *w);

/* The linearization CSV (--linearize-out), one row per output row:
 *   t; the state x* under the state names; the input tau* under the input
 *   names; then A row-major as A(r;c) = d(rate of r)/dc for the states r, c;
 *   then B row-major as B(r;k) = d(rate of r)/d(input k).
 * The same number format, flushing and return values as above. */
int ws_csv_linear_header(FILE *out, const ws_model *m);
int ws_csv_linear_row(FILE *out, const ws_model *m, double t, const double x[], const double tau[],
                      const double A[], const double B[], int flush);

#endif
