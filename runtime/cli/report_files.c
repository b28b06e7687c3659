/* report_files.c: opening and closing a run's output files (see report.h). */
#include "report.h"

#include <errno.h>
#include <gsl/gsl_errno.h>
#include <stdlib.h>
#include <string.h>

#include "carve.h"

/* Whether path can be opened for writing, checked before --out truncates
 * anything; a file created by the check is removed again. errno says why not. */
static int writable(const char *path)
{
    FILE *f = fopen(path, "r");
    const int existed = f != NULL;
    if (f)
        fclose(f);
    f = fopen(path, "a");
    if (!f)
        return 0;
    fclose(f);
    if (!existed)
        remove(path);
    return 1;
}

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
    int status;
    if (o->mu > 0 && !r->slip) {
        fprintf(stderr, "wheelsim: --mu: model %s has no contact forces or normal loads (see its report)\n", m->name);
        return EXIT_INPUT;
    }
    if (o->footprint) {
        status = ws_footprint_init(&r->fp, m, r->p_plant);
        if (status) {
            fprintf(stderr, "wheelsim: --footprint %s: %s\n", o->footprint, status == GSL_ENOMEM ?
                    "out of memory" : "the model gives no wheel geometry to draw");
            return status == GSL_ENOMEM ? EXIT_INTEGRATION : EXIT_INPUT;
        }
        if (!writable(o->footprint)) {
            fprintf(stderr, "wheelsim: --footprint %s: cannot open: %s\n", o->footprint, strerror(errno));
            return EXIT_INPUT;
        }
    }
    if (o->linearize && !(o->linearize_t >= 0.0 && o->linearize_t <= duration)) {
        fprintf(stderr, "wheelsim: --linearize %s: outside the run, which spans [0, %g] s\n",
                o->linearize_arg, duration);
        return EXIT_INPUT;
    }
    if (o->linearize_out && !writable(o->linearize_out)) {
        fprintf(stderr, "wheelsim: --linearize-out %s: cannot open: %s\n", o->linearize_out, strerror(errno));
        return EXIT_INPUT;
    }
    return EXIT_OK;
}

int ws_report_open(ws_report *r, const ws_options *o, const ws_model *m, const double p_plant[],
                   const ws_torque_law *law, double duration)
{
    int code;
    r->m = m;
    r->law = law;
    r->p_plant = p_plant;
    r->mu_wheel = -1;
    r->slip = m->contact_forces && m->normal_loads;
    r->out_name = o->out ? o->out : "stdout";
    if (arrays(r, m)) {
        fprintf(stderr, "wheelsim: out of memory\n");
        return EXIT_INTEGRATION;
    }
    code = check(r, o, m, duration);
    if (code != EXIT_OK)
        return code;
    /* A table's row without --trajectories writes no rows at all: printing
     * them would cost more than the run. */
    if (o->table_row && !o->out)
        return EXIT_OK;
    r->out = o->out ? ws_row_file_open(&r->out_file, o->out) : stdout;
    if (!r->out) {
        fprintf(stderr, "wheelsim: --out %s: cannot open: %s\n", o->out, strerror(errno));
        return EXIT_INPUT;
    }
    if (o->npy ? ws_npy_header(r->out, &r->npy_header, m, r->slip) : ws_csv_header(r->out, m, r->slip)) {
        fprintf(stderr, "wheelsim: --out %s: cannot write: %s\n", r->out_name,
                strerror(errno ? errno : EIO));
        return EXIT_INPUT;
    }
    if (o->npy) {
        r->npy = &r->npy_header;
    } else {
        ws_csv_rows_start(&r->csv_rows, r->out);
        r->csv = &r->csv_rows;
    }
    if (o->footprint && (!(r->fp_out = fopen(o->footprint, "w")) || ws_footprint_header(r->fp_out, &r->fp))) {
        fprintf(stderr, "wheelsim: --footprint %s: cannot write: %s\n", o->footprint,
                strerror(errno ? errno : EIO));
        return EXIT_INPUT;
    }
    if (o->linearize_out) {
        r->lin_out = fopen(o->linearize_out, "w");
        if (!r->lin_out || ws_csv_linear_header(r->lin_out, m)) {
            fprintf(stderr, "wheelsim: --linearize-out %s: cannot %s: %s\n", o->linearize_out,
                    r->lin_out ? "write" : "open", strerror(errno ? errno : EIO));
            return EXIT_INPUT;
        }
    }
    return EXIT_OK;
}

int ws_report_close(ws_report *r, const ws_options *o, int code)
{
    /* A row that could not be written has had its message already. */
    const int out_failed = r->write_errno && strcmp(r->write_what, "--out") == 0;
    if (r->csv && ws_csv_finish(r->csv) && !out_failed) {
        fprintf(stderr, "wheelsim: --out %s: cannot write: %s\n", r->out_name, strerror(errno ? errno : EIO));
        if (code == EXIT_OK)
            code = EXIT_INPUT;
    }
    if (r->npy && ws_npy_finish(r->out, r->npy) && !out_failed) {
        fprintf(stderr, "wheelsim: --out %s: cannot write the row count into the header: %s\n",
                r->out_name, strerror(errno ? errno : EIO));
        if (code == EXIT_OK)
            code = EXIT_INPUT;
    }
    if (r->out && r->out != stdout && ws_row_file_close(&r->out_file) == EOF && code == EXIT_OK) {
        fprintf(stderr, "wheelsim: --out %s: cannot close: %s\n", r->out_name, strerror(errno));
        code = EXIT_INPUT;
    }
    if (r->fp_out && fclose(r->fp_out) == EOF && code == EXIT_OK) {
        fprintf(stderr, "wheelsim: --footprint %s: cannot close: %s\n", o->footprint, strerror(errno));
        code = EXIT_INPUT;
    }
    ws_footprint_free(&r->fp);
    if (r->lin_out && fclose(r->lin_out) == EOF && code == EXIT_OK) {
        fprintf(stderr, "wheelsim: --linearize-out %s: cannot close: %s\n", o->linearize_out, strerror(errno));
        code = EXIT_INPUT;
    }
    free(r->mem);
    r->mem = NULL;
    return code;
}
