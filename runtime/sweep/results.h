/* results.h: --table's result rows, CSV, one per table row.
 *
 * Columns: row (the table's, from 1), run (the row's id), the table's other
 * columns as named there (a drawn column without its ~distribution), with
 * the values the run used (a drawn column's draw; a given cell as written); status (run_result.h's names); pos_err,
 * head_err (to the goal); x, y, theta, t (the last row); peak_<input> and
 * peak_d<wheel coordinate> for each input; mu_req, mu_wheel, mu_t;
 * energy_residual; rhs_evals, steps; wall_s unless without timing; reason.
 * The figures of a run that did not start are empty. Without timing a row
 * is a function of the table, the options and the model alone, so that the
 * rows of any slice are the same bytes. */
#ifndef WS_RESULTS_H
#define WS_RESULTS_H

#include "line_buf.h"
#include "run_result.h"
#include "run_table.h"
#include "wheel_model.h"

void ws_results_header(ws_line *l, const ws_table *t, const ws_model *m, int timing);

/* Row row of t, its id and values v[ncol] (as ws_table_row gave them) and
 * its result. Ends the line; returns ws_line_end's value. */
int ws_results_row(ws_line *l, const ws_table *t, int row, const char *id, const double v[],
                   const ws_run_result *res, const ws_model *m, int timing, int flush);

#endif
