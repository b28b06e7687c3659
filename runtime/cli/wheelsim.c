/* wheelsim.c: the command-line simulator: wiring, reporting, exit status.
 *
 * Exit status: 0 success; 1 the integration failed (the rows written so far
 * are kept); 2 bad input, including an output file that cannot be written;
 * 3 a planned run (track, feedforward) ended farther from its goal than
 * --goal-tol, with the reason on one line.
 * Every message goes to stderr on one line, prefixed "wheelsim: ". */
#define _POSIX_C_SOURCE 199309L   /* clock_gettime */

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <gsl/gsl_errno.h>

#include "control.h"
#include "control_posture.h"
#include "csv.h"
#include "footprint.h"
#include "linearize.h"
#include "npy.h"
#include "options.h"
#include "plan.h"
#include "plan_posture.h"
#include "replay.h"
#include "row_file.h"
#include "sim.h"
#include "slip.h"
#include "wheel_model.h"

enum { EXIT_OK = 0, EXIT_INTEGRATION = 1, EXIT_INPUT = 2, EXIT_MISSED = 3, EXIT_SLIP = 3 };

/* One linearization: time, x*, tau*, A, B (see linearize.h). */
typedef struct linear {
    double t, *x, *tau, *A, *B;
} linear;

/* What the row and step callbacks keep: the output stream and the figures
 * of the summary. Peaks are taken over every accepted integration step, so
 * that a coarse --dt-out cannot hide them; the pose and the energy balance
 * are those of the last output row, which is the final time. */
typedef struct report {
    const ws_model *m;
    FILE *out;
    ws_npy *npy;           /* --format npy, once its header is written; else NULL (CSV) */
    ws_csv_rows *csv;      /* the CSV's rows, once its header is written; else NULL */
    FILE *fp_out;          /* --footprint, or NULL */
    ws_footprint fp;
    int write_errno;       /* non-zero once a write failed */
    const char *write_what; /* the option naming the file that failed */
    unsigned long rows;
    double t, pose[3], energy0, energy, work;
    double peak_energy;    /* max T: the scale of the energy balance */
    double *peak_speed;    /* ntau: max |phi dot| of each driven wheel */
    double *peak_tau;      /* ntau: max |tau| */
    double *saturated;     /* ntau: time at the torque limit */
    const double *p_plant; /* for the slip check */
    int slip;              /* 1 if the model has contact forces and normal loads */
    double mu_req, mu_t;   /* max over steps and wheels of |F|/N, and when */
    int mu_wheel;
    double *mu;            /* nwheel: |F|/N at the latest row or step */
    /* The law's reference columns; the linearizations, about its reference
     * state (about the run without one), at the latest output row for
     * --linearize-out and at --linearize's time. */
    const ws_torque_law *law;
    FILE *lin_out;         /* --linearize-out, or NULL */
    int lin_errno;         /* non-zero once a write to it failed */
    int lin_status;        /* non-zero once ws_linearize failed */
    double flushed;        /* wall time of the latest flush of the row files */
    double lin_t;          /* the time of the latest one */
    linear row_lin, probe_lin;
    int probed;            /* probe_lin holds --linearize's matrices */
} report;

/* mu at the row into r->mu; 1 if the model has a slip check. */
static int friction(report *r, const ws_sim_row *row)
{
    return r->slip && ws_slip_friction(r->m, r->p_plant, row->x, row->tau, r->mu) == 0;
}

static void track_peaks(report *r, const ws_sim_row *row)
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

static void on_step(void *ctx, const ws_sim_row *row)
{
    track_peaks(ctx, row);
}

static int linearize_at(report *r, const ws_sim_row *row, linear *l)
{
    r->lin_t = l->t = row->t;
    r->lin_status = ws_linearize(r->m, r->p_plant, r->law->reference_state, r->law->ctx, row->t,
                                 row->x, row->tau, l->x, l->tau, l->A, l->B);
    return r->lin_status;
}

