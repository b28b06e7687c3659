/* table_main.c: wheelsim --table: every row of a run table (or of a slice)
 * as one run of ws_run_one, in one process, the model set up once; one
 * result row each (see table_main.h). */
#define _POSIX_C_SOURCE 200809L   /* mkstemp, fdopen, fsync, mkdir */
#include "table_main.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "line_buf.h"
#include "message.h"
#include "numbers.h"
#include "report.h"
#include "results.h"
#include "run_one.h"
#include "run_table.h"
#include "shortest_double.h"

/* What every row needs, allocated once. */
typedef struct table_run {
    const ws_options *base;
    const ws_model *m;
    ws_table t;
    ws_options *row;       /* the base options with the row's values */
    ws_run_result res;
    double *v;             /* ncol: the row's values */
    char *texts;           /* NAME=VALUE of each parameter cell, ncol x TEXT_LEN */
    char where[320];       /* the row's place, for messages */
    char column[340];      /* where, ", column": names a parameter cell's setting */
    char id[128];
} table_run;

#define TEXT_LEN 320

/* The row's values into tr->row; -1 with the message in err for a value the
 * options would refuse. */
static int apply(table_run *tr, char *err, size_t errlen)
{
    ws_options *o = tr->row;
    ws_select_request *rq = &o->run;
    int k;
    *o = *tr->base;
    o->table_row = 1;
    for (k = 0; k < tr->t.ncol; k++) {
        const ws_table_column *c = &tr->t.col[k];
        const double v = tr->v[k];
        char *text = tr->texts + (size_t)k * TEXT_LEN, num[WS_DOUBLE_BUF + 1];
        if (isnan(v))
            continue;
        switch (c->kind) {
        case WS_COL_PARAM:
        case WS_COL_PLANT_PARAM:
            if (rq->nsettings == WS_MAX_SETTINGS)
                return ws_message(err, errlen, "%s, column '%s': more than %d parameter settings",
                                  tr->where, c->head, WS_MAX_SETTINGS);
            num[ws_format_double(v, num)] = '\0';
            snprintf(text, TEXT_LEN, "%s=%s", c->name, num);
            rq->setting[rq->nsettings].option = tr->column;
            rq->setting[rq->nsettings].text = text;
            rq->setting[rq->nsettings].plant_only = c->kind == WS_COL_PLANT_PARAM;
            rq->nsettings++;
            break;
        case WS_COL_FROM:
            rq->from[c->index] = v;
            break;
        case WS_COL_TO:
            rq->to[c->index] = v;
            break;
        case WS_COL_GAIN: {
            double *const gain[] = { &rq->gains.kx, &rq->gains.ky, &rq->gains.kth, &rq->gains.kv[0],
                                     &rq->gains.kv[1], &rq->gains.ksigma };
            if (!(v >= 0.0))
                return ws_message(err, errlen, "%s, column '%s': %g: gains must be non-negative",
                                  tr->where, c->head, v);
            *gain[c->index] = v;
            rq->ksigma_set |= c->index == WS_GAIN_KSIGMA;
            break;
        }
        default:
            break;
        }
    }
    ws_options_retarget(o);
    return 0;
}

/* Row row's trajectory goes to DIR/.<id>.csv.tmp, renamed to DIR/<id>.csv
 * once the run is over, so that a file of that name is always whole. */
static void trajectory_names(const table_run *tr, char *tmp, char *final, size_t n)
{
    snprintf(tmp, n, "%s/.%s.csv.tmp", tr->base->trajectories, tr->id);
    snprintf(final, n, "%s/%s.csv", tr->base->trajectories, tr->id);
}

/* One row: its values, its run, its trajectory. Returns its exit status. */
static int run_row(table_run *tr, int row)
{
    char err[WS_REASON_LEN], tmp[4096], final[4096];
    ws_run_result *res = &tr->res;
    ws_table_where(&tr->t, row, tr->where, sizeof tr->where);
    snprintf(tr->column, sizeof tr->column, "%s, column", tr->where);
    if (ws_table_row(&tr->t, row, tr->base->seed, tr->v, tr->id, sizeof tr->id, err, sizeof err) ||
        apply(tr, err, sizeof err)) {
        ws_run_result_clear(res, tr->m);
        res->status = WS_RUN_BAD;
        res->code = EXIT_INPUT;
        snprintf(res->reason, sizeof res->reason, "%s", err);
        return res->code;
    }
    if (tr->base->trajectories) {
        trajectory_names(tr, tmp, final, sizeof tmp);
        tr->row->out = tmp;
    }
    ws_run_one(tr->row, tr->m, res);
    if (tr->base->trajectories && access(tmp, F_OK) == 0 && rename(tmp, final) != 0) {
        res->status = WS_RUN_FAILED;
        res->code = EXIT_INPUT;
        ws_message(res->reason, sizeof res->reason, "--trajectories %.200s: cannot rename %.200s: %s",
                   tr->base->trajectories, tmp, strerror(errno));
        remove(tmp);
    }
    return res->code;
}

