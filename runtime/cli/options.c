/* options.c: parse and validate wheelsim's command line (see options.h). */
#include "options.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "message.h"
#include "numbers.h"
#include "option_table.h"
#include "sim.h"

/* ---- --help ----------------------------------------------------------- */

static const char usage_head[] =
    "usage: wheelsim [options]\n"
    "Simulates a wheeled robot model under a torque law; CSV on stdout (or --out),\n"
    "a summary on stderr. Without options: the HILARE paper's run.\n"
    "\n";

static const char usage_tail[] =
    "\n"
    "Exit status: 0 success; 1 the integration failed (rows so far are kept);\n"
    "2 bad input, including an output file that cannot be written; 3 a planned run\n"
    "(track, feedforward) ended outside --goal-tol, with the reason. --table: 0 when\n"
    "every row reached its goal or ran to its end, else 2 if a row was bad, else 1\n"
    "if one failed, else 3.\n";

/* Appends s[0..k) to buf[n], as snprintf would: what does not fit is
 * counted in *len but left out. */
static void append(char *buf, size_t n, size_t *len, const char *s, size_t k)
{
    if (n > 0 && *len < n - 1) {
        const size_t fit = k < n - 1 - *len ? k : n - 1 - *len;
        memcpy(buf + *len, s, fit);
        buf[*len + fit] = '\0';
    }
    *len += k;
}

/* --stepper's help from the steppers' table: the explicit ones, the default
 * first, then the implicit ones, which need the model's rhs_jacobian. */
static const char *stepper_help(char *buf, size_t n)
{
    const char *name;
    size_t i, len = 0, nimplicit = 0, seen = 0;
    int implicit;
    for (i = 0; ws_sim_stepper_name(i, &implicit); i++)
        nimplicit += implicit != 0;
    for (i = 0; (name = ws_sim_stepper_name(i, &implicit)) != NULL; i++) {
        const char *sep = i == 0 ? "" : !implicit ? ", " : seen == 0 ? ", or the implicit\n"
                          : seen + 1 < nimplicit ? ", " : " and ";
        len += (size_t)snprintf(buf + (len < n ? len : n), len < n ? n - len : 0, "%s%s%s", sep, name,
                                i == 0 ? " (default)" : "");
        seen += implicit != 0;
    }
    if (nimplicit > 0)
        snprintf(buf + (len < n ? len : n), len < n ? n - len : 0, " (with the model's rhs_jacobian)");
    return buf;
}

size_t ws_options_usage(char *buf, size_t n)
{
    char steppers[256];
    char synopsis[96] = "", lead[128];
    size_t len = 0, k;
    if (n > 0)
        buf[0] = '\0';
    append(buf, n, &len, usage_head, strlen(usage_head));
    for (k = 0; k < ws_option_count; k++) {
        const ws_option *o = &ws_option_table[k];
        const char *line = o->help && !strcmp(o->help, WS_STEPPER_HELP)
                               ? stepper_help(steppers, sizeof steppers) : o->help;
        const size_t used = strlen(synopsis);
        snprintf(synopsis + used, sizeof synopsis - used, "%s%s%s%s%s%s", used ? " " : "",
                 o->alias ? o->alias : "", o->alias ? ", " : "", o->name, o->value ? " " : "",
                 o->value ? o->value : "");
        if (!line)
            continue;
        /* The text starts in column 25, or in 29 after a long synopsis; its
         * further lines in 25. */
        if (strlen(synopsis) <= 22)
            snprintf(lead, sizeof lead, "  %-22s ", synopsis);
        else
            snprintf(lead, sizeof lead, "  %-25s  ", synopsis);
        for (;;) {
            const char *nl = strchr(line, '\n');
            append(buf, n, &len, lead, strlen(lead));
            append(buf, n, &len, line, nl ? (size_t)(nl - line) + 1 : strlen(line));
            if (!nl)
                break;
            line = nl + 1;
            snprintf(lead, sizeof lead, "%25s", "");
        }
        append(buf, n, &len, "\n", 1);
        synopsis[0] = '\0';
    }
    append(buf, n, &len, usage_tail, strlen(usage_tail));
    return len;
}

