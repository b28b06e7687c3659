/* select.c: the run's torque law and start (see select.h). */
#include "select.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <gsl/gsl_errno.h>

#include "control_posture.h"
#include "message.h"
#include "plan.h"
#include "plan_posture.h"
#include "replay.h"
#include "slip.h"
#include "steer_limits.h"

/* Whether --control-rate holds the controller's fastest first-order loop:
 * the computed torque's velocity loop kv or, for a steered model, the
 * steering loop ksigma (the pose loop, at most v sqrt(k_y) ~ 8 rad/s, is
 * far slower). A zero-order hold multiplies such a loop's error by
 * 1 - k / rate every sample, which decays only for k / rate < 2. */
static int rate_check(const ws_select_request *rq, const ws_model *m, double kv, double ksigma,
                      char *err, size_t errlen)
{
    const int steer = m->nsteer > 0 && ksigma > kv;
    const double k = steer ? ksigma : kv;
    const char *option = steer ? "--ksigma" : "--kv";
    if (rq->control_rate == 0.0 || k < 2.0 * rq->control_rate)
        return 0;
    return ws_message(err, errlen, "--control-rate %s: the sampled control cannot hold the gains at "
            "that rate: with a zero-order hold a loop of gain k multiplies its error by 1 - k/rate "
            "every sample and grows unless k/rate < 2, so %s %g /s needs more than %g Hz (raise "
            "--control-rate or lower %s)", rq->rate_arg, option, k, k / 2.0, option);
}

/* A law's constructor status, as the message it needs. */
static int made(int status, char *err, size_t errlen)
{
    return status ? ws_message(err, errlen, "out of memory") : 0;
}

static int not_set_up(const ws_select_request *rq, const ws_model *m, char *err, size_t errlen)
{
    return ws_message(err, errlen, "--controller %s: cannot be set up for model %s",
                      rq->controller_name, m->name);
}

/* --inputs: the logged history, the run's duration from it, and its start:
 * --init, else the history's first row where it holds the state, else at
 * rest at --from. */
static int replay_law(const ws_select_request *rq, const ws_model *m, const double p_ctrl[],
                      const double p_plant[], double x0[], ws_selection *sel, char *err, size_t errlen)
{
    char why[512];
    ws_replay r;
    FILE *f = fopen(rq->inputs, "r");
    int status;
    if (!f)
        return ws_message(err, errlen, "--inputs %s: cannot open: %s", rq->inputs, strerror(errno));
    status = ws_replay_load(&r, m, f, rq->hold, why, sizeof why);
    fclose(f);
    if (status)
        return ws_message(err, errlen, "--inputs %s: %.400s", rq->inputs, why);
    sel->start = rq->init ? "--init" : r.has_state ? "the first row of --inputs" : "at rest at --from";
    if (ws_start_state(m, p_ctrl, p_plant, rq->init ? rq->init : r.has_state ? r.x0 : NULL,
                       rq->init ? "--init" : "--inputs, line 2", rq->from, rq->setting, rq->nsettings,
                       x0, err, errlen)) {
        ws_replay_free(&r);
        return -1;
    }
    sel->duration = rq->duration_given ? rq->duration : ws_replay_end(&r);
    if (!(sel->duration > 0.0) || sel->duration / rq->dt_out > WS_MAX_EVENTS) {
        ws_replay_free(&r);
        return ws_message(err, errlen, "--inputs %s: the history ends at t = %g s: give --duration "
                          "(and a --dt-out that makes at most 1e9 rows)", rq->inputs, sel->duration);
    }
    status = ws_replay_law(&sel->law, &r);
    if (status)
        ws_replay_free(&r);
    return made(status, err, errlen);
}

/* A plan, or a start (start = 1), beyond the model's steering limits
 * (steer_limits.h): a start that --init gave is its fault; the flat plan's
 * steering also follows --path-gain, the posture plan's the poses alone. */
static int limited(const ws_select_request *rq, int start, int flat, const char *why, char *err,
                   size_t errlen)
{
    const double *a = rq->from, *b = rq->to;
    if (start && rq->init)
        return ws_message(err, errlen, "--init: %.400s", why);
    return ws_message(err, errlen, "--from %g,%g,%g --to %g,%g,%g: %.400s; change the poses%s",
                      a[0], a[1], a[2], b[0], b[1], b[2], why, flat ? " or --path-gain" : "");
}

