/* options.c: parse and validate wheelsim's command line (see options.h). */
#include "options.h"
#include "message.h"

#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "definite.h"
#include "plan.h"
#include "sim.h"

/* More output rows or control samples than this is a typing error, not a
 * simulation anyone can use: a CSV of 10^9 rows is over 100 GB. */
#define MAX_EVENTS 1e9

static const char usage[] =
    "usage: wheelsim [options]\n"
    "Simulates a wheeled robot model under a torque law; CSV on stdout (or --out),\n"
    "a summary on stderr. Without options: the HILARE paper's run.\n"
    "\n"
    "  --model NAME           model to simulate (default hilare); --list-models lists them\n"
    "  --describe NAME        print a model's parameters, state, inputs and class, and exit\n"
    "  --controller KIND      track (default), feedforward or none\n"
    "  --torque T1,T2,...     constant torques (N m), for --controller none\n"
    "  --inputs FILE.csv      replay a logged input history open loop: columns t (from 0,\n"
    "                         increasing) and one per input name (see --describe); other\n"
    "                         columns are ignored; --duration defaults to its last t\n"
    "  --hold                 hold each logged input until the next row (default: linear)\n"
    "  --torque-limit L[,L2,...]  saturate each input at +-L (N m; one value for all);\n"
    "                         the summary reports how long each input was saturated\n"
    "  --kx K --ky K --ktheta K   Kanayama gains (1/s, 1/m^2, 1/m; default 10, 64, 16)\n"
    "  --kv K1,K2             velocity-loop gains of the computed torque (1/s; default 50,50)\n"
    "  --ksigma K             steering-loop gain of a steered model (1/s; default 12.5 for\n"
    "                         class (1,1), 20 for the posture classes)\n"
    "  --param NAME=VALUE     set a model parameter, for plant and controller\n"
    "  --plant-param NAME=VALUE   set a parameter of the plant only (a model mismatch)\n"
    "                         (each sets one field: a parameter whose default was computed\n"
    "                         from r, such as I_w = 0.5*m_w*r^2, keeps its default value)\n"
    "  --from X,Y,THETA       plan start, and the initial pose at rest (default 0,0,0)\n"
    "  --to X,Y,THETA         plan goal (default 1.5,-0.4,0)\n"
    "  --init V1,V2,...       full initial state [q; nu] in model order (overrides --from)\n"
    "  --tf T                 plan duration in s (default 4)\n"
    "  --goal-tol P[,H]       a planned run that ends farther than P m or H rad from\n"
    "                         --to exits with status 3 (default 1e-3,1e-3; H defaults to P)\n"
    "  --duration T           simulated time in s (default tf)\n"
    "  --path-gain K          gain of the cubic path (m; default the start-goal distance)\n"
    "  --stepper NAME         rk8pd (default), rkf45, rkck, rk4, msadams, or the implicit\n"
    "                         msbdf, rk4imp and bsimp (with the model's rhs_jacobian)\n"
    "  --rtol R --atol A      integration tolerances (default 1e-10, 1e-12)\n"
    "  --mu MU                friction coefficient: refuse (exit 3) a run that needs more\n"
    "                         than MU at any wheel; the summary reports the run's mu_req\n"
    "  --dt-out DT            output interval in s (default 0.01)\n"
    "  --exact-output         end an integration step at every output time (default: the\n"
    "                         tolerances choose the steps; rows between them are\n"
    "                         interpolated to the same tolerances)\n"
    "  --control-rate HZ      sample the controller with a zero-order hold (default: continuous)\n"
    "  --max-steps N          fail after N accepted integration steps (default 1000000)\n"
    "  --out FILE             write the CSV to FILE (- or no --out: stdout)\n"
    "  --format csv|npy       the --out file's format (default csv); npy is a NumPy .npy\n"
    "                         file of one record per row, its fields the CSV's columns\n"
    "                         ('<f8' each), for long runs; it needs --out FILE\n"
    "  --footprint FILE       also write the robot's outline, wheels and mass centre at\n"
    "                         every output row, for scripts/plot\n"
    "  --linearize T          print A = df/dx and B = df/dtau of the plant about the\n"
    "                         reference at time T (s, within the run) on stdout; the\n"
    "                         CSV then needs --out FILE\n"
    "  --linearize-out FILE   write the reference, A and B at every output row (CSV)\n"
    "  -h, --help             this text\n"
    "\n"
    "Exit status: 0 success; 1 the integration failed (rows so far are kept);\n"
    "2 bad input, including an output file that cannot be written; 3 a planned run\n"
    "(track, feedforward) ended outside --goal-tol, with the reason.\n";