/* ---- the command line ------------------------------------------------- */

static void defaults(ws_options *o)
{
    memset(o, 0, sizeof *o);
    o->model = "hilare";
    o->run.controller = WS_CONTROL_TRACK;
    o->run.controller_name = "track";
    /* The paper's scenario (sec. 4): (0, 0, 0) to (1.5 m, -0.4 m, 0) in 4 s. */
    o->run.to[0] = 1.5;
    o->run.to[1] = -0.4;
    o->run.tf = 4.0;
    /* A goal is reached when the robot stands within 1 mm and 1 mrad of it:
     * finer than any wheel odometry resolves, and 1000 times what the exact
     * model's tracking leaves (about 1e-15 m on the paper run). */
    o->goal_tol[0] = 1e-3;
    o->goal_tol[1] = 1e-3;
    o->run.duration = -1.0;
    o->stepper_name = "rk8pd";
    o->stepper = ws_sim_stepper("rk8pd");
    /* Tolerances. Closed-loop runs hardly depend on them: the tracking
     * feedback contracts every integration error, and the paper run ends
     * within 1e-14 m of its goal even at rtol 1e-8. Open-loop runs
     * (--controller none) have no such help; each step's local error stays
     * in the state. rtol 1e-10 keeps those states, and so the energy
     * balance, near 1e-10 relative, two orders inside the 1e-8 the tests
     * demand, for 12 % more steps than rtol 1e-8 on the paper run (459
     * against 410). atol 1e-12 takes over where a state passes through 0
     * (omega, the wheel rates), capping its error at the same level. */
    o->rtol = 1e-10;
    o->atol = 1e-12;
    o->run.dt_out = 0.01;
    /* A runaway guard, not a budget: the paper run takes 459 steps, and
     * 10^6 steps (about 12 s for HILARE) bound the run an absurd tolerance
     * would otherwise drag on for hours. */
    o->max_steps = 1000000;
    /* A disk guard: 10^7 rows are more than a day at 100 Hz, and about 4 GB
     * of CSV for a three-wheel robot (400 bytes a row); the paper run has
     * 401. Anything longer is asked for with --max-rows. */
    o->max_rows = 10000000;
    o->dt_out_arg = "0.01";
    ws_gains_default(&o->run.gains);
}

void ws_options_retarget(ws_options *o)
{
    ws_select_request *rq = &o->run;
    if (!o->path_gain_given)
        rq->path_gain = hypot(rq->to[0] - rq->from[0], rq->to[1] - rq->from[1]);
}

/* What goes with --table, and what only with it. */
static int table_rules(const ws_options *o, char *err, size_t errlen)
{
    const char *const only[] = { o->results ? "--results" : NULL, o->rows_arg ? "--rows" : NULL,
                                 o->trajectories ? "--trajectories" : NULL };
    const char *const not[] = { o->out ? "--out" : NULL, o->footprint ? "--footprint" : NULL,
                                o->linearize ? "--linearize" : NULL,
                                o->linearize_out ? "--linearize-out" : NULL, o->npy ? "--format" : NULL };
    size_t k;
    for (k = 0; k < sizeof only / sizeof only[0]; k++)
        if (only[k] && !o->table)
            return ws_message(err, errlen, "%s: only used with --table", only[k]);
    for (k = 0; k < sizeof not / sizeof not[0]; k++)
        if (not[k] && o->table)
            return ws_message(err, errlen, "%s: not with --table (the results go to --results, "
                              "each row's CSV to --trajectories DIR)", not[k]);
    return 0;
}

