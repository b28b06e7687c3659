/* report.c: the row, step and probe callbacks of a run (see report.h). */
#define _POSIX_C_SOURCE 200809L   /* clock_gettime, sigaction */
#include "report.h"

#include <errno.h>
#include <math.h>
#include <signal.h>
#include <string.h>
#include <time.h>

#include "linearize.h"
#include "slip.h"

double ws_wall_time(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The signal that asked the run to stop, 0 for none. */
static volatile sig_atomic_t caught;

static void on_signal(int sig)
{
    caught = sig;
}

void ws_report_catch_signals(void)
{
    static const int sig[2] = { SIGINT, SIGTERM };
    struct sigaction sa;
    int k;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    /* A second signal acts as if none were caught: it ends the process. */
    sa.sa_flags = SA_RESETHAND | SA_RESTART;
    /* A signal ignored at the start (nohup, a shell's background job)
     * stays ignored. */
    for (k = 0; k < 2; k++) {
        struct sigaction was;
        if (sigaction(sig[k], NULL, &was) == 0 && was.sa_handler != SIG_IGN)
            sigaction(sig[k], &sa, NULL);
    }
}

int ws_report_signal(void)
{
    return caught;
}

/* mu at the row into r->mu; 1 if the model has a slip check. */
static int friction(ws_report *r, const ws_sim_row *row)
{
    return r->slip && ws_slip_friction(r->m, r->p_plant, row->x, row->tau, r->mu) == 0;
}

static void track_peaks(ws_report *r, const ws_sim_row *row)
{
    int j;
    if (friction(r, row))
        for (j = 0; j < r->m->nwheel; j++)
            if (r->mu[j] > r->mu_req || r->mu_wheel < 0) {
                r->mu_req = r->mu[j];
                r->mu_wheel = j;
                r->mu_t = row->t;
            }
    if (row->energy > r->peak_energy)
        r->peak_energy = row->energy;
    for (j = 0; j < r->m->ntau; j++) {
        const double w = fabs(row->qdot[r->m->driven_q[j]]), tau = fabs(row->tau[j]);
        if (w > r->peak_speed[j])
            r->peak_speed[j] = w;
        if (tau > r->peak_tau[j])
            r->peak_tau[j] = tau;
    }
}

void ws_report_step(void *ctx, const ws_sim_row *row)
{
    track_peaks(ctx, row);
}

/* About the law's reference, or about the run when it has none. */
static int linearize_at(ws_report *r, const ws_sim_row *row, ws_linear *l)
{
    r->lin_t = l->t = row->t;
    r->lin_status = ws_linearize(r->m, r->p_plant, r->law->reference_state, r->law->ctx, row->t,
                                 row->x, row->tau, l->x, l->tau, l->A, l->B);
    return r->lin_status;
}

void ws_report_probe(void *ctx, const ws_sim_row *row)
{
    ws_report *r = ctx;
    r->probed = linearize_at(r, row, &r->probe_lin) == 0;
}

/* Rows are flushed at least every FLUSH_S of wall time, and the files are
 * closed (and checked) at the end, whatever ends the run: a flush is a
 * write call that costs more than a row of a fast run, and rows held back
 * are lost only if the process is killed. 0.1 s is what a person watching
 * the file grow notices. */
#define FLUSH_S 0.1

/* The row into --out and --footprint. */
static int write_row(ws_report *r, const ws_sim_row *row, int flush)
{
    double pose[3];
    const double *ref, *mu = r->slip ? r->mu : NULL;
    if (!r->out)
        return 0;   /* a table's row without --trajectories */
    ref = ws_torque_law_pose(r->law, row->t, pose);
    if (r->npy ? ws_npy_row(r->out, r->npy, r->m, r->p_plant, row, ref, mu)
               : ws_csv_row(r->csv, r->m, r->p_plant, row, ref, mu, flush)) {
        r->write_errno = errno ? errno : EIO;
        r->write_what = "--out";
        r->write_file = r->out_f;
        r->write_t = row->t;
        return -1;
    }
    if (r->fp_out && ws_footprint_block(r->fp_out, &r->fp, row->t, row->x, r->rows == 0, flush)) {
        r->write_errno = errno ? errno : EIO;
        r->write_what = "--footprint";
        r->write_file = r->fp_f;
        r->write_t = row->t;
        return -1;
    }
    return 0;
}

int ws_report_row(void *ctx, const ws_sim_row *row)
{
    ws_report *r = ctx;
    const double t_wall = ws_wall_time();
    if (caught)
        return -1;
    const int flush = t_wall - r->flushed >= FLUSH_S;
    if (flush)
        r->flushed = t_wall;
    track_peaks(r, row);   /* fills r->mu for the row */
    if (write_row(r, row, flush))
        return -1;
    if (r->lin_out) {
        const ws_linear *l = &r->row_lin;
        if (linearize_at(r, row, &r->row_lin))
            return -1;
        if (ws_csv_linear_row(r->lin_out, r->m, row->t, l->x, l->tau, l->A, l->B, flush)) {
            r->lin_errno = errno ? errno : EIO;
            return -1;
        }
    }
    if (r->rows == 0)
        r->energy0 = row->energy;
    r->rows++;
    r->t = row->t;
    r->pose[0] = row->x[0];
    r->pose[1] = row->x[1];
    r->pose[2] = row->x[2];
    r->energy = row->energy;
    r->work = row->work;
    return 0;
}
