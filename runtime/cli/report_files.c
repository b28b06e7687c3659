/* report_files.c: opening and closing a run's output files (see report.h). */
#include "report.h"

#include <errno.h>
#include <gsl/gsl_errno.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "carve.h"
#include "message.h"

/* The arrays of the summary and the linearizations: peak_speed, peak_tau,
 * saturated (ntau each), mu (nwheel), and two linearizations, each x (nx),
 * tau (ntau), A (nx^2), B (nx ntau). */
static int arrays(ws_report *r, const ws_model *m)
{
    const size_t nx = (size_t)(m->nq + m->nnu), nt = (size_t)m->ntau;
    ws_linear *l[2] = { &r->row_lin, &r->probe_lin };
    const ws_part parts[] = {
        { &r->peak_speed, nt }, { &r->peak_tau, nt }, { &r->saturated, nt }, { &r->mu, (size_t)m->nwheel },
        { &l[0]->x, nx }, { &l[0]->tau, nt }, { &l[0]->A, nx * nx }, { &l[0]->B, nx * nt },
        { &l[1]->x, nx }, { &l[1]->tau, nt }, { &l[1]->A, nx * nx }, { &l[1]->B, nx * nt },
    };
    r->mem = ws_carve(parts, sizeof parts / sizeof parts[0]);
    return r->mem ? 0 : -1;
}

/* What must hold before --out is opened, so that a refused run truncates
 * nothing. */
static int check(ws_report *r, const ws_options *o, const ws_model *m, double duration)
{
    char err[1024];
    int status;
    const double rows = duration / o->run.dt_out + 1.0;
    if (rows > (double)o->max_rows) {
        const int logged = o->run.inputs && !o->run.duration_given;
        ws_error("%s%s%s %g s at --dt-out %s: %.3g output rows, more than --max-rows %lu (raise it "
                 "to allow the run)", logged ? "--inputs " : "--duration", logged ? o->run.inputs : "",
                 logged ? ": its history's" : "", duration, o->dt_out_arg, rows, o->max_rows);
        return EXIT_INPUT;
    }
    if (o->mu > 0 && !r->slip) {
        ws_error("--mu: model %s has no contact forces or normal loads (see its report)", m->name);
        return EXIT_INPUT;
    }
    if (o->footprint) {
        status = ws_footprint_init(&r->fp, m, r->p_plant);
        if (status) {
            ws_error("--footprint %s: %s", o->footprint, status == GSL_ENOMEM ?
                     "out of memory" : "the model gives no wheel geometry to draw");
            return status == GSL_ENOMEM ? EXIT_INTEGRATION : EXIT_INPUT;
        }
    }
    if (o->linearize && !(o->linearize_t >= 0.0 && o->linearize_t <= duration)) {
        ws_error("--linearize %s: outside the run, which spans [0, %g] s", o->linearize_arg, duration);
        return EXIT_INPUT;
    }
    if (ws_out_file_check(r->file, r->nfile, "--inputs", o->run.inputs, err, sizeof err) ||
        ws_out_file_open(r->file, r->nfile, err, sizeof err)) {
        ws_error("%.900s", err);
        return EXIT_INPUT;
    }
    return EXIT_OK;
}

/* The output files given, in r->file. */
static void name_files(ws_report *r, const ws_options *o)
{
    const char *option[3] = { "--out", "--footprint", "--linearize-out" };
    const char *path[3] = { o->out, o->footprint, o->linearize_out };
    ws_out_file **slot[3] = { &r->out_f, &r->fp_f, &r->lin_f };
    int k;
    r->nfile = 0;
    for (k = 0; k < 3; k++) {
        *slot[k] = NULL;
        if (path[k]) {
            *slot[k] = &r->file[r->nfile];
            ws_out_file_init(&r->file[r->nfile++], option[k], path[k]);
        }
    }
}

/* f's stream, truncated; NULL with the message printed. */
static FILE *stream(ws_out_file *f)
{
    FILE *s = ws_out_file_stream(f);
    if (!s)
        ws_error("%s %s: cannot open: %s", f->option, f->path, strerror(errno));
    return s;
}

/* A header that could not be written: the stream closed (it would fail
 * again at the end), the file removed, one line. */
static int header_failed(FILE **stream, ws_out_file *f)
{
    const int e = errno ? errno : EIO;
    if (*stream)
        fclose(*stream);
    *stream = NULL;
    ws_error("%s %s: cannot write: %s%s", f ? f->option : "--out", f ? f->path : "stdout", strerror(e),
             f && ws_out_file_remove(f) ? "; the file is removed" : "");
    return EXIT_INPUT;
}

static int open_streams(ws_report *r, const ws_options *o, const ws_model *m);

int ws_report_open(ws_report *r, const ws_options *o, const ws_model *m, const double p_plant[],
                   const ws_torque_law *law, double duration)
{
    int code, k;
    r->m = m;
    r->law = law;
    r->p_plant = p_plant;
    r->mu_wheel = -1;
    r->slip = m->contact_forces && m->normal_loads;
    r->out_name = o->out ? o->out : "stdout";
    name_files(r, o);
    if (arrays(r, m)) {
        ws_error("out of memory");
        return EXIT_INTEGRATION;
    }
    code = check(r, o, m, duration);
    if (code == EXIT_OK)
        code = open_streams(r, o, m);
    /* A refused run leaves no file it made, whichever failed. */
    for (k = 0; code != EXIT_OK && k < r->nfile; k++)
        ws_out_file_discard(&r->file[k]);
    return code;
}

