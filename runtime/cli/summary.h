/* summary.h: what wheelsim says at the end of a run: why it failed, the
 * summary of its figures on stderr, --linearize's matrices on stdout, and
 * whether it met --mu and the goal. */
#ifndef WS_SUMMARY_H
#define WS_SUMMARY_H

#include "options.h"
#include "run_result.h"
#include "report.h"
#include "select.h"
#include "sim.h"

/* The run's exit status from ws_sim_run's status and stats, its figures,
 * status and message in *res (whose arrays fit the model), every message
 * printed unless o->table_row; wall is the run's wall time in s. */
int ws_summary(const ws_report *r, const ws_options *o, const ws_selection *sel, int status,
               const ws_sim_stats *st, double wall, ws_run_result *res);

#endif
