/* table_main.h: wheelsim --table RUNS.csv: one run per row (of --rows'
 * slice), each on the command line's options with the row's values, one
 * result row each (results.h) on stdout or into --results, written
 * atomically; a bad row is reported in its result row and the others run.
 * Each row's CSV goes to --trajectories DIR/<run>.csv, also atomically. */
#ifndef WS_TABLE_MAIN_H
#define WS_TABLE_MAIN_H

#include "options.h"
#include "wheel_model.h"

/* Returns the table's exit status: 0 when every row reached its goal or
 * ran to its end; else 2 if any row was bad (or the table itself), else 1
 * if any failed, else 3 (a row missed or was refused). A table that cannot
 * be read, or a slice beyond its end, runs no row: one line on stderr. */
int ws_table_main(const ws_options *o, const ws_model *m);

#endif
