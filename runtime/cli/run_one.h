/* run_one.h: one simulation on parsed options, the one sequence of a run
 * that wheelsim's single run and every row of --table share: resolve the
 * options against the model, select the torque law, open the outputs,
 * integrate, sum up. */
#ifndef WS_RUN_ONE_H
#define WS_RUN_ONE_H

#include "options.h"
#include "run_result.h"
#include "wheel_model.h"

/* Run o (parsed by ws_options_parse; resolved here, so o changes) on model
 * m, the figures, status and message into *res (ws_run_result_alloc'ed for
 * m). Messages are printed unless o->table_row. Returns wheelsim's exit
 * status for the run, also in res->code. */
int ws_run_one(ws_options *o, const ws_model *m, ws_run_result *res);

#endif