/* The rules between options, once all are read. */
static int combine(ws_options *o, char *err, size_t errlen)
{
    ws_select_request *rq = &o->run;
    if (rq->duration < 0.0)
        rq->duration = rq->tf;
    if (rq->duration / rq->dt_out > WS_MAX_EVENTS)
        return ws_message(err, errlen, "--dt-out %s: more than %.0e output rows over %g s",
                          o->dt_out_arg, WS_MAX_EVENTS, rq->duration);
    if (rq->duration * rq->control_rate > WS_MAX_EVENTS)
        return ws_message(err, errlen, "--control-rate %s: more than %.0e samples over %g s",
                          rq->rate_arg, WS_MAX_EVENTS, rq->duration);
    if (table_rules(o, err, errlen))
        return -1;
    ws_options_retarget(o);
    if (rq->inputs && o->controller_given)
        return ws_message(err, errlen, "--inputs %s: a replay is open loop; it takes no --controller", rq->inputs);
    if (rq->inputs && o->torque)
        return ws_message(err, errlen, "--torque %s: --inputs %s already gives the torques", o->torque, rq->inputs);
    if (rq->hold && !rq->inputs)
        return ws_message(err, errlen, "--hold: only used with --inputs");
    if (rq->straight_ends && rq->inputs)
        return ws_message(err, errlen, "--straight-ends: a replay has no plan (--inputs %s)", rq->inputs);
    if (rq->inputs) {
        rq->controller = WS_CONTROL_NONE;
        rq->controller_name = "replay";
    }
    if (o->torque && rq->controller != WS_CONTROL_NONE)
        return ws_message(err, errlen, "--torque %s: only used with --controller none", o->torque);
    if (o->linearize && !o->out)
        return ws_message(err, errlen, "--linearize %s: the matrices go to standard output, and so "
                          "would the CSV: give --out FILE", o->linearize_arg);
    if (o->npy && !o->out)
        return ws_message(err, errlen, "--format npy: the row count is written into the header at the "
                          "end, which standard output cannot take: give --out FILE");
    return 0;
}

int ws_options_parse(int argc, char *const argv[], ws_options *o, char *err, size_t errlen)
{
    int i;
    defaults(o);
    for (i = 1; i < argc; i++) {
        const char *arg = argv[i], *val = NULL, *eq;
        const ws_option *opt = ws_option_find_alias(arg);
        char name[64];
        size_t len;
        if (!opt) {
            if (strncmp(arg, "--", 2) != 0)
                return ws_message(err, errlen, "unexpected argument '%s' (see --help)", arg);
            /* --name=value or --name value */
            eq = strchr(arg, '=');
            len = eq ? (size_t)(eq - arg) : strlen(arg);
            if (len >= sizeof name)
                return ws_message(err, errlen, "unknown option '%.40s...' (see --help)", arg);
            memcpy(name, arg, len);
            name[len] = '\0';
            opt = ws_option_find(name);
            if (!opt)
                return ws_message(err, errlen, "unknown option '%s' (see --help)", name);
            if (!opt->value && eq)
                return ws_message(err, errlen, "%s takes no value", name);
            if (opt->value) {
                val = eq ? eq + 1 : i + 1 < argc ? argv[++i] : NULL;
                if (!val)
                    return ws_message(err, errlen, "%s needs a value", name);
            }
        }
        {
            const ws_option_given g = { o, opt->name, val, (char *)o + opt->at, err, errlen };
            if (opt->parse(&g))
                return -1;
        }
    }
    return combine(o, err, errlen);
}

/* ---- the model-dependent part ----------------------------------------- */

static int param_index(const ws_model *m, const char *name, size_t len)
{
    int i;
    for (i = 0; i < m->nparam; i++)
        if (strlen(m->param_names[i]) == len && strncmp(m->param_names[i], name, len) == 0)
            return i;
    return -1;
}