const char *ws_options_usage(void)
{
    return usage;
}

/* ---- numbers and vectors ---------------------------------------------- */

/* A finite number spanning all of [s, end). */
static int parse_number(const char *s, const char *end, double *v)
{
    char buf[128], *stop;
    size_t len = (size_t)(end - s);
    if (len == 0 || len >= sizeof buf)
        return -1;
    memcpy(buf, s, len);
    buf[len] = '\0';
    errno = 0;
    *v = strtod(buf, &stop);
    if (stop == buf || *stop != '\0' || !isfinite(*v))
        return -1;
    return 0;
}

/* Exactly n comma-separated finite numbers. Returns the count found when it
 * is not n (or -1 for a malformed entry). */
static int parse_vector(const char *s, double *v, int n)
{
    int k = 0;
    for (;;) {
        const char *c = strchr(s, ',');
        const char *end = c ? c : s + strlen(s);
        double x;
        if (parse_number(s, end, &x))
            return -1;
        if (k < n)
            v[k] = x;
        k++;
        if (!c)
            break;
        s = c + 1;
    }
    return k == n ? n : k;
}

static int vector_option(const char *opt, const char *val, double *v, int n,
                         char *err, size_t errlen)
{
    int k = parse_vector(val, v, n);
    if (k < 0)
        return ws_message(err, errlen, "%s %s: not a list of %d finite numbers", opt, val, n);
    if (k != n)
        return ws_message(err, errlen, "%s %s: %d values, expected %d", opt, val, k, n);
    return 0;
}

/* A number with a lower bound: > 0 (positive) or >= 0. */
static int number_option(const char *opt, const char *val, double *v, int positive,
                         char *err, size_t errlen)
{
    if (parse_number(val, val + strlen(val), v))
        return ws_message(err, errlen, "%s %s: not a finite number", opt, val);
    if (positive ? !(*v > 0.0) : !(*v >= 0.0))
        return ws_message(err, errlen, "%s %s: must be %s", opt, val, positive ? "positive" : "non-negative");
    return 0;
}

/* ---- the command line ------------------------------------------------- */

static void defaults(ws_options *o)
{
    memset(o, 0, sizeof *o);
    o->model = "hilare";
    o->controller = WS_CONTROL_TRACK;
    o->controller_name = "track";
    /* The paper's scenario (sec. 4): (0, 0, 0) to (1.5 m, -0.4 m, 0) in 4 s. */
    o->to[0] = 1.5;
    o->to[1] = -0.4;
    o->tf = 4.0;
    /* A goal is reached when the robot stands within 1 mm and 1 mrad of it:
     * finer than any wheel odometry resolves, and 1000 times what the exact
     * model's tracking leaves (about 1e-15 m on the paper run). */
    o->goal_tol[0] = 1e-3;
    o->goal_tol[1] = 1e-3;
    o->duration = -1.0;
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
    o->dt_out = 0.01;
    /* A runaway guard, not a budget: the paper run takes 459 steps, and
     * 10^6 steps (about 12 s for HILARE) bound the run an absurd tolerance
     * would otherwise drag on for hours. */
    o->max_steps = 1000000;
    o->dt_out_arg = "0.01";
    ws_gains_default(&o->gains);
}