/* Why the flat planner refused the poses, from ws_plan_init's status. */
static int plan_refused(const ws_select_request *rq, const ws_plan *plan, int status,
                        char *err, size_t errlen)
{
    const double *a = rq->from, *b = rq->to;
    if (status == GSL_ESING)
        return ws_message(err, errlen, "--from %g,%g,%g --to %g,%g,%g --path-gain %g: the planned "
                "path has a cusp, where its heading is undefined; change the poses or the gain",
                a[0], a[1], a[2], b[0], b[1], b[2], rq->path_gain);
    if ((status == GSL_ERANGE || status == GSL_EDOM) && plan->why[0])
        return ws_message(err, errlen, "--from %g,%g,%g --to %g,%g,%g --path-gain %g: the planned "
                "path cannot be steered: %.300s; change the poses or the gain",
                a[0], a[1], a[2], b[0], b[1], b[2], rq->path_gain, plan->why);
    return ws_message(err, errlen, "--from, --to, --tf, --path-gain: the planner refused them");
}

/* Steering coordinate j has no input: no controller can steer it. */
static int passive_refused(const ws_select_request *rq, const ws_model *m, int j, char *err, size_t errlen)
{
    return ws_message(err, errlen, "--controller %s: model %s's steering coordinate %s is passive "
                      "(driven = false in %s): the controller must steer it; simulate it with "
                      "--controller none --torque", rq->controller_name, m->name,
                      m->q_names[m->steer_q[j]], m->source);
}

/* The flat plan and its controller, for a model the flat planner supports;
 * under --controller none the plan still gives the reference. */
static int flat_law(const ws_select_request *rq, const ws_model *m, const double p_ctrl[],
                    const double p_plant[], double x0[], ws_selection *sel, char *err, size_t errlen)
{
    char why[200];
    ws_plan plan;
    ws_control c;
    int status;
    if (rq->controller != WS_CONTROL_NONE &&
        rate_check(rq, m, fmax(rq->gains.kv[0], rq->gains.kv[1]), rq->gains.ksigma, err, errlen))
        return -1;
    /* The cubic needs a size; the posture plan turns in place. */
    if (!(rq->path_gain > 0.0))
        return ws_message(err, errlen, "--from and --to are at the same position: give --path-gain "
                          "to set the size of the manoeuvre");
    status = ws_plan_init_ends(&plan, m, p_ctrl, rq->from, rq->to, rq->tf, rq->path_gain,
                               rq->straight_ends);
    if (status)
        return plan_refused(rq, &plan, status, err, errlen);
    if (ws_limits_flat(m, &plan, why, sizeof why))
        return limited(rq, 0, 1, why, err, errlen);
    if (plan.ax.steered) {
        const int j = ws_control_passive_steering(m);
        if (j >= 0 && rq->controller != WS_CONTROL_NONE)
            return passive_refused(rq, m, j, err, errlen);
        if (!rq->init) {
            ws_ref r0;
            ws_plan_eval(&plan, 0.0, &r0);
            ws_plan_model_steer(&plan, m, &r0, x0);
        }
    }
    if (ws_limits_start(m, x0, why, sizeof why))
        return limited(rq, 1, 1, why, err, errlen);
    if (ws_control_init(&c, rq->controller, m, p_ctrl, &plan, &rq->gains, rq->torque))
        return not_set_up(rq, m, err, errlen);
    sel->planned = rq->controller != WS_CONTROL_NONE;
    return made(ws_control_law(&sel->law, &c, &plan, p_plant, &rq->gains), err, errlen);
}

/* --controller none on a model no planner serves: constant torques, no
 * reference. */
static int constant_law(const ws_select_request *rq, const ws_model *m, const double p_ctrl[],
                        ws_selection *sel, char *err, size_t errlen)
{
    ws_control c;
    if (ws_control_init(&c, WS_CONTROL_NONE, m, p_ctrl, NULL, &rq->gains, rq->torque))
        return not_set_up(rq, m, err, errlen);
    return made(ws_control_law(&sel->law, &c, NULL, NULL, &rq->gains), err, errlen);
}

/* The posture plan from --from to --to, refused through a steering
 * singularity; the run's steering (and castors, trailing) start along its
 * first motion unless --init gave the state. */
static int posture_plan(const ws_select_request *rq, const ws_model *m, const double p_ctrl[],
                        const double p_plant[], double x0[], ws_posture_plan *pl,
                        char *err, size_t errlen)
{
    double sigma0[WS_POSTURE_MAX_NU], where = 0.0, w[3], beta[WS_POSTURE_MAX_Q];
    const double *a = rq->from, *b = rq->to;
    const char *why = "";
    ws_posture_ref ref;
    int k, status;
    for (k = 0; k < m->nsteer; k++)
        sigma0[k] = x0[m->steer_q[k]];
    status = ws_posture_plan_init(pl, m, p_ctrl, rq->from, rq->to, rq->tf, sigma0, &why, &where);
    if (status == GSL_ESING)
        return ws_message(err, errlen, "--from %g,%g,%g --to %g,%g,%g: the plan passes through a "
                "steering singularity at t = %.4g s: %.300s%s%s%s", a[0], a[1], a[2], b[0], b[1], b[2],
                where, why, pl->singular_wheel >= 0 ? " (wheel " : "",
                pl->singular_wheel >= 0 ? ws_wheel_name(m, pl->singular_wheel) : "",
                pl->singular_wheel >= 0 ? ")" : "");
    if (status)
        return ws_message(err, errlen, "--from, --to, --tf: the posture planner refused them");
    if (rq->init)
        return 0;
    if (ws_posture_plan_eval(pl, 0.0, &ref))
        return ws_message(err, errlen, "--from %g,%g,%g: no steering for the plan's start",
                          a[0], a[1], a[2]);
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
    return 0;
}