static void on_probe(void *ctx, const ws_sim_row *row)
{
    report *r = ctx;
    r->probed = linearize_at(r, row, &r->probe_lin) == 0;
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Rows are flushed at least every FLUSH_S of wall time, and the files are
 * closed (and checked) at the end, whatever ends the run: a flush is a
 * write call that costs more than a row of a fast run, and rows held back
 * are lost only if the process is killed. 0.1 s is what a person watching
 * the file grow notices. */
#define FLUSH_S 0.1

static int on_row(void *ctx, const ws_sim_row *row)
{
    report *r = ctx;
    const double t_wall = now();
    const int flush = t_wall - r->flushed >= FLUSH_S;
    double pose[3];
    const double *ref = ws_torque_law_pose(r->law, row->t, pose);
    if (flush)
        r->flushed = t_wall;
    track_peaks(r, row);   /* fills r->mu for the row */
    if (r->npy ? ws_npy_row(r->out, r->npy, r->m, r->p_plant, row, ref, r->slip ? r->mu : NULL)
               : ws_csv_row(r->csv, r->m, r->p_plant, row, ref, r->slip ? r->mu : NULL, flush)) {
        r->write_errno = errno ? errno : EIO;
        r->write_what = "--out";
        return -1;
    }
    if (r->fp_out && ws_footprint_block(r->fp_out, &r->fp, row->t, row->x, r->rows == 0, flush)) {
        r->write_errno = errno ? errno : EIO;
        r->write_what = "--footprint";
        return -1;
    }
    if (r->lin_out) {
        const linear *l = &r->row_lin;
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

/* --linearize: A and B, labelled, with x* and tau*. */
static void print_linearization(FILE *f, const report *r, const linear *l)
{
    const ws_model *m = r->m;
    const int nx = m->nq + m->nnu;
    int i, j, w = 11;   /* the row labels' width: the longest state name */
#define STATE(i) ((i) < m->nq ? m->q_names[i] : m->nu_names[(i) - m->nq])
    for (i = 0; i < nx; i++)
        if ((int)strlen(STATE(i)) > w)
            w = (int)strlen(STATE(i));
    fprintf(f, "linearization of %s at t = %.15g s, %s; plant parameters\n", m->name, l->t,
            ws_linearize_about(r->law->reference_state != NULL));
    fprintf(f, "x* =");
    for (i = 0; i < nx; i++)
        fprintf(f, " %s %.10e%s", STATE(i), l->x[i], i + 1 < nx ? "," : "\n");
    fprintf(f, "tau* =");
    for (i = 0; i < m->ntau; i++)
        fprintf(f, " %s %.10e%s", m->tau_names[i], l->tau[i], i + 1 < m->ntau ? "," : "\n");
    fprintf(f, "A = d(xdot)/dx: row r, column c is d(rate of r)/dc\n%-*s", w, "");
    for (j = 0; j < nx; j++)
        fprintf(f, " %17s", STATE(j));
    fputc('\n', f);
    for (i = 0; i < nx; i++) {
        fprintf(f, "%-*s", w, STATE(i));
        for (j = 0; j < nx; j++)
            fprintf(f, " %17.10e", l->A[i * nx + j]);
        fputc('\n', f);
    }
    fprintf(f, "B = d(xdot)/dtau: row r, column k is d(rate of r)/d(input k)\n%-*s", w, "");
    for (j = 0; j < m->ntau; j++)
        fprintf(f, " %17s", m->tau_names[j]);
    fputc('\n', f);
    for (i = 0; i < nx; i++) {
        fprintf(f, "%-*s", w, STATE(i));
        for (j = 0; j < m->ntau; j++)
            fprintf(f, " %17.10e", l->B[i * m->ntau + j]);
        fputc('\n', f);
    }
#undef STATE
}

static const ws_model *find_model(const char *name)
{
    int i;
    for (i = 0; ws_models[i]; i++)
        if (strcmp(ws_models[i]->name, name) == 0)
            return ws_models[i];
    return NULL;
}

static void list_models(FILE *f)
{
    int i;
    for (i = 0; ws_models[i]; i++)
        fprintf(f, "%s\t%s\tnq %d, nnu %d, ntau %d, %d castor(s), %d steering, class (%d,%d)\n",
                ws_models[i]->name, ws_models[i]->source, ws_models[i]->nq, ws_models[i]->nnu,
                ws_models[i]->ntau, ws_models[i]->ncastor, ws_models[i]->nsteer,
                ws_models[i]->mobility_degree, ws_models[i]->steer_degree);
}

/* --describe: everything a user needs to write --param, --init and
 * --torque for the model, and its Campion class. */
static void describe(FILE *f, const ws_model *m)
{
    double *p = malloc(sizeof(double) * (size_t)(m->nparam > 0 ? m->nparam : 1));
    int i;
    fprintf(f, "model %s (from %s): Campion class (%d,%d), %d velocities in nu, %d constraint rows\n",
            m->name, m->source, m->mobility_degree, m->steer_degree, m->nnu, m->nc);
    fprintf(f, "parameters (--param NAME=VALUE; each sets that one field only):\n");
    if (p)
        m->params_default(p);
    for (i = 0; i < m->nparam; i++)
        fprintf(f, "  %-12s %-14.10g %-10s %s\n", m->param_names[i], p ? p[i] : NAN,
                m->param_units[i], m->param_docs[i]);
    fprintf(f, "state x = [q; nu] (--init, %d values):", m->nq + m->nnu);
    for (i = 0; i < m->nq; i++)
        fprintf(f, " %s", m->q_names[i]);
    for (i = 0; i < m->nnu; i++)
        fprintf(f, " %s", m->nu_names[i]);
    if (m->nu_body) {
        fprintf(f, "\nvelocities nu on the body twist (v_x, v_y, omega):\n");
        for (i = 0; i < m->nnu - m->nsteer; i++)
            fprintf(f, "  %-12s [%g, %g, %g]\n", m->nu_names[i], m->nu_body[3 * i],
                    m->nu_body[3 * i + 1], m->nu_body[3 * i + 2]);
    } else {
        fprintf(f, "\nvelocities nu on the body twist: rows that depend on the steering "
                "coordinates (see %s_velocity_map)\n", m->name);
    }
    for (i = m->nnu - m->nsteer; i < m->nnu; i++)
        fprintf(f, "  %-12s the rate of %s\n", m->nu_names[i], m->q_names[m->steer_q[i - (m->nnu - m->nsteer)]]);
    fprintf(f, "inputs tau (--torque, --torque-limit, %d values):", m->ntau);
    for (i = 0; i < m->ntau; i++)
        fprintf(f, " %s", m->tau_names[i]);
    fprintf(f, "\nwheels (%d):", m->nwheel);
    for (i = 0; i < m->nwheel; i++) {
        static const char *const type[] = {"fixed", "castor", "steerable", "swedish"};
        const int sq = m->wheel_steer_q1 ? m->wheel_steer_q1[i] : 0, t = m->wheel_type[i];
        fprintf(f, " %s %s%s%s%s", m->wheel_names[i], t >= 0 && t <= WS_WHEEL_SWEDISH ? type[t] : "?",
                sq ? " steered by " : "", sq ? m->q_names[sq - 1] : "", i + 1 < m->nwheel ? "," : "");
    }
    fprintf(f, "\n");
    free(p);
}

static void summary(const ws_options *o, const report *r, const ws_sim_stats *st,
                    const char *out_name, double wall)
{
    const ws_model *m = r->m;
    const double residual = fabs(r->energy - r->energy0 - r->work);
    const double scale = r->peak_energy;
    int j;

    fprintf(stderr, "wheelsim: %s, controller %s, %s (rtol %g, atol %g), %lu rows to %s\n",
            m->name, o->controller_name, o->stepper_name, o->rtol, o->atol, r->rows, out_name);
    if (r->rows == 0)
        return;
    fprintf(stderr, "  final pose:       x %.10f m, y %.10f m, theta %.10f rad at t = %g s\n",
            r->pose[0], r->pose[1], r->pose[2], r->t);
    fprintf(stderr, "  error to goal:    position %.3e m, heading %.3e rad\n",
            hypot(r->pose[0] - o->to[0], r->pose[1] - o->to[1]),
            fabs(ws_wrap_angle(r->pose[2] - o->to[2])));
    fprintf(stderr, "  peak wheel speed:");
    for (j = 0; j < m->ntau; j++)
        fprintf(stderr, " |d%s| %.6g rad/s%s", m->q_names[m->driven_q[j]], r->peak_speed[j],
                j + 1 < m->ntau ? "," : "\n");
    fprintf(stderr, "  peak torque:     ");
    for (j = 0; j < m->ntau; j++)
        fprintf(stderr, " |%s| %.6g N m%s", m->tau_names[j], r->peak_tau[j],
                j + 1 < m->ntau ? "," : "\n");
    if (o->torque_limit) {
        fprintf(stderr, "  saturated:       ");
        for (j = 0; j < m->ntau; j++)
            fprintf(stderr, " %s %.4g s%s", m->tau_names[j], r->saturated[j],
                    j + 1 < m->ntau ? "," : "\n");
    }
    fprintf(stderr, "  energy balance:   |T - T(0) - W| = %.3e J, %.3e of the peak T %.6g J "
            "(T(0) %.6g J, T %.6g J, W %.6g J)\n", residual, scale > 0.0 ? residual / scale : 0.0,
            scale, r->energy0, r->energy, r->work);
    if (r->slip && r->mu_wheel >= 0)
        fprintf(stderr, "  friction needed:  mu_req %.4g = |F|/N at wheel %s, t = %.4g s\n", r->mu_req,
                ws_wheel_name(m, r->mu_wheel), r->mu_t);
    if (st->jacobian_evals > 0)
        fprintf(stderr, "  rhs evaluations:  %lu (%lu steps, %lu Jacobians)\n", st->rhs_evals,
                st->steps, st->jacobian_evals);
    else
        fprintf(stderr, "  rhs evaluations:  %lu (%lu steps)\n", st->rhs_evals, st->steps);
    fprintf(stderr, "  wall time:        %.3f s\n", wall);
}

/* Why a planned run ended off its goal, most specific cause first, in buf. */
static void miss_reason(const ws_options *o, const report *r, char *buf, size_t n)
{
    const ws_model *m = r->m;
    int j, worst = -1;
    for (j = 0; j < m->ntau; j++)
        if (r->saturated[j] > 0.0 && (worst < 0 || r->saturated[j] > r->saturated[worst]))
            worst = j;
    if (r->t < o->tf)
        snprintf(buf, n, "the run ends at t = %g s, before the plan does (--tf %g)", r->t, o->tf);
    else if (worst >= 0)
        snprintf(buf, n, "input %s was saturated at --torque-limit for %.4g s, so the "
                 "controller could not follow the plan", m->tau_names[worst], r->saturated[worst]);
    else if (o->controller == WS_CONTROL_FEEDFORWARD)
        snprintf(buf, n, "feedforward has no pose feedback, so the plant's deviation from the "
                 "controller's model is never corrected (use --controller track)");
    else
        snprintf(buf, n, "the tracking error had not decayed by the end: the plant differs "
                 "from the controller's model (--plant-param) or the gains are too low");
}

/* Whether --control-rate holds the controller's fastest first-order loop:
 * the computed torque's velocity loop kv or, for a steered model, the
 * steering loop ksigma (the pose loop, at most v sqrt(k_y) ~ 8 rad/s, is
 * far slower). A zero-order hold multiplies such a loop's error by
 * 1 - k / rate every sample, which decays only for k / rate < 2. Returns
 * EXIT_OK, or the exit status with the message printed. */
static int rate_check(const ws_options *o, const ws_model *m, double kv, double ksigma)
{
    const int steer = m->nsteer > 0 && ksigma > kv;
    const double k = steer ? ksigma : kv;
    const char *option = steer ? "--ksigma" : "--kv";
    if (o->control_rate == 0.0 || k < 2.0 * o->control_rate)
        return EXIT_OK;
    fprintf(stderr, "wheelsim: --control-rate %s: the sampled control cannot hold the gains at "
            "that rate: with a zero-order hold a loop of gain k multiplies its error by 1 - k/rate "
            "every sample and grows unless k/rate < 2, so %s %g /s needs more than %g Hz (raise "
            "--control-rate or lower %s)\n", o->rate_arg, option, k, k / 2.0, option);
    return EXIT_INPUT;
}

/* The posture plan and its controller for a class (3,0), (2,1) or (1,2)
 * model: plans from --from to --to, starts the run's steering (and castors,
 * trailing) along the plan's first motion unless --init gave the state, and
 * refuses a plan through a steering singularity or a model whose inputs do
 * not reach every velocity. Returns an exit status, the message printed. */
static int posture_setup(const ws_options *o, const ws_model *m, const double p_ctrl[],
                         const double p_plant[], double x0[], ws_posture_plan *pl,
                         ws_posture_control *c)
{
    double sigma0[WS_POSTURE_MAX_NU], where = 0.0;
    const char *why = "";
    ws_posture_gains g;
    int k, status, miss;
    for (k = 0; k < m->nsteer; k++)
        sigma0[k] = x0[m->steer_q[k]];
    status = ws_posture_plan_init(pl, m, p_ctrl, o->from, o->to, o->tf, sigma0, &why, &where);
    if (status == GSL_ESING) {
        fprintf(stderr, "wheelsim: --from %g,%g,%g --to %g,%g,%g: the plan passes through a "
                "steering singularity at t = %.4g s: %s%s%s%s\n", o->from[0], o->from[1],
                o->from[2], o->to[0], o->to[1], o->to[2], where, why,
                pl->singular_wheel >= 0 ? " (wheel " : "",
                pl->singular_wheel >= 0 ? ws_wheel_name(m, pl->singular_wheel) : "",
                pl->singular_wheel >= 0 ? ")" : "");
        return EXIT_INPUT;
    }
    if (status) {
        fprintf(stderr, "wheelsim: --from, --to, --tf: the posture planner refused them\n");
        return EXIT_INPUT;
    }
    if (!o->init) {
        ws_posture_ref ref;
        double w[3], beta[WS_POSTURE_MAX_Q];
        if (ws_posture_plan_eval(pl, 0.0, &ref)) {
            fprintf(stderr, "wheelsim: --from %g,%g,%g: no steering for the plan's start\n",
                    o->from[0], o->from[1], o->from[2]);
            return EXIT_INPUT;
        }
        for (k = 0; k < m->nsteer; k++)
            x0[m->steer_q[k]] = ref.sigma[k];
        ws_posture_plan_start_direction(pl, w);
        if (m->ncastor > 0 && (w[0] != 0.0 || w[1] != 0.0 || w[2] != 0.0) &&
            m->ncastor <= WS_POSTURE_MAX_Q) {
            m->castor_trail(p_plant, w, beta);
            for (k = 0; k < m->ncastor; k++)
                if (isfinite(beta[k]))
                    x0[m->castor_q[k]] = beta[k];
        }
    }
    miss = ws_posture_unreached(m, p_ctrl, x0);
    if (miss != -1) {
        const int dm = m->nnu - m->nsteer;
        if (miss < 0)
            fprintf(stderr, "wheelsim: --model %s: the input map E is not finite at the start\n",
                    m->name);
        else
            fprintf(stderr, "wheelsim: --model %s: Campion class (%d,%d): the controller needs "
                    "every velocity driven, but no input reaches %s%s (E has rank below %d at "
                    "the start); simulate it with --controller none --torque\n", m->name,
                    m->mobility_degree, m->steer_degree, miss < dm ? "the velocity " :
                    "the steering coordinate ", miss < dm ? m->nu_names[miss] :
                    m->q_names[m->steer_q[miss - dm]], m->nnu);
        return EXIT_INPUT;
    }
    ws_posture_gains_default(&g, o->gains.kv[0]);
    if (o->ksigma_set)
        g.ksigma = o->gains.ksigma;
    status = rate_check(o, m, g.kv, g.ksigma);
    if (status != EXIT_OK)
        return status;
    if (ws_posture_control_init(c, o->controller, m, p_ctrl, pl, &g)) {
        fprintf(stderr, "wheelsim: --controller %s: cannot be set up for model %s\n",
                o->controller_name, m->name);
        return EXIT_INPUT;
    }
    return EXIT_OK;
}

int main(int argc, char **argv)
{
    ws_options o;
    char err[512];
    const ws_model *m;
    double *mem = NULL, *p_ctrl, *p_plant, *torque, *limit, *x0;
    ws_plan_axes axes;
    const char *why = "";
    ws_plan plan;
    const ws_plan *planp = &plan;
    ws_control ctl;
    ws_posture_plan pplan;
    ws_posture_control pctl;
    int posture = 0;       /* a posture plan and its controller drive the run */
    ws_replay replay = { 0, 0, 0, NULL, NULL };
    ws_torque_law law = { 0 };
    double duration;
    ws_sim_config cfg;
    ws_sim_stats st;
    report r;
    ws_npy npy;
    static ws_csv_rows csv;   /* 16 KiB: not on the stack */
    ws_row_file out_file = { NULL, NULL };
    const char *out_name = "stdout";
    double t0, wall;
    int status, code = EXIT_OK;

    /* A line a write: unbuffered, the summary went out in pieces, a
       system call each, which a short run notices. */
    setvbuf(stderr, NULL, _IOLBF, BUFSIZ);
    if (ws_options_parse(argc, argv, &o, err, sizeof err)) {
        fprintf(stderr, "wheelsim: %s\n", err);
        return EXIT_INPUT;
    }
    if (o.help) {
        fputs(ws_options_usage(), stdout);
        return EXIT_OK;
    }
    if (o.list_models) {
        list_models(stdout);
        return EXIT_OK;
    }
    m = find_model(o.describe ? o.describe : o.model);
    if (!m) {
        int i;
        fprintf(stderr, "wheelsim: %s %s: unknown model; models/%s.toml is built in by the "
                "next make (known:", o.describe ? "--describe" : "--model",
                o.describe ? o.describe : o.model, o.describe ? o.describe : o.model);
        for (i = 0; ws_models[i]; i++)
            fprintf(stderr, " %s", ws_models[i]->name);
        fprintf(stderr, ")\n");
        return EXIT_INPUT;
    }
    if (o.describe) {
        describe(stdout, m);
        return EXIT_OK;
    }

    /* p_ctrl, p_plant (nparam each), torque, limit (ntau each), x0 (nq + nnu),
     * peak_speed, peak_tau, saturated (ntau each), mu (nwheel), and two
     * linearizations, each x (nx), tau (ntau), A (nx^2), B (nx ntau) */
    mem = calloc((size_t)(2 * m->nparam + 5 * m->ntau + m->nwheel + m->nq + m->nnu +
                          2 * (m->nq + m->nnu + 1) * (m->nq + m->nnu + m->ntau)), sizeof(double));
    if (!mem) {
        fprintf(stderr, "wheelsim: out of memory\n");
        return EXIT_INTEGRATION;
    }
    p_ctrl = mem;
    p_plant = p_ctrl + m->nparam;
    torque = p_plant + m->nparam;
    limit = torque + m->ntau;
    x0 = limit + m->ntau;
    memset(&r, 0, sizeof r);
    r.mu_wheel = -1;
    r.m = m;
    r.peak_speed = x0 + m->nq + m->nnu;
    r.peak_tau = r.peak_speed + m->ntau;
    r.saturated = r.peak_tau + m->ntau;
    r.mu = r.saturated + m->ntau;
    {
        const int nx = m->nq + m->nnu;
        linear *l[2] = { &r.row_lin, &r.probe_lin };
        double *d = r.mu + m->nwheel;
        for (int k = 0; k < 2; k++) {
            l[k]->x = d;
            l[k]->tau = d + nx;
            l[k]->A = l[k]->tau + m->ntau;
            l[k]->B = l[k]->A + nx * nx;
            d = l[k]->B + nx * m->ntau;
        }
    }

    if (ws_options_resolve(&o, m, p_ctrl, p_plant, torque, limit, x0, err, sizeof err)) {
        fprintf(stderr, "wheelsim: %s\n", err);
        code = EXIT_INPUT;
        goto done;
    }
    duration = o.duration;
    if (o.inputs) {
        FILE *f = fopen(o.inputs, "r");
        if (!f) {
            fprintf(stderr, "wheelsim: --inputs %s: cannot open: %s\n", o.inputs, strerror(errno));
            code = EXIT_INPUT;
            goto done;
        }
        status = ws_replay_load(&replay, m, f, o.hold, err, sizeof err);
        fclose(f);
        if (status) {
            fprintf(stderr, "wheelsim: --inputs %s: %s\n", o.inputs, err);
            code = EXIT_INPUT;
            goto done;
        }
        if (!o.duration_given)
            duration = ws_replay_end(&replay);
        /* The same guard as ws_options_parse's: 10^9 rows is a typing error. */
        if (!(duration > 0.0) || duration / o.dt_out > 1e9) {
            fprintf(stderr, "wheelsim: --inputs %s: the history ends at t = %g s: give --duration "
                    "(and a --dt-out that makes at most 1e9 rows)\n", o.inputs, duration);
            code = EXIT_INPUT;
            goto done;
        }
    }
    if (o.inputs) {
        planp = NULL;   /* a replay has no reference: its columns are NaN */
    } else if (ws_plan_find_axes(m, p_ctrl, &axes, &why) && o.controller != WS_CONTROL_NONE &&
               ws_posture_plan_supports(m, NULL)) {
        planp = NULL;
        posture = 1;
        code = posture_setup(&o, m, p_ctrl, p_plant, x0, &pplan, &pctl);
        if (code != EXIT_OK)
            goto done;
    } else if (ws_plan_find_axes(m, p_ctrl, &axes, &why)) {
        if (o.controller != WS_CONTROL_NONE) {
            fprintf(stderr, "wheelsim: --model %s: Campion class (%d,%d): the planner cannot plan "
                    "for this model: %s; simulate it with --controller none --torque\n",
                    m->name, m->mobility_degree, m->steer_degree, why);
            code = EXIT_INPUT;
            goto done;
        }
        planp = NULL;   /* no reference: its columns are NaN */
    } else if (o.controller != WS_CONTROL_NONE &&
               (code = rate_check(&o, m, fmax(o.gains.kv[0], o.gains.kv[1]), o.gains.ksigma)) != EXIT_OK) {
        goto done;
    }
    /* The flat plan's cubic needs a size; the posture plan turns in place. */
    if (planp && !posture && !(o.path_gain > 0.0)) {
        fprintf(stderr, "wheelsim: --from and --to are at the same position: give --path-gain to "
                "set the size of the manoeuvre\n");
        code = EXIT_INPUT;
        goto done;
    }
    status = planp && !posture ? ws_plan_init(&plan, m, p_ctrl, o.from, o.to, o.tf, o.path_gain) : 0;
    if (status == GSL_ESING) {
        fprintf(stderr, "wheelsim: --from %g,%g,%g --to %g,%g,%g --path-gain %g: the planned "
                "path has a cusp, where its heading is undefined; change the poses or the gain\n",
                o.from[0], o.from[1], o.from[2], o.to[0], o.to[1], o.to[2], o.path_gain);
        code = EXIT_INPUT;
        goto done;
    }
    if ((status == GSL_ERANGE || status == GSL_EDOM) && plan.why[0]) {
        fprintf(stderr, "wheelsim: --from %g,%g,%g --to %g,%g,%g --path-gain %g: the planned "
                "path cannot be steered: %s; change the poses or the gain\n",
                o.from[0], o.from[1], o.from[2], o.to[0], o.to[1], o.to[2], o.path_gain, plan.why);
        code = EXIT_INPUT;
        goto done;
    }
    if (status) {
        fprintf(stderr, "wheelsim: --from, --to, --tf, --path-gain: the planner refused them\n");
        code = EXIT_INPUT;
        goto done;
    }
    if (planp && plan.ax.steered) {
        const int j = ws_control_passive_steering(m);
        if (j >= 0 && o.controller != WS_CONTROL_NONE) {
            fprintf(stderr, "wheelsim: --controller %s: model %s's steering coordinate %s is "
                    "passive (driven = false in %s): the controller must steer it; simulate it "
                    "with --controller none --torque\n", o.controller_name, m->name,
                    m->q_names[m->steer_q[j]], m->source);
            code = EXIT_INPUT;
            goto done;
        }
        if (!o.init) {
            /* The initial steering is the plan's, unless --init gave one. */
            ws_ref r0;
            ws_plan_eval(&plan, 0.0, &r0);
            ws_plan_model_steer(&plan, m, &r0, x0);
        }
    }
    if (!posture && ws_control_init(&ctl, o.controller, m, p_ctrl, planp, &o.gains, torque)) {
        fprintf(stderr, "wheelsim: --controller %s: cannot be set up for model %s\n",
                o.controller_name, m->name);
        code = EXIT_INPUT;
        goto done;
    }
    status = o.inputs ? ws_replay_law(&law, &replay)
           : posture ? ws_posture_control_law(&law, &pctl, &pplan, p_plant)
           : ws_control_law(&law, &ctl, planp, p_plant, &o.gains);
    if (status) {
        fprintf(stderr, "wheelsim: out of memory\n");
        code = EXIT_INTEGRATION;
        goto done;
    }
    r.law = &law;

    /* Before --out is opened, so that a refused run truncates nothing. */
    if (o.mu > 0 && !(m->contact_forces && m->normal_loads)) {
        fprintf(stderr, "wheelsim: --mu: model %s has no contact forces or normal loads (see its report)\n", m->name);
        code = EXIT_INPUT;
        goto done;
    }
    if (o.footprint) {
        status = ws_footprint_init(&r.fp, m, p_plant);
        if (status) {
            fprintf(stderr, "wheelsim: --footprint %s: %s\n", o.footprint, status == GSL_ENOMEM ?
                    "out of memory" : "the model gives no wheel geometry to draw");
            code = status == GSL_ENOMEM ? EXIT_INTEGRATION : EXIT_INPUT;
            goto done;
        }
        if (!writable(o.footprint)) {
            fprintf(stderr, "wheelsim: --footprint %s: cannot open: %s\n", o.footprint, strerror(errno));
            code = EXIT_INPUT;
            goto done;
        }
    }
    if (o.linearize && !(o.linearize_t >= 0.0 && o.linearize_t <= duration)) {
        fprintf(stderr, "wheelsim: --linearize %s: outside the run, which spans [0, %g] s\n",
                o.linearize_arg, duration);
        code = EXIT_INPUT;
        goto done;
    }
    if (o.linearize_out && !writable(o.linearize_out)) {
        fprintf(stderr, "wheelsim: --linearize-out %s: cannot open: %s\n", o.linearize_out, strerror(errno));
        code = EXIT_INPUT;
        goto done;
    }
    out_name = o.out ? o.out : "stdout";
    r.out = o.out ? ws_row_file_open(&out_file, o.out) : stdout;
    if (!r.out) {
        fprintf(stderr, "wheelsim: --out %s: cannot open: %s\n", o.out, strerror(errno));
        code = EXIT_INPUT;
        goto done;
    }
    r.slip = m->contact_forces && m->normal_loads;
    if (o.npy ? ws_npy_header(r.out, &npy, m, r.slip) : ws_csv_header(r.out, m, r.slip)) {
        fprintf(stderr, "wheelsim: --out %s: cannot write: %s\n", out_name,
                strerror(errno ? errno : EIO));
        code = EXIT_INPUT;
        goto done;
    }
    if (o.npy) {
        r.npy = &npy;
    } else {
        ws_csv_rows_start(&csv, r.out);
        r.csv = &csv;
    }
    if (o.footprint && (!(r.fp_out = fopen(o.footprint, "w")) || ws_footprint_header(r.fp_out, &r.fp))) {
        fprintf(stderr, "wheelsim: --footprint %s: cannot write: %s\n", o.footprint,
                strerror(errno ? errno : EIO));
        code = EXIT_INPUT;
        goto done;
    }
    if (o.linearize_out) {
        r.lin_out = fopen(o.linearize_out, "w");
        if (!r.lin_out || ws_csv_linear_header(r.lin_out, m)) {
            fprintf(stderr, "wheelsim: --linearize-out %s: cannot %s: %s\n", o.linearize_out,
                    r.lin_out ? "write" : "open", strerror(errno ? errno : EIO));
            code = EXIT_INPUT;
            goto done;
        }
    }
    cfg.model = m;
    /* Without a mismatch, the controller's very array: the torque law then
     * sees by the pointer alone, at every evaluation, that it may use the
     * plant's dynamics (ws_dynamics_at). */
    cfg.p_plant = memcmp(p_plant, p_ctrl, sizeof(double) * (size_t)m->nparam) ? p_plant : p_ctrl;
    r.p_plant = p_plant;
    cfg.torque = law.torque;
    cfg.torque_ctx = law.ctx;
    cfg.next_break = law.next_break;
    cfg.hold_between_breaks = law.hold_between_breaks;
    cfg.stepper = o.stepper;
    cfg.rtol = o.rtol;
    cfg.atol = o.atol;
    cfg.duration = duration;
    cfg.dt_out = o.dt_out;
    cfg.exact_output = o.exact_output;
    cfg.control_rate = o.control_rate;
    cfg.max_steps = o.max_steps;
    cfg.x0 = x0;
    cfg.torque_limit = o.torque_limit ? limit : NULL;
    cfg.saturated_time = r.saturated;
    cfg.row = on_row;
    cfg.step = on_step;
    cfg.probe = o.linearize ? on_probe : NULL;
    cfg.probe_time = o.linearize_t;
    cfg.row_ctx = &r;

    t0 = now();
    status = ws_sim_run(&cfg, &st);
    wall = now() - t0;

    if (r.write_errno) {
        fprintf(stderr, "wheelsim: %s %s: cannot write the row at t = %.17g s: %s\n", r.write_what,
                strcmp(r.write_what, "--out") == 0 ? out_name : o.footprint, st.t,
                strerror(r.write_errno));
        code = EXIT_INPUT;
        goto done;
    }
    if (r.lin_errno) {
        fprintf(stderr, "wheelsim: --linearize-out %s: cannot write the row at t = %.17g s: %s\n",
                o.linearize_out, st.t, strerror(r.lin_errno));
        code = EXIT_INPUT;
        goto done;
    }
    if (r.lin_status) {
        fprintf(stderr, "wheelsim: %s: no linearization at t = %.17g s: the feedforward torque "
                "or the Jacobian is not finite there; %lu rows kept in %s\n",
                o.linearize_out ? "--linearize-out" : "--linearize", r.lin_t, r.rows, out_name);
        code = EXIT_INTEGRATION;
        goto done;
    }
    if (status == GSL_EMAXITER) {
        fprintf(stderr, "wheelsim: integration failed at t = %.17g s: the step limit "
                "(--max-steps %lu) was reached; %lu rows kept in %s\n",
                st.t, o.max_steps, r.rows, out_name);
        code = EXIT_INTEGRATION;
    } else if (status) {
        fprintf(stderr, "wheelsim: integration failed at t = %.17g s: %s; %lu rows kept in %s\n",
                st.t, st.what, r.rows, out_name);
        code = EXIT_INTEGRATION;
    }
    summary(&o, &r, &st, out_name, wall);
    if (o.linearize && r.probed) {
        print_linearization(stdout, &r, &r.probe_lin);
        if (fflush(stdout) == EOF || ferror(stdout)) {
            fprintf(stderr, "wheelsim: --linearize %s: cannot write to standard output: %s\n",
                    o.linearize_arg, strerror(errno ? errno : EIO));
            code = EXIT_INPUT;
            goto done;
        }
    } else if (o.linearize && code == EXIT_INTEGRATION) {
        fprintf(stderr, "wheelsim: --linearize %s: the run failed before it reached that time\n",
                o.linearize_arg);
    }
    if (code == EXIT_OK && o.mu > 0 && r.slip && r.mu_wheel >= 0 && !(r.mu_req <= o.mu)) {
        fprintf(stderr, "wheelsim: --mu %g: the run needs mu_req %.4g at wheel %s, t = %.4g s; "
                "%lu rows kept in %s\n", o.mu, r.mu_req, ws_wheel_name(m, r.mu_wheel), r.mu_t, r.rows, out_name);
        code = EXIT_SLIP;
    }
    if (code == EXIT_OK && (planp || posture) && o.controller != WS_CONTROL_NONE && r.rows > 0) {
        const double pos = hypot(r.pose[0] - o.to[0], r.pose[1] - o.to[1]);
        const double head = fabs(ws_wrap_angle(r.pose[2] - o.to[2]));
        if (!(pos <= o.goal_tol[0] && head <= o.goal_tol[1])) {
            char why_missed[256];
            miss_reason(&o, &r, why_missed, sizeof why_missed);
            fprintf(stderr, "wheelsim: missed the goal by %.3e m and %.3e rad (--goal-tol %g,%g): "
                    "%s\n", pos, head, o.goal_tol[0], o.goal_tol[1], why_missed);
            code = EXIT_MISSED;
        }
    }

done:
    /* Also after a failed run: the rows kept, and for npy the shape that
     * counts them. A row that could not be written has had its message
     * already. */
    if (r.csv && ws_csv_finish(r.csv) && !(r.write_errno && strcmp(r.write_what, "--out") == 0)) {
        fprintf(stderr, "wheelsim: --out %s: cannot write: %s\n", out_name, strerror(errno ? errno : EIO));
        if (code == EXIT_OK)
            code = EXIT_INPUT;
    }
    if (r.npy && ws_npy_finish(r.out, r.npy) && !(r.write_errno && strcmp(r.write_what, "--out") == 0)) {
        fprintf(stderr, "wheelsim: --out %s: cannot write the row count into the header: %s\n", out_name,
                strerror(errno ? errno : EIO));
        if (code == EXIT_OK)
            code = EXIT_INPUT;
    }
    if (r.out && r.out != stdout && ws_row_file_close(&out_file) == EOF && code == EXIT_OK) {
        fprintf(stderr, "wheelsim: --out %s: cannot close: %s\n", out_name, strerror(errno));
        code = EXIT_INPUT;
    }
    if (r.fp_out && fclose(r.fp_out) == EOF && code == EXIT_OK) {
        fprintf(stderr, "wheelsim: --footprint %s: cannot close: %s\n", o.footprint, strerror(errno));
        code = EXIT_INPUT;
    }
    ws_footprint_free(&r.fp);
    if (r.lin_out && fclose(r.lin_out) == EOF && code == EXIT_OK) {
        fprintf(stderr, "wheelsim: --linearize-out %s: cannot close: %s\n", o.linearize_out, strerror(errno));
        code = EXIT_INPUT;
    }
    ws_torque_law_free(&law);
    ws_replay_free(&replay);
    free(mem);
    return code;
}