/* The table's exit status from a row's: bad input (2) over a failure (1)
 * over a miss or a refusal (3) over success. */
static int worse(int a, int b)
{
    static const int rank[] = { 0, 2, 3, 1 };   /* by code 0..3 */
    /* Beyond 3: stopped by a signal, the worst of all. */
#define RANK(c) ((c) >= 0 && (c) <= 3 ? rank[c] : 4)
    return RANK(b) > RANK(a) ? b : a;
#undef RANK
}

/* The results' stream: stdout; a temporary file beside --results, renamed
 * over it when complete; or, when --results names something that exists and
 * is not a regular file (a device, a pipe), that itself, which a rename
 * would replace (tmp is then ""). */
static FILE *results_open(const char *path, char *tmp, size_t n)
{
    struct stat sb;
    int fd;
    FILE *f;
    tmp[0] = '\0';
    if (!path)
        return stdout;
    if (stat(path, &sb) == 0 && !S_ISREG(sb.st_mode))
        return fopen(path, "w");
    snprintf(tmp, n, "%s.XXXXXX", path);
    fd = mkstemp(tmp);
    if (fd < 0)
        return NULL;
    f = fdopen(fd, "w");
    if (!f) {
        close(fd);
        remove(tmp);
    }
    return f;
}

/* Flush, sync and rename the results into place; 0, or -1 with errno. */
static int results_close(FILE *f, const char *path, const char *tmp, int failed)
{
    int bad = failed || fflush(f) == EOF || ferror(f);
    if (f == stdout)
        return bad ? -1 : 0;
    if (!*tmp)
        return fclose(f) == EOF || bad ? -1 : 0;
    bad = bad || fsync(fileno(f)) != 0;
    bad = fclose(f) == EOF || bad;
    /* mkstemp's file is 0600; results are as readable as any output. */
    bad = bad || chmod(tmp, 0644) != 0 || rename(tmp, path) != 0;
    if (bad)
        remove(tmp);
    return bad ? -1 : 0;
}

static int setup(table_run *tr, char *err, size_t errlen)
{
    const ws_options *o = tr->base;
    struct stat sb;
    if (ws_table_read(&tr->t, o->table, tr->m, ws_parse_number, err, errlen))
        return -1;
    if (o->rows_arg && (o->row_first > (unsigned long)tr->t.nrows || o->row_last > (unsigned long)tr->t.nrows))
        return ws_message(err, errlen, "--rows %s: %s has %d rows", o->rows_arg, o->table, tr->t.nrows);
    if (o->trajectories && (stat(o->trajectories, &sb) != 0 || !S_ISDIR(sb.st_mode)) &&
        mkdir(o->trajectories, 0777) != 0)
        return ws_message(err, errlen, "--trajectories %s: not a folder, and cannot be made one: %s",
                          o->trajectories, strerror(errno));
    tr->row = malloc(sizeof *tr->row);
    tr->v = calloc((size_t)tr->t.ncol, sizeof *tr->v);
    tr->texts = calloc((size_t)tr->t.ncol, TEXT_LEN);
    if (!tr->row || !tr->v || !tr->texts || ws_run_result_alloc(&tr->res, tr->m))
        return ws_message(err, errlen, "out of memory");
    return 0;
}

static void teardown(table_run *tr)
{
    ws_table_free(&tr->t);
    ws_run_result_free(&tr->res);
    free(tr->row);
    free(tr->v);
    free(tr->texts);
}

int ws_table_main(const ws_options *o, const ws_model *m)
{
    static ws_line line;   /* a few KiB: not for the stack */
    table_run tr;
    char err[WS_REASON_LEN], tmp[4096];
    FILE *out = NULL;
    int row, first, last, code = EXIT_OK;
    const int timing = !o->no_timing;
    memset(&tr, 0, sizeof tr);
    tr.base = o;
    tr.m = m;
    if (setup(&tr, err, sizeof err)) {
        ws_error("%.400s", err);
        teardown(&tr);
        return EXIT_INPUT;
    }
    out = results_open(o->results, tmp, sizeof tmp);
    if (!out) {
        ws_error("--results %s: cannot open: %s", o->results, strerror(errno));
        teardown(&tr);
        return EXIT_INPUT;
    }
    first = o->rows_arg ? (int)o->row_first - 1 : 0;
    last = o->rows_arg && o->row_last ? (int)o->row_last : tr.t.nrows;
    ws_line_start(&line, out);
    ws_results_header(&line, &tr.t, m, timing);
    ws_line_end(&line, 0);
    /* A signal ends the table after the row it stopped: the results so far
     * are written whole. */
    for (row = first; row < last && !ws_report_signal(); row++) {
        code = worse(code, run_row(&tr, row));
        ws_results_row(&line, &tr.t, row, tr.id, tr.v, &tr.res, m, timing, 0);
    }
    if (results_close(out, o->results, tmp, line.err)) {
        ws_error("--results %s: cannot write: %s", o->results ? o->results : "stdout",
                 strerror(errno ? errno : EIO));
        code = EXIT_INPUT;
    }
    teardown(&tr);
    return code;
}