/* The posture plan and its controller for a class (3,0), (2,1) or (1,2)
 * model, refused when the inputs do not reach every velocity. */
static int posture_law(const ws_select_request *rq, const ws_model *m, const double p_ctrl[],
                       const double p_plant[], double x0[], ws_selection *sel, char *err, size_t errlen)
{
    const int dm = m->nnu - m->nsteer;
    ws_posture_plan pl;
    ws_posture_control c;
    ws_posture_gains g;
    int miss;
    char why[200];
    if (posture_plan(rq, m, p_ctrl, p_plant, x0, &pl, err, errlen))
        return -1;
    if (ws_limits_posture(m, &pl, why, sizeof why))
        return limited(rq, 0, 0, why, err, errlen);
    if (ws_limits_start(m, x0, why, sizeof why))
        return limited(rq, 1, 0, why, err, errlen);
    miss = ws_posture_unreached(m, p_ctrl, x0);
    if (miss < -1)
        return ws_message(err, errlen, "--model %s: the input map E is not finite at the start", m->name);
    if (miss >= 0)
        return ws_message(err, errlen, "--model %s: Campion class (%d,%d): the controller needs "
                "every velocity driven, but no input reaches %s%s (E has rank below %d at the "
                "start); simulate it with --controller none --torque", m->name, m->mobility_degree,
                m->steer_degree, miss < dm ? "the velocity " : "the steering coordinate ",
                miss < dm ? m->nu_names[miss] : m->q_names[m->steer_q[miss - dm]], m->nnu);
    ws_posture_gains_default(&g, rq->gains.kv[0]);
    if (rq->ksigma_set)
        g.ksigma = rq->gains.ksigma;
    if (rate_check(rq, m, g.kv, g.ksigma, err, errlen))
        return -1;
    if (ws_posture_control_init(&c, rq->controller, m, p_ctrl, &pl, &g))
        return not_set_up(rq, m, err, errlen);
    sel->planned = 1;
    return made(ws_posture_control_law(&sel->law, &c, &pl, p_plant), err, errlen);
}

int ws_select(const ws_model *m, const ws_select_request *rq, double p_ctrl[], double p_plant[],
              double x0[], ws_selection *sel, char *err, size_t errlen)
{
    static const ws_selection none = { { 0 }, 0.0, 0, NULL };
    const char *why = "";
    ws_plan_axes axes;
    *sel = none;
    sel->duration = rq->duration;
    if (ws_start_params(m, rq->setting, rq->nsettings, p_ctrl, p_plant, err, errlen))
        return -1;
    if (rq->inputs)
        return replay_law(rq, m, p_ctrl, p_plant, x0, sel, err, errlen);
    sel->start = rq->init ? "--init" : "at rest at --from";
    if (ws_start_state(m, p_ctrl, p_plant, rq->init, "--init", rq->from, rq->setting, rq->nsettings, x0,
                       err, errlen))
        return -1;
    if (ws_plan_find_axes(m, p_ctrl, &axes, &why) == 0)
        return flat_law(rq, m, p_ctrl, p_plant, x0, sel, err, errlen);
    if (rq->straight_ends)
        return ws_message(err, errlen, "--straight-ends: model %s (class (%d,%d)) has no flat plan: "
                          "only the flat planner's classes (2,0) and (1,1) plan straight ends",
                          m->name, m->mobility_degree, m->steer_degree);
    if (rq->controller == WS_CONTROL_NONE)
        return constant_law(rq, m, p_ctrl, sel, err, errlen);
    if (ws_posture_plan_supports(m, NULL))
        return posture_law(rq, m, p_ctrl, p_plant, x0, sel, err, errlen);
    /* Named before the planner's reason: a passive steering coordinate is
     * also one input short of the velocities. */
    if (ws_control_passive_steering(m) >= 0)
        return passive_refused(rq, m, ws_control_passive_steering(m), err, errlen);
    return ws_message(err, errlen, "--model %s: Campion class (%d,%d): the planner cannot plan for "
                      "this model: %.300s; simulate it with --controller none --torque",
                      m->name, m->mobility_degree, m->steer_degree, why);
}