/* Each NAME=VALUE's parameter and number. */
static int resolve_settings(ws_select_request *rq, const ws_model *m, char *err, size_t errlen)
{
    int i;
    for (i = 0; i < rq->nsettings; i++) {
        ws_param_setting *s = &rq->setting[i];
        const char *eq = strchr(s->text, '=');
        s->index = param_index(m, s->text, (size_t)(eq - s->text));
        if (s->index < 0) {
            size_t used;
            int j;
            ws_message(err, errlen, "%s %s: model %s has no parameter '%.*s' (it has:", s->option,
                       s->text, m->name, (int)(eq - s->text), s->text);
            for (j = 0; j < m->nparam && (used = strlen(err)) + 2 < errlen; j++)
                snprintf(err + used, errlen - used, " %s", m->param_names[j]);
            used = strlen(err);
            if (used + 2 < errlen)
                snprintf(err + used, errlen - used, ")");
            return -1;
        }
        if (m->param_expr && m->param_expr[s->index][0])
            return ws_message(err, errlen, "%s %s: %s is derived from %s (%s = %s); set those instead",
                              s->option, s->text, m->param_names[s->index], m->param_from[s->index],
                              m->param_names[s->index], m->param_expr[s->index]);
        if (ws_parse_number(eq + 1, eq + 1 + strlen(eq + 1), &s->value))
            return ws_message(err, errlen, "%s %s: '%s' is not a finite number", s->option, s->text, eq + 1);
    }
    return 0;
}

/* --torque-limit: one value for every input, or one each. */
static int torque_limit(const ws_options *o, const ws_model *m, double limit[], char *err, size_t errlen)
{
    int i;
    if (!o->torque_limit) {
        for (i = 0; i < m->ntau; i++)
            limit[i] = HUGE_VAL;
        return 0;
    }
    if (ws_parse_vector(o->torque_limit, limit, m->ntau) == 1 && m->ntau > 1) {
        for (i = 1; i < m->ntau; i++)
            limit[i] = limit[0];
    } else if (ws_vector_option("--torque-limit", o->torque_limit, limit, m->ntau, err, errlen)) {
        return -1;
    }
    for (i = 0; i < m->ntau; i++)
        if (!(limit[i] > 0.0))
            return ws_message(err, errlen, "--torque-limit %s: limits must be positive (N m)", o->torque_limit);
    return 0;
}

/* --voltage-limit: one value, for each input that is a motor's voltage. */
static int voltage_limit(const ws_options *o, const ws_model *m, double limit[], char *err, size_t errlen)
{
    double v;
    int i, any = 0;
    if (!o->voltage_limit)
        return 0;
    if (ws_parse_vector(o->voltage_limit, &v, 1) != 1 || !(v > 0.0))
        return ws_message(err, errlen, "--voltage-limit %s: the limit must be one positive number (V)", o->voltage_limit);
    for (i = 0; i < m->ntau; i++)
        if (m->tau_units && strcmp(m->tau_units[i], "V") == 0) {
            limit[i] = v;
            any = 1;
        }
    if (!any)
        return ws_message(err, errlen, "--voltage-limit: model %s has no motor (its inputs are torques)", m->name);
    return 0;
}

int ws_options_resolve(ws_options *o, const ws_model *m, double torque[], double limit[],
                       double init[], char *err, size_t errlen)
{
    ws_select_request *rq = &o->run;
    if ((o->linearize || o->linearize_out) && !m->rhs_jacobian)
        return ws_message(err, errlen, "%s: model %s has no rhs_jacobian (see its report)",
                          o->linearize ? "--linearize" : "--linearize-out", m->name);
    if (ws_sim_stepper_implicit(o->stepper) && !m->rhs_jacobian)
        return ws_message(err, errlen, "--stepper %s: model %s has no rhs_jacobian (see its report), "
                          "which an implicit stepper needs; use an explicit one", o->stepper_name, m->name);
    if (resolve_settings(rq, m, err, errlen))
        return -1;
    rq->torque = torque;
    if (rq->controller == WS_CONTROL_NONE && !rq->inputs) {
        if (!o->torque)
            return ws_message(err, errlen, "--controller none needs --torque with %d values", m->ntau);
        if (ws_vector_option("--torque", o->torque, torque, m->ntau, err, errlen))
            return -1;
    }
    if (torque_limit(o, m, limit, err, errlen) || voltage_limit(o, m, limit, err, errlen))
        return -1;
    rq->init = NULL;
    if (o->init) {
        if (ws_vector_option("--init", o->init, init, m->nq + m->nnu, err, errlen))
            return -1;
        rq->init = init;
    }
    return 0;
}
