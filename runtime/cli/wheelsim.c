/* wheelsim.c: the command-line simulator: parse, select, run, report.
 *
 * Exit status: 0 success; 1 the integration failed (the rows written so far
 * are kept); 2 bad input, including an output file that cannot be written;
 * 3 a planned run (track, feedforward) ended farther from its goal than
 * --goal-tol, with the reason on one line. --table has its own
 * (table_main.h).
 * Every message goes to stderr on one line, prefixed "wheelsim: ". */
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "describe.h"
#include "message.h"
#include "options.h"
#include "report.h"
#include "run_one.h"
#include "run_result.h"
#include "table_main.h"
#include "wheel_model.h"

/* Whatever went to standard output, checked: a full disk or a closed
 * pipe is an error there as anywhere. Returns code, or EXIT_INPUT where code
 * was EXIT_OK and the output failed. */
static int close_stdout(int code)
{
    const int failed = ferror(stdout);
    if ((fclose(stdout) == EOF || failed) && code == EXIT_OK) {
        ws_error("standard output: cannot write: %s", strerror(errno ? errno : EIO));
        return EXIT_INPUT;
    }
    return code;
}

static int usage(void)
{
    char text[8192];
    ws_options_usage(text, sizeof text);
    fputs(text, stdout);
    return close_stdout(EXIT_OK);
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
        return close_stdout(EXIT_OK);
    }
    m = ws_model_named(o.describe ? "--describe" : "--model", o.describe ? o.describe : o.model);
    if (!m)
        return EXIT_INPUT;
    if (o.describe) {
        ws_describe(stdout, m);
        return close_stdout(EXIT_OK);
    }
    ws_report_catch_signals();
    if (o.table) {
        code = close_stdout(ws_table_main(&o, m));
    } else if (ws_run_result_alloc(&res, m)) {
        ws_error("out of memory");
        return EXIT_INTEGRATION;
    } else {
        code = close_stdout(ws_run_one(&o, m, &res));
        ws_run_result_free(&res);
    }
    if (ws_report_signal()) {
        /* Ended by the signal, for the shell that sent it. */
        signal(ws_report_signal(), SIG_DFL);
        raise(ws_report_signal());
    }
    return code;
}
