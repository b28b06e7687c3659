/* csv.h: the simulation's CSV output.
 *
 * Columns: t; the state [q; nu] under the model's names; q dot as d<name>
 * (but for the steering coordinates, whose rates zeta are state columns);
 * the inputs; x_ref, y_ref, theta_ref; energy; constraint_residual, the
 * norm of A(q) q dot at the plant's parameters (residual.h); with a slip
 * check, mu_<wheel> for every wheel, |F|/N (inf where the wheel would lift,
 * N <= 0). Numbers are printed as the shortest text that reads back as
 * the same double (shortest_double.h), with '.' as the decimal point
 * whatever the locale. Each row goes out in one fwrite (line_buf.h); the
 * caller says when to flush the stream (wheelsim: at least every 0.1 s of
 * wall time and at the end), and a write error shows at the latest there. */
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

/* One row's values, in column order, into v[ws_csv_ncolumns]; mu as for
 * ws_csv_row. Returns their count. */
int ws_csv_values(const ws_model *m, const double p[], const ws_sim_row *row, const double *mu, double v[]);

/* Write the header line. Returns 0, or GSL_EFAILED when the stream reports
 * a write error (errno says which). */
int ws_csv_header(FILE *out, const ws_model *m, int with_mu);

/* Write one row, and fflush the stream if flush; p[nparam] are the plant's
 * parameters, mu[nwheel] is given when the header has its columns (else
 * NULL). Returns 0, or GSL_EFAILED on a write error. */
int ws_csv_row(FILE *out, const ws_model *m, const double p[], const ws_sim_row *row, const double *mu,
               int flush);

/* The linearization CSV (--linearize-out), one row per output row:
 *   t; the state x* under the state names; the input tau* under the input
 *   names; then A row-major as A(r;c) = d(rate of r)/dc for the states r, c;
 *   then B row-major as B(r;k) = d(rate of r)/d(input k).
 * The same number format, flushing and return values as above. */
int ws_csv_linear_header(FILE *out, const ws_model *m);
int ws_csv_linear_row(FILE *out, const ws_model *m, double t, const double x[], const double tau[],
                      const double A[], const double B[], int flush);

#endif