int ws_options_parse(int argc, char *const argv[], ws_options *o, char *err, size_t errlen)
{
    int i;
    defaults(o);
    for (i = 1; i < argc; i++) {
        const char *arg = argv[i], *val = NULL;
        char name[64];
        const char *eq;
        size_t len;

        if (strcmp(arg, "-h") == 0) {
            o->help = 1;
            continue;
        }
        if (strncmp(arg, "--", 2) != 0)
            return ws_message(err, errlen, "unexpected argument '%s' (see --help)", arg);
        /* --name=value or --name value */
        eq = strchr(arg, '=');
        len = eq ? (size_t)(eq - arg) : strlen(arg);
        if (len >= sizeof name)
            return ws_message(err, errlen, "unknown option '%.40s...' (see --help)", arg);
        memcpy(name, arg, len);
        name[len] = '\0';

        if (strcmp(name, "--help") == 0 || strcmp(name, "--list-models") == 0 ||
            strcmp(name, "--hold") == 0 || strcmp(name, "--exact-output") == 0) {
            if (eq)
                return ws_message(err, errlen, "%s takes no value", name);
            if (strcmp(name, "--help") == 0)
                o->help = 1;
            else if (strcmp(name, "--hold") == 0)
                o->hold = 1;
            else if (strcmp(name, "--exact-output") == 0)
                o->exact_output = 1;
            else
                o->list_models = 1;
            continue;
        }
        if (eq) {
            val = eq + 1;
        } else if (i + 1 < argc) {
            val = argv[++i];
        }
#define IS(opt) (strcmp(name, opt) == 0)
        if (!(IS("--model") || IS("--controller") || IS("--torque") || IS("--kx") ||
              IS("--ky") || IS("--ktheta") || IS("--kv") || IS("--ksigma") || IS("--param") ||
              IS("--plant-param") || IS("--from") || IS("--to") || IS("--init") ||
              IS("--tf") || IS("--duration") || IS("--path-gain") || IS("--stepper") ||
              IS("--rtol") || IS("--atol") || IS("--dt-out") || IS("--control-rate") ||
              IS("--max-steps") || IS("--out") || IS("--describe") || IS("--torque-limit") ||
              IS("--goal-tol") || IS("--inputs") || IS("--mu") || IS("--footprint") ||
              IS("--linearize") || IS("--linearize-out") || IS("--format")))
            return ws_message(err, errlen, "unknown option '%s' (see --help)", name);
        if (!val)
            return ws_message(err, errlen, "%s needs a value", name);

        if (IS("--model")) {
            o->model = val;
        } else if (IS("--describe")) {
            o->describe = val;
        } else if (IS("--torque-limit")) {
            o->torque_limit = val;
        } else if (IS("--inputs")) {
            if (*val == '\0')
                return ws_message(err, errlen, "--inputs: empty file name");
            o->inputs = val;
        } else if (IS("--controller")) {
            o->controller_given = 1;
            if (strcmp(val, "track") == 0)
                o->controller = WS_CONTROL_TRACK;
            else if (strcmp(val, "feedforward") == 0)
                o->controller = WS_CONTROL_FEEDFORWARD;
            else if (strcmp(val, "none") == 0)
                o->controller = WS_CONTROL_NONE;
            else
                return ws_message(err, errlen, "--controller %s: expected track, feedforward or none", val);
            o->controller_name = val;
        } else if (IS("--torque")) {
            o->torque = val;
        } else if (IS("--init")) {
            o->init = val;
        } else if (IS("--kx")) {
            if (number_option(name, val, &o->gains.kx, 0, err, errlen)) return -1;
        } else if (IS("--ky")) {
            if (number_option(name, val, &o->gains.ky, 0, err, errlen)) return -1;
        } else if (IS("--ktheta")) {
            if (number_option(name, val, &o->gains.kth, 0, err, errlen)) return -1;
        } else if (IS("--ksigma")) {
            if (number_option(name, val, &o->gains.ksigma, 0, err, errlen)) return -1;
            o->ksigma_set = 1;
        } else if (IS("--kv")) {
            if (vector_option(name, val, o->gains.kv, 2, err, errlen)) return -1;
            if (!(o->gains.kv[0] >= 0.0 && o->gains.kv[1] >= 0.0))
                return ws_message(err, errlen, "--kv %s: gains must be non-negative", val);
        } else if (IS("--param") || IS("--plant-param")) {
            if (!strchr(val, '='))
                return ws_message(err, errlen, "%s %s: expected NAME=VALUE", name, val);
            if (o->nsettings == WS_MAX_SETTINGS)
                return ws_message(err, errlen, "%s %s: more than %d parameter settings", name, val, WS_MAX_SETTINGS);
            o->setting[o->nsettings] = val;
            o->plant_only[o->nsettings] = IS("--plant-param");
            o->nsettings++;
        } else if (IS("--from")) {
            if (vector_option(name, val, o->from, 3, err, errlen)) return -1;
        } else if (IS("--to")) {
            if (vector_option(name, val, o->to, 3, err, errlen)) return -1;
        } else if (IS("--goal-tol")) {
            if (strchr(val, ',')) {
                if (vector_option(name, val, o->goal_tol, 2, err, errlen)) return -1;
            } else {
                if (number_option(name, val, &o->goal_tol[0], 1, err, errlen)) return -1;
                o->goal_tol[1] = o->goal_tol[0];
            }
            if (!(o->goal_tol[0] > 0.0 && o->goal_tol[1] > 0.0))
                return ws_message(err, errlen, "--goal-tol %s: tolerances must be positive", val);
        } else if (IS("--tf")) {
            if (number_option(name, val, &o->tf, 1, err, errlen)) return -1;
        } else if (IS("--duration")) {
            if (number_option(name, val, &o->duration, 1, err, errlen)) return -1;
            o->duration_given = 1;
        } else if (IS("--path-gain")) {
            if (number_option(name, val, &o->path_gain, 1, err, errlen)) return -1;
        } else if (IS("--stepper")) {
            o->stepper = ws_sim_stepper(val);
            if (!o->stepper)
                return ws_message(err, errlen, "--stepper %s: expected %s", val, ws_sim_stepper_list());
            o->stepper_name = val;
        } else if (IS("--rtol")) {
            if (number_option(name, val, &o->rtol, 1, err, errlen)) return -1;
            /* Below ~10 ulp no step can meet the tolerance; at 1 or more
             * there is no accuracy left to ask for. */
            if (o->rtol < 10.0 * DBL_EPSILON || o->rtol >= 1.0)
                return ws_message(err, errlen, "--rtol %s: outside [%.2g, 1): no double-precision "
                            "integration can honour it", val, 10.0 * DBL_EPSILON);
        } else if (IS("--atol")) {
            if (number_option(name, val, &o->atol, 1, err, errlen)) return -1;
        } else if (IS("--dt-out")) {
            if (number_option(name, val, &o->dt_out, 1, err, errlen)) return -1;
            o->dt_out_arg = val;
        } else if (IS("--mu")) {
            if (number_option(name, val, &o->mu, 1, err, errlen)) return -1;
        } else if (IS("--control-rate")) {
            if (number_option(name, val, &o->control_rate, 1, err, errlen)) return -1;
            o->rate_arg = val;
        } else if (IS("--max-steps")) {
            char *stop;
            errno = 0;
            o->max_steps = strtoul(val, &stop, 10);
            if (!(*val >= '0' && *val <= '9') || *stop != '\0' || errno || o->max_steps == 0)
                return ws_message(err, errlen, "--max-steps %s: expected a positive integer", val);
        } else if (IS("--out")) {
            if (*val == '\0')
                return ws_message(err, errlen, "--out: empty file name");
            o->out = strcmp(val, "-") == 0 ? NULL : val;
        } else if (IS("--format")) {
            if (strcmp(val, "csv") != 0 && strcmp(val, "npy") != 0)
                return ws_message(err, errlen, "--format %s: expected csv or npy", val);
            o->npy = strcmp(val, "npy") == 0;
        } else if (IS("--footprint")) {
            if (*val == '\0')
                return ws_message(err, errlen, "--footprint: empty file name");
            o->footprint = val;
        } else if (IS("--linearize")) {
            if (parse_number(val, val + strlen(val), &o->linearize_t))
                return ws_message(err, errlen, "--linearize %s: not a finite number (a time in s)", val);
            o->linearize = 1;
            o->linearize_arg = val;
        } else if (IS("--linearize-out")) {
            if (*val == '\0')
                return ws_message(err, errlen, "--linearize-out: empty file name");
            o->linearize_out = val;
        }
#undef IS
    }

    if (o->duration < 0.0)
        o->duration = o->tf;
    if (o->duration / o->dt_out > MAX_EVENTS)
        return ws_message(err, errlen, "--dt-out %s: more than %.0e output rows over %g s",
                    o->dt_out_arg, MAX_EVENTS, o->duration);
    if (o->duration * o->control_rate > MAX_EVENTS)
        return ws_message(err, errlen, "--control-rate %s: more than %.0e samples over %g s",
                    o->rate_arg, MAX_EVENTS, o->duration);
    /* Left 0 for a turn in place: the flat planner refuses it then (its
     * cubic needs a size), the posture planner needs none. */
    if (o->path_gain == 0.0)
        o->path_gain = hypot(o->to[0] - o->from[0], o->to[1] - o->from[1]);
    if (o->inputs && o->controller_given)
        return ws_message(err, errlen, "--inputs %s: a replay is open loop; it takes no --controller", o->inputs);
    if (o->inputs && o->torque)
        return ws_message(err, errlen, "--torque %s: --inputs %s already gives the torques", o->torque, o->inputs);
    if (o->hold && !o->inputs)
        return ws_message(err, errlen, "--hold: only used with --inputs");
    if (o->inputs) {
        o->controller = WS_CONTROL_NONE;
        o->controller_name = "replay";
    }
    if (o->torque && o->controller != WS_CONTROL_NONE)
        return ws_message(err, errlen, "--torque %s: only used with --controller none", o->torque);
    if (o->linearize && !o->out)
        return ws_message(err, errlen, "--linearize %s: the matrices go to standard output, and so "
                          "would the CSV: give --out FILE", o->linearize_arg);
    if (o->npy && !o->out)
        return ws_message(err, errlen, "--format npy: the row count is written into the header at the "
                          "end, which standard output cannot take: give --out FILE");
    if (o->linearize_out && o->out && strcmp(o->linearize_out, o->out) == 0)
        return ws_message(err, errlen, "--linearize-out %s: the same file as --out", o->linearize_out);
    return 0;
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

/* The largest magnitude wheelgen accepts for a model quantity: beyond it no
 * physical quantity in SI units, and the equations' conditioning is lost. */
#define ABSURD 1e12

/* Every bound wheelgen checked at the defaults, at p. Returns 0, or -1 with
 * the failing quantity in err, after the prefix `opt`. */
static int check_params(const ws_model *m, const double p[], const char *opt,
                        char *err, size_t errlen)
{
    double *v;
    int k;
    for (k = 0; k < m->nparam; k++)
        if (!(fabs(p[k]) <= ABSURD))
            return ws_message(err, errlen, "%s: parameter %s = %g is absurd (beyond %g)", opt,
                        m->param_names[k], p[k], ABSURD);
    v = malloc(sizeof(double) * (size_t)(m->ncheck > 0 ? m->ncheck : 1));
    if (!v)
        return ws_message(err, errlen, "out of memory");
    m->check_values(p, v);
    for (k = 0; k < m->ncheck; k++) {
        const int b = m->check_bound[k];
        const char *need = NULL;
        if (!(fabs(v[k]) <= ABSURD))
            need = "must be finite and at most 1e12 in size";
        else if (b == 1 && !(v[k] > 0.0))
            need = "must be positive";
        else if (b == 2 && !(v[k] >= 0.0))
            need = "must not be negative";
        if (need) {
            int r = ws_message(err, errlen, "%s: %s (%s) %s, is %g", opt, m->check_what[k],
                         m->check_text[k], need, v[k]);
            free(v);
            return r;
        }
    }
    free(v);
    return 0;
}

/* The reduced mass matrix at x must be positive definite: else a velocity
 * has no inertia and nudot is undefined. */
static int check_inertia(const ws_model *m, const double p[], const double x[],
                         const char *opt, char *err, size_t errlen)
{
    double *H = malloc(sizeof(double) * (size_t)(m->nnu * m->nnu));
    int j;
    if (!H)
        return ws_message(err, errlen, "out of memory");
    m->reduced_mass(x, p, H);
    j = ws_definite_fails(H, m->nnu);
    free(H);
    if (j >= 0)
        return ws_message(err, errlen, "%s: velocity %s has no inertia at these parameters "
                    "(the reduced mass matrix H is singular)", opt, m->nu_names[j]);
    return 0;
}

/* The body twist of the first motion, along which the castors trail at the
 * start: the flat point's forward axis when the planner supports the model
 * (the plan starts there at rest with zero yaw rate), else the first
 * velocity, read from S at q = 0, where body and world frames agree. */
static int start_twist(const ws_model *m, const double p[], double twist[3])
{
    ws_plan_axes ax;
    double *S, *q;
    int i;
    if (ws_plan_find_axes(m, p, &ax, NULL) == 0) {
        twist[0] = ax.f[0];
        twist[1] = ax.f[1];
        twist[2] = 0.0;
        return 0;
    }
    S = malloc(sizeof(double) * (size_t)(m->nq * m->nnu));
    q = calloc((size_t)m->nq, sizeof(double));
    if (!S || !q) {
        free(S);
        free(q);
        return -1;
    }
    m->null_space(q, p, S);
    for (i = 0; i < 3; i++)
        twist[i] = S[i * m->nnu];
    free(S);
    free(q);
    return 0;
}

int ws_options_resolve(const ws_options *o, const ws_model *m, double p_ctrl[],
                       double p_plant[], double torque[], double limit[], double x0[],
                       char *err, size_t errlen)
{
    const int nx = m->nq + m->nnu;
    char what[160];
    int i;

    if ((o->linearize || o->linearize_out) && !m->rhs_jacobian)
        return ws_message(err, errlen, "%s: model %s has no rhs_jacobian (see its report)",
                          o->linearize ? "--linearize" : "--linearize-out", m->name);
    if (ws_sim_stepper_implicit(o->stepper) && !m->rhs_jacobian)
        return ws_message(err, errlen, "--stepper %s: model %s has no rhs_jacobian (see its report), "
                          "which an implicit stepper needs; use an explicit one", o->stepper_name, m->name);
    m->params_default(p_ctrl);
    m->params_default(p_plant);
    /* Each setting is checked as it is applied, so that the message names
     * the one that broke a bound. */
    for (i = 0; i < o->nsettings; i++) {
        const char *s = o->setting[i], *eq = strchr(s, '=');
        const char *opt = o->plant_only[i] ? "--plant-param" : "--param";
        int k = param_index(m, s, (size_t)(eq - s));
        double v;
        if (k < 0) {
            size_t used;
            int j;
            ws_message(err, errlen, "%s %s: model %s has no parameter '%.*s' (it has:", opt, s, m->name,
                 (int)(eq - s), s);
            for (j = 0; j < m->nparam && (used = strlen(err)) + 2 < errlen; j++)
                snprintf(err + used, errlen - used, " %s", m->param_names[j]);
            used = strlen(err);
            if (used + 2 < errlen)
                snprintf(err + used, errlen - used, ")");
            return -1;
        }
        if (parse_number(eq + 1, eq + 1 + strlen(eq + 1), &v))
            return ws_message(err, errlen, "%s %s: '%s' is not a finite number", opt, s, eq + 1);
        p_plant[k] = v;
        if (!o->plant_only[i])
            p_ctrl[k] = v;
        snprintf(what, sizeof what, "%s %s", opt, s);
        if (check_params(m, p_plant, what, err, errlen) ||
            check_params(m, p_ctrl, what, err, errlen))
            return -1;
    }

    if (o->controller == WS_CONTROL_NONE && !o->inputs) {
        if (!o->torque)
            return ws_message(err, errlen, "--controller none needs --torque with %d values", m->ntau);
        if (vector_option("--torque", o->torque, torque, m->ntau, err, errlen))
            return -1;
    }
    if (o->torque_limit) {
        int k = parse_vector(o->torque_limit, limit, m->ntau);
        if (k == 1 && m->ntau > 1) {
            for (i = 1; i < m->ntau; i++)
                limit[i] = limit[0];
        } else if (vector_option("--torque-limit", o->torque_limit, limit, m->ntau, err, errlen)) {
            return -1;
        }
        for (i = 0; i < m->ntau; i++)
            if (!(limit[i] > 0.0))
                return ws_message(err, errlen, "--torque-limit %s: limits must be positive (N m)", o->torque_limit);
    } else {
        for (i = 0; i < m->ntau; i++)
            limit[i] = HUGE_VAL;
    }

    if (o->init) {
        if (vector_option("--init", o->init, x0, nx, err, errlen))
            return -1;
    } else {
        double twist[3];
        double *beta = malloc(sizeof(double) * (size_t)(m->ncastor > 0 ? m->ncastor : 1));
        if (!beta || start_twist(m, p_plant, twist)) {
            free(beta);
            return ws_message(err, errlen, "out of memory");
        }
        for (i = 0; i < nx; i++)
            x0[i] = 0.0;
        m->castor_trail(p_plant, twist, beta);
        for (i = 0; i < m->ncastor; i++)
            x0[m->castor_q[i]] = beta[i];
        free(beta);
        x0[0] = o->from[0];
        x0[1] = o->from[1];
        x0[2] = o->from[2];
        for (i = 0; i < m->nq; i++)
            if (!isfinite(x0[i]))
                return ws_message(err, errlen, "model %s: castor_trail is not finite at these parameters",
                            m->name);
    }
    if (o->nsettings > 0) {
        const int last = o->nsettings - 1;
        snprintf(what, sizeof what, "%s %s%s", o->plant_only[last] ? "--plant-param" : "--param",
                 o->setting[last], last > 0 ? " with the settings before it" : "");
        if (check_inertia(m, p_plant, x0, what, err, errlen) ||
            check_inertia(m, p_ctrl, x0, what, err, errlen))
            return -1;
    }
    return 0;
}