/* The files' streams and headers, once check has opened them all. */
static int open_streams(ws_report *r, const ws_options *o, const ws_model *m)
{
    /* A table's row without --trajectories writes no rows at all: printing
     * them would cost more than the run. */
    if (o->table_row && !o->out)
        return EXIT_OK;
    if (r->out_f) {
        FILE *s = stream(r->out_f);
        if (!s)
            return EXIT_INPUT;
        r->out = ws_row_file_adopt(&r->out_file, s);
    } else {
        r->out = stdout;
    }
    if (o->npy ? ws_npy_header(r->out, &r->npy_header, m, r->slip) : ws_csv_header(r->out, m, r->slip)) {
        const int e = errno;
        if (r->out != stdout)
            ws_row_file_close(&r->out_file);
        r->out = NULL;   /* stdout: its close in main sees the error */
        errno = e;
        return header_failed(&r->out, r->out_f);
    }
    if (o->npy) {
        r->npy = &r->npy_header;
    } else {
        ws_csv_rows_start(&r->csv_rows, r->out);
        r->csv = &r->csv_rows;
    }
    if (r->fp_f && (!(r->fp_out = stream(r->fp_f)) || ws_footprint_header(r->fp_out, &r->fp)))
        return r->fp_out ? header_failed(&r->fp_out, r->fp_f) : EXIT_INPUT;
    if (r->lin_f && (!(r->lin_out = stream(r->lin_f)) || ws_csv_linear_header(r->lin_out, m)))
        return r->lin_out ? header_failed(&r->lin_out, r->lin_f) : EXIT_INPUT;
    return EXIT_OK;
}

/* A file a write failed on, its stream closed: made whole again, and the
 * one line that says so. at < 0: the failure came at the end (the last
 * rows, the header's count). */
static int settle(const ws_report *r, const ws_out_file *f, int npy, int err, double at, int code)
{
    char when[64] = "the last rows", kept[128] = "";
    unsigned long n = 0;
    int status, fd;
    if (at >= 0.0)
        snprintf(when, sizeof when, "the row at t = %.17g s", at);
    if (f && npy) {
        fd = ws_out_file_reopen(f);
        status = fd >= 0 && ws_npy_repair(fd, r->npy, &n) == 0;
        if (fd >= 0)
            close(fd);
        if (status)
            snprintf(kept, sizeof kept, "; %lu whole records kept, the shape counts them", n);
        else if (ws_out_file_remove(f))
            snprintf(kept, sizeof kept, "; the file is removed: its header is not whole");
    } else if (f && f->regular) {
        status = ws_out_file_trim(f);
        snprintf(kept, sizeof kept, "%s", status > 0 ? "; cut after its last whole row"
                 : status == 0 ? "; the file is removed: not even its header was written" : "");
    }
    ws_error("%s %s: cannot write %s: %s%s", f ? f->option : "--out", f ? f->path : "stdout", when,
             strerror(err ? err : EIO), kept);
    return code == EXIT_OK || code == EXIT_MISSED ? EXIT_INPUT : code;
}

int ws_report_close(ws_report *r, const ws_options *o, int code)
{
    /* A failed row write stopped the run; a failure at the end is found
     * here. Each file's own errno, as its failure left it. */
    const int row_out = r->write_errno && r->write_file == r->out_f;
    int out_err = row_out ? r->write_errno : 0, fp_err = r->write_errno && !row_out ? r->write_errno : 0;
    int lin_err = r->lin_errno, k;
    (void)o;
    errno = 0;
    if (r->csv && ws_csv_finish(r->csv) && !out_err)
        out_err = errno ? errno : EIO;
    if (r->npy && !out_err && ws_npy_finish(r->out, r->npy))
        out_err = errno ? errno : EIO;
    if (r->out && r->out != stdout && ws_row_file_close(&r->out_file) == EOF && !out_err)
        out_err = errno ? errno : EIO;
    if (r->fp_out && fclose(r->fp_out) == EOF && !fp_err)
        fp_err = errno ? errno : EIO;
    if (r->lin_out && fclose(r->lin_out) == EOF && !lin_err)
        lin_err = errno ? errno : EIO;
    if (out_err && r->out)
        code = settle(r, r->out_f, r->npy != NULL, out_err, row_out ? r->write_t : -1.0, code);
    if (fp_err)
        code = settle(r, r->fp_f, 0, fp_err, r->write_errno && !row_out ? r->write_t : -1.0, code);
    if (lin_err)
        code = settle(r, r->lin_f, 0, lin_err, r->lin_errno ? r->lin_t : -1.0, code);
    ws_footprint_free(&r->fp);
    for (k = 0; k < r->nfile; k++)
        if (r->file[k].fd >= 0)
            close(r->file[k].fd);
    free(r->mem);
    r->mem = NULL;
    return code;
}
