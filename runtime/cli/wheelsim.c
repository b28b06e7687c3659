/* wheelsim.c: the command-line simulator: parse, select, run, report.
 *
 * Exit status: 0 success; 1 the integration failed (the rows written so far
 * are kept); 2 bad input, including an output file that cannot be written;
 * 3 a planned run (track, feedforward) ended farther from its goal than
 * --goal-tol, with the reason on one line. --table has its own
 * (table_main.h).
 * Every message goes to stderr on one line, prefixed "wheelsim: ". */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "describe.h"
#include "options.h"
#include "report.h"
#include "run_one.h"
#include "run_result.h"
#include "table_main.h"
#include "wheel_model.h"

static int usage(void)
{
    char text[8192];
    ws_options_usage(text, sizeof text);
    fputs(text, stdout);
    return EXIT_OK;
}

int main(int argc, char **argv)
{
    static ws_options o;   /* its settings table is large */
    char err[1024];
    const ws_model *m;
    ws_run_result res;
    int code;

    /* A line a write: unbuffered, the summary went out in pieces, a
       system call each, which a short run notices. */
    setvbuf(stderr, NULL, _IOLBF, BUFSIZ);
    if (ws_options_parse(argc, argv, &o, err, sizeof err)) {
        fprintf(stderr, "wheelsim: %s\n", err);
        return EXIT_INPUT;
    }
    if (o.help)
        return usage();
    if (o.list_models) {
        ws_list_models(stdout);
        return EXIT_OK;
    }
    m = ws_model_named(o.describe ? "--describe" : "--model", o.describe ? o.describe : o.model);
    if (!m)
        return EXIT_INPUT;
    if (o.describe) {
        ws_describe(stdout, m);
        return EXIT_OK;
    }
    if (o.table)
        return ws_table_main(&o, m);
    if (ws_run_result_alloc(&res, m)) {
        fprintf(stderr, "wheelsim: out of memory\n");
        return EXIT_INTEGRATION;
    }
    code = ws_run_one(&o, m, &res);
    ws_run_result_free(&res);
    return code;
}
