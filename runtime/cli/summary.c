/* summary.c: the end of a run (see summary.h). */
#include "summary.h"

#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <gsl/gsl_errno.h>

#include "linearize.h"
#include "message.h"
#include "slip.h"

static void figures(const ws_options *o, const ws_selection *sel, const ws_report *r,
                    const ws_sim_stats *st, double wall)
{
    const ws_model *m = r->m;
    const double residual = fabs(r->energy - r->energy0 - r->work);
    const double scale = r->peak_energy;
    int j;

    ws_error("%s, controller %s, %s (rtol %g, atol %g), %lu rows to %s",
            m->name, o->run.controller_name, o->stepper_name, o->rtol, o->atol, r->rows, r->out_name);
    if (r->rows == 0)
        return;
    fprintf(stderr, "  final pose:       x %.10f m, y %.10f m, theta %.10f rad at t = %g s\n",
            r->pose[0], r->pose[1], r->pose[2], r->t);
    fprintf(stderr, "  start:            %s\n", sel->start ? sel->start : "at rest at --from");
    /* An open-loop run never had a goal. */
    if (sel->planned)
        fprintf(stderr, "  error to goal:    position %.3e m, heading %.3e rad\n",
                hypot(r->pose[0] - o->run.to[0], r->pose[1] - o->run.to[1]),
                fabs(ws_wrap_angle(r->pose[2] - o->run.to[2])));
    fprintf(stderr, "  peak wheel speed:");
    for (j = 0; j < m->ntau; j++)
        fprintf(stderr, " |d%s| %.6g rad/s%s", m->q_names[m->driven_q[j]], r->peak_speed[j],
                j + 1 < m->ntau ? "," : "\n");
    fprintf(stderr, "  peak torque:     ");
    for (j = 0; j < m->ntau; j++)
        fprintf(stderr, " |%s| %.6g %s%s", m->tau_names[j], r->peak_tau[j], m->tau_units ? m->tau_units[j] : "N m",
                j + 1 < m->ntau ? "," : "\n");
    if (o->torque_limit || o->voltage_limit) {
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

/* --linearize: A and B, labelled, with x* and tau*. */
static void print_linearization(FILE *f, const ws_report *r, const ws_linear *l)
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

/* Why a planned run ended off its goal, most specific cause first, in buf. */
static void miss_reason(const ws_options *o, const ws_report *r, char *buf, size_t n)
{
    const ws_model *m = r->m;
    int j, worst = -1;
    for (j = 0; j < m->ntau; j++)
        if (r->saturated[j] > 0.0 && (worst < 0 || r->saturated[j] > r->saturated[worst]))
            worst = j;
    if (r->t < o->run.tf)
        snprintf(buf, n, "the run ends at t = %g s, before the plan does (--tf %g)", r->t, o->run.tf);
    else if (worst >= 0)
        snprintf(buf, n, "input %s was saturated at %s for %.4g s, so the controller could not follow the plan",
                 m->tau_names[worst],
                 o->voltage_limit && m->tau_units && strcmp(m->tau_units[worst], "V") == 0 ? "--voltage-limit" : "--torque-limit",
                 r->saturated[worst]);
    else if (o->run.controller == WS_CONTROL_FEEDFORWARD)
        snprintf(buf, n, "feedforward has no pose feedback, so the plant's deviation from the "
                 "controller's model is never corrected (use --controller track)");
    else
        snprintf(buf, n, "the tracking error had not decayed by the end: the plant differs "
                 "from the controller's model (--plant-param) or the gains are too low");
}

/* Why the run stopped early, if it did: a write, a linearization or the
 * integration failed; the message in res->reason. */
static int failure(const ws_report *r, const ws_options *o, int status, const ws_sim_stats *st,
                   ws_run_result *res)
{
    char *msg = res->reason;
    const size_t n = sizeof res->reason;
    const int sig = ws_report_signal();
    if (sig) {
        ws_message(msg, n, "stopped by %s at t = %.17g s; %lu rows kept in %s",
                   sig == SIGINT ? "SIGINT" : "SIGTERM", st->t, r->rows, r->out_name);
        return EXIT_SIGNAL + sig;
    }
    /* A failed write has its message where its file is closed. */
    if (r->write_errno || r->lin_errno)
        return EXIT_INPUT;
    if (r->lin_status) {
        ws_message(msg, n, "%s: no linearization at t = %.17g s: the feedforward torque "
                   "or the Jacobian is not finite there; %lu rows kept in %s",
                   o->linearize_out ? "--linearize-out" : "--linearize", r->lin_t, r->rows, r->out_name);
        return EXIT_INTEGRATION;
    }
    if (status == GSL_EMAXITER) {
        ws_message(msg, n, "integration failed at t = %.17g s: the step limit "
                   "(--max-steps %lu) was reached; %lu rows kept in %s",
                   st->t, o->max_steps, r->rows, r->out_name);
        return EXIT_INTEGRATION;
    }
    if (status) {
        ws_message(msg, n, "integration failed at t = %.17g s: %s; %lu rows kept in %s",
                   st->t, st->what, r->rows, r->out_name);
        return EXIT_INTEGRATION;
    }
    return EXIT_OK;
}

/* A whole run that needed more friction than --mu, or missed the goal: its
 * status, and the message in res->reason. */
static int verdict(const ws_report *r, const ws_options *o, const ws_selection *sel, ws_run_result *res)
{
    char why[256];
    res->status = sel->planned ? WS_RUN_REACHED : WS_RUN_DONE;
    if (o->mu > 0 && r->slip && r->mu_wheel >= 0 && !(r->mu_req <= o->mu)) {
        ws_message(res->reason, sizeof res->reason, "--mu %g: the run needs mu_req %.4g at wheel %s, "
                   "t = %.4g s; %lu rows kept in %s", o->mu, r->mu_req, ws_wheel_name(r->m, r->mu_wheel),
                   r->mu_t, r->rows, r->out_name);
        res->status = WS_RUN_REFUSED;
        return EXIT_SLIP;
    }
    if (!sel->planned || r->rows == 0 || (res->pos_err <= o->goal_tol[0] && res->head_err <= o->goal_tol[1]))
        return EXIT_OK;
    miss_reason(o, r, why, sizeof why);
    ws_message(res->reason, sizeof res->reason, "missed the goal by %.3e m and %.3e rad (--goal-tol %g,%g): %s",
               res->pos_err, res->head_err, o->goal_tol[0], o->goal_tol[1], why);
    res->status = WS_RUN_MISSED;
    return EXIT_MISSED;
}

/* The run's figures into res. */
static void result_figures(ws_run_result *res, const ws_report *r, const ws_options *o,
                           const ws_sim_stats *st, double wall)
{
    const ws_model *m = r->m;
    res->rows = r->rows;
    res->t = r->t;
    memcpy(res->pose, r->pose, sizeof res->pose);
    res->pos_err = hypot(r->pose[0] - o->run.to[0], r->pose[1] - o->run.to[1]);
    res->head_err = fabs(ws_wrap_angle(r->pose[2] - o->run.to[2]));
    memcpy(res->peak_tau, r->peak_tau, sizeof(double) * (size_t)m->ntau);
    memcpy(res->peak_speed, r->peak_speed, sizeof(double) * (size_t)m->ntau);
    res->mu_wheel = r->slip ? r->mu_wheel : -1;
    res->mu_req = r->mu_req;
    res->mu_t = r->mu_t;
    res->energy_residual = fabs(r->energy - r->energy0 - r->work);
    res->rhs_evals = st->rhs_evals;
    res->steps = st->steps;
    res->wall = wall;
}

/* The code, with res's status for it and its message printed unless the run
 * is a table's row. */
static int tell(const ws_options *o, ws_run_result *res, int code)
{
    /* EXIT_INPUT here is an output file that failed, not the run's input. */
    if (code == EXIT_INPUT || code == EXIT_INTEGRATION || code > EXIT_SIGNAL)
        res->status = WS_RUN_FAILED;
    res->code = code;
    if (*res->reason && !o->table_row)
        fprintf(stderr, "wheelsim: %s\n", res->reason);
    return code;
}

int ws_summary(const ws_report *r, const ws_options *o, const ws_selection *sel, int status,
               const ws_sim_stats *st, double wall, ws_run_result *res)
{
    int code = failure(r, o, status, st, res);
    result_figures(res, r, o, st, wall);
    /* A failed write or linearization ends the report there; a failed
     * integration still has its summary. */
    if (code == EXIT_INPUT || code > EXIT_SIGNAL || (code == EXIT_INTEGRATION && r->lin_status))
        return tell(o, res, code);
    if (*res->reason && !o->table_row)
        fprintf(stderr, "wheelsim: %s\n", res->reason);
    if (!o->table_row)
        figures(o, sel, r, st, wall);
    if (o->linearize && r->probed) {
        print_linearization(stdout, r, &r->probe_lin);
        if (fflush(stdout) == EOF || ferror(stdout)) {
            ws_error("--linearize %s: cannot write to standard output: %s",
                    o->linearize_arg, strerror(errno ? errno : EIO));
            return tell(o, res, EXIT_INPUT);
        }
    } else if (o->linearize && code == EXIT_INTEGRATION) {
        ws_error("--linearize %s: the run failed before it reached that time",
                o->linearize_arg);
    }
    if (code != EXIT_OK) {
        res->status = WS_RUN_FAILED;
        res->code = code;
        return code;   /* its message is out */
    }
    *res->reason = '\0';
    return tell(o, res, verdict(r, o, sel, res));
}
