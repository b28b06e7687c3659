/* option_table.c: every option of wheelsim, its parser and its --help text
 * (see option_table.h). */
#include "option_table.h"

#include <errno.h>
#include <float.h>
#include <stdlib.h>
#include <string.h>

#include "message.h"
#include "numbers.h"
#include "sim.h"

/* ---- the parsers ------------------------------------------------------ */

static int flag(const ws_option_given *g)
{
    *(int *)g->at = 1;
    return 0;
}

static int text(const ws_option_given *g)
{
    *(const char **)g->at = g->val;
    return 0;
}

static int file(const ws_option_given *g)
{
    if (*g->val == '\0')
        return ws_message(g->err, g->errlen, "%s: empty file name", g->name);
    return text(g);
}

/* "-" is standard output, as no --out. */
static int out_file(const ws_option_given *g)
{
    if (file(g))
        return -1;
    if (strcmp(g->val, "-") == 0)
        *(const char **)g->at = NULL;
    return 0;
}

static int positive(const ws_option_given *g)
{
    return ws_number_option(g->name, g->val, g->at, 1, g->err, g->errlen);
}

static int non_negative(const ws_option_given *g)
{
    return ws_number_option(g->name, g->val, g->at, 0, g->err, g->errlen);
}

static int pose(const ws_option_given *g)
{
    return ws_vector_option(g->name, g->val, g->at, 3, g->err, g->errlen);
}

static int controller(const ws_option_given *g)
{
    static const char *const names[] = { "track", "feedforward", "none" };
    static const ws_control_kind kinds[] = { WS_CONTROL_TRACK, WS_CONTROL_FEEDFORWARD, WS_CONTROL_NONE };
    int k;
    g->o->controller_given = 1;
    for (k = 0; k < 3 && strcmp(g->val, names[k]) != 0; k++)
        ;
    if (k == 3)
        return ws_message(g->err, g->errlen, "--controller %s: expected track, feedforward or none", g->val);
    *(ws_control_kind *)g->at = kinds[k];
    g->o->run.controller_name = g->val;
    return 0;
}

static int ksigma(const ws_option_given *g)
{
    g->o->run.ksigma_set = 1;
    return non_negative(g);
}

static int kv(const ws_option_given *g)
{
    const double *k = g->at;
    if (ws_vector_option(g->name, g->val, g->at, 2, g->err, g->errlen))
        return -1;
    if (!(k[0] >= 0.0 && k[1] >= 0.0))
        return ws_message(g->err, g->errlen, "--kv %s: gains must be non-negative", g->val);
    return 0;
}

/* NAME=VALUE, resolved against the model by ws_options_resolve. */
static int setting(const ws_option_given *g, int plant_only)
{
    ws_select_request *rq = &g->o->run;
    if (!strchr(g->val, '='))
        return ws_message(g->err, g->errlen, "%s %s: expected NAME=VALUE", g->name, g->val);
    if (rq->nsettings == WS_MAX_SETTINGS)
        return ws_message(g->err, g->errlen, "%s %s: more than %d parameter settings", g->name,
                          g->val, WS_MAX_SETTINGS);
    rq->setting[rq->nsettings].option = g->name;
    rq->setting[rq->nsettings].text = g->val;
    rq->setting[rq->nsettings].plant_only = plant_only;
    rq->nsettings++;
    return 0;
}

static int param(const ws_option_given *g)
{
    return setting(g, 0);
}

static int plant_param(const ws_option_given *g)
{
    return setting(g, 1);
}

/* P or P,H; H defaults to P. */
static int goal_tol(const ws_option_given *g)
{
    double *tol = g->at;
    if (strchr(g->val, ',')) {
        if (ws_vector_option(g->name, g->val, tol, 2, g->err, g->errlen))
            return -1;
    } else {
        if (positive(g))
            return -1;
        tol[1] = tol[0];
    }
    if (!(tol[0] > 0.0 && tol[1] > 0.0))
        return ws_message(g->err, g->errlen, "--goal-tol %s: tolerances must be positive", g->val);
    return 0;
}

static int duration(const ws_option_given *g)
{
    g->o->run.duration_given = 1;
    return positive(g);
}

static int stepper(const ws_option_given *g)
{
    const gsl_odeiv2_step_type *type = ws_sim_stepper(g->val);
    if (!type) {
        char names[160];
        ws_sim_stepper_list(names, sizeof names);
        return ws_message(g->err, g->errlen, "--stepper %s: expected %s", g->val, names);
    }
    *(const gsl_odeiv2_step_type **)g->at = type;
    g->o->stepper_name = g->val;
    return 0;
}

static int rtol(const ws_option_given *g)
{
    const double *r = g->at;
    if (positive(g))
        return -1;
    /* Below ~10 ulp no step can meet the tolerance; at 1 or more there is
     * no accuracy left to ask for. */
    if (*r < 10.0 * DBL_EPSILON || *r >= 1.0)
        return ws_message(g->err, g->errlen, "--rtol %s: outside [%.2g, 1): no double-precision "
                          "integration can honour it", g->val, 10.0 * DBL_EPSILON);
    return 0;
}

static int dt_out(const ws_option_given *g)
{
    g->o->dt_out_arg = g->val;
    return positive(g);
}

static int control_rate(const ws_option_given *g)
{
    g->o->run.rate_arg = g->val;
    return positive(g);
}

/* --max-steps, --max-rows. */
static int count(const ws_option_given *g)
{
    unsigned long *n = g->at;
    char *stop;
    errno = 0;
    *n = strtoul(g->val, &stop, 10);
    if (!(*g->val >= '0' && *g->val <= '9') || *stop != '\0' || errno || *n == 0)
        return ws_message(g->err, g->errlen, "%s %s: expected a positive integer", g->name, g->val);
    return 0;
}

static int format(const ws_option_given *g)
{
    if (strcmp(g->val, "csv") != 0 && strcmp(g->val, "npy") != 0)
        return ws_message(g->err, g->errlen, "--format %s: expected csv or npy", g->val);
    *(int *)g->at = strcmp(g->val, "npy") == 0;
    return 0;
}

/* A time, checked against the run once its duration is known. */
static int linearize(const ws_option_given *g)
{
    if (ws_parse_number(g->val, g->val + strlen(g->val), g->at))
        return ws_message(g->err, g->errlen, "--linearize %s: not a finite number (a time in s)", g->val);
    g->o->linearize = 1;
    g->o->linearize_arg = g->val;
    return 0;
}

static int path_gain(const ws_option_given *g)
{
    g->o->path_gain_given = 1;
    return positive(g);
}

static int seed(const ws_option_given *g)
{
    unsigned long *n = g->at;
    char *stop;
    errno = 0;
    *n = strtoul(g->val, &stop, 10);
    if (!(*g->val >= '0' && *g->val <= '9') || *stop != '\0' || errno)
        return ws_message(g->err, g->errlen, "--seed %s: expected a non-negative integer", g->val);
    return 0;
}

/* A:B or A:, rows counted from 1; checked against the table once it is read. */
static int rows(const ws_option_given *g)
{
    const char *s = g->val;
    char *stop;
    unsigned long first, last = 0;
    int ok = *s >= '1' && *s <= '9';
    errno = 0;
    first = strtoul(s, &stop, 10);
    ok = ok && *stop == ':';
    if (ok && stop[1] != '\0') {
        s = stop + 1;
        ok = *s >= '1' && *s <= '9';
        last = strtoul(s, &stop, 10);
        ok = ok && *stop == '\0' && last >= first;
    }
    if (!ok || errno)
        return ws_message(g->err, g->errlen, "--rows %s: expected FIRST:LAST or FIRST: (rows from 1, "
                          "LAST >= FIRST)", g->val);
    *(const char **)g->at = g->val;
    g->o->row_first = first;
    g->o->row_last = last;
    return 0;
}

/* ---- the table -------------------------------------------------------- */

/* Also the order of --help. */
#define AT(field) offsetof(ws_options, field)

const ws_option ws_option_table[] = {
    { "--model", NULL, "NAME", text, AT(model), NULL },
    { "--list-models", NULL, NULL, flag, AT(list_models),
      "model to simulate (default hilare); --list-models lists them" },
    { "--describe", NULL, "NAME", text, AT(describe),
      "print a model's parameters, state, inputs and class, and exit" },
    { "--controller", NULL, "KIND", controller, AT(run.controller), "track (default), feedforward or none" },
    { "--torque", NULL, "T1,T2,...", text, AT(torque), "constant torques (N m), for --controller none" },
    { "--inputs", NULL, "FILE.csv", file, AT(run.inputs),
      "replay a logged input history open loop: columns t (from 0,\n"
      "increasing) and one per input name (see --describe); other\n"
      "columns are ignored; --duration defaults to its last t" },
    { "--hold", NULL, NULL, flag, AT(run.hold),
      "hold each logged input until the next row (default: linear)" },
    { "--torque-limit", NULL, "L[,L2,...]", text, AT(torque_limit),
      "saturate each input at +-L (N m; one value for all);\n"
      "the summary reports how long each input was saturated" },
    { "--voltage-limit", NULL, "V", text, AT(voltage_limit),
      "saturate each motor's voltage input at +-V (V), over\n"
      "--torque-limit there" },
    { "--kx", NULL, "K", non_negative, AT(run.gains.kx), NULL },
    { "--ky", NULL, "K", non_negative, AT(run.gains.ky), NULL },
    { "--ktheta", NULL, "K", non_negative, AT(run.gains.kth),
      "Kanayama gains (1/s, 1/m^2, 1/m; default 10, 64, 16)" },
    { "--kv", NULL, "K1,K2", kv, AT(run.gains.kv),
      "velocity-loop gains of the computed torque (1/s; default 50,50)" },
    { "--ksigma", NULL, "K", ksigma, AT(run.gains.ksigma),
      "steering-loop gain of a steered model (1/s; default 12.5 for\n"
      "class (1,1), 20 for the posture classes)" },
    { "--param", NULL, "NAME=VALUE", param, AT(run.setting), "set a model parameter, for plant and controller" },
    { "--plant-param", NULL, "NAME=VALUE", plant_param, AT(run.setting),
      "set a parameter of the plant only (a model mismatch)\n"
      "(each sets one field: a parameter whose default was computed\n"
      "from r, such as I_w = 0.5*m_w*r^2, keeps its default value)" },
    { "--from", NULL, "X,Y,THETA", pose, AT(run.from),
      "plan start, and the initial pose at rest (default 0,0,0)" },
    { "--to", NULL, "X,Y,THETA", pose, AT(run.to), "plan goal (default 1.5,-0.4,0)" },
    { "--init", NULL, "V1,V2,...", text, AT(init),
      "full initial state [q; nu] in model order (overrides --from)" },
    { "--tf", NULL, "T", positive, AT(run.tf), "plan duration in s (default 4)" },
    { "--goal-tol", NULL, "P[,H]", goal_tol, AT(goal_tol),
      "a planned run that ends farther than P m or H rad from\n"
      "--to exits with status 3 (default 1e-3,1e-3; H defaults to P)" },
    { "--duration", NULL, "T", duration, AT(run.duration), "simulated time in s (default tf)" },
    { "--path-gain", NULL, "K", path_gain, AT(run.path_gain),
      "gain of the cubic path (m; default the start-goal distance)" },
    { "--straight-ends", NULL, NULL, flag, AT(run.straight_ends),
      "plan a path without curvature at its ends (a quintic): a\n"
      "car starts and ends with its steering straight" },
    { "--stepper", NULL, "NAME", stepper, AT(stepper),
      WS_STEPPER_HELP },
    { "--rtol", NULL, "R", rtol, AT(rtol), NULL },
    { "--atol", NULL, "A", positive, AT(atol), "integration tolerances (default 1e-10, 1e-12)" },
    { "--mu", NULL, "MU", positive, AT(mu),
      "friction coefficient: refuse (exit 3) a run that needs more\n"
      "than MU at any wheel; the summary reports the run's mu_req" },
    { "--dt-out", NULL, "DT", dt_out, AT(run.dt_out), "output interval in s (default 0.01)" },
    { "--exact-output", NULL, NULL, flag, AT(exact_output),
      "end an integration step at every output time (default: the\n"
      "tolerances choose the steps; rows between them are\n"
      "interpolated to the same tolerances)" },
    { "--control-rate", NULL, "HZ", control_rate, AT(run.control_rate),
      "sample the controller with a zero-order hold (default: continuous)" },
    { "--max-steps", NULL, "N", count, AT(max_steps),
      "fail after N accepted integration steps (default 1000000)" },
    { "--max-rows", NULL, "N", count, AT(max_rows),
      "refuse, before it starts, a run of more than N output rows\n"
      "(duration / dt-out + 1; default 10000000)" },
    { "--out", NULL, "FILE", out_file, AT(out), "write the CSV to FILE (- or no --out: stdout)" },
    { "--format", NULL, "csv|npy", format, AT(npy),
      "the --out file's format (default csv); npy is a NumPy .npy\n"
      "file of one record per row, its fields the CSV's columns\n"
      "('<f8' each), for long runs; it needs --out FILE" },
    { "--footprint", NULL, "FILE", file, AT(footprint),
      "also write the robot's outline, wheels and mass centre at\n"
      "every output row, for scripts/plot" },
    { "--linearize", NULL, "T", linearize, AT(linearize_t),
      "print A = df/dx and B = df/dtau of the plant about the\n"
      "reference at time T (s, within the run) on stdout; the\n"
      "CSV then needs --out FILE" },
    { "--linearize-out", NULL, "FILE", file, AT(linearize_out),
      "write the reference, A and B at every output row (CSV)" },
    { "--table", NULL, "RUNS.csv", file, AT(table),
      "one run per row of a CSV table, one result row each;\n"
      "columns: run (an id), seed, from_x/y/theta, to_x/y/theta,\n"
      "kx, ky, ktheta, kv1, kv2, ksigma, a parameter NAME (or\n"
      "plant.NAME: the plant's only); NAME~normal(M,SD) and\n"
      "NAME~uniform(LO,HI) are drawn per row; the other options\n"
      "apply to every row" },
    { "--results", NULL, "FILE", out_file, AT(results),
      "write --table's results to FILE, atomically (default stdout)" },
    { "--rows", NULL, "A:B", rows, AT(rows_arg), "run rows A to B of the table only (from 1; A: to the end)" },
    { "--trajectories", NULL, "DIR", file, AT(trajectories),
      "write each row's CSV to DIR/<run>.csv, atomically" },
    { "--seed", NULL, "N", seed, AT(seed),
      "the table's seed for drawn columns (default 0; a seed\n"
      "column overrides it per row)" },
    { "--no-timing", NULL, NULL, flag, AT(no_timing),
      "leave wall_s out of the results, which then are the same\n"
      "bytes however the table is sliced" },
    { "--help", "-h", NULL, flag, AT(help), "this text" },
};

const size_t ws_option_count = sizeof ws_option_table / sizeof ws_option_table[0];

const ws_option *ws_option_find(const char *name)
{
    size_t k;
    for (k = 0; k < ws_option_count; k++)
        if (strcmp(ws_option_table[k].name, name) == 0)
            return &ws_option_table[k];
    return NULL;
}

const ws_option *ws_option_find_alias(const char *arg)
{
    size_t k;
    for (k = 0; k < ws_option_count; k++)
        if (ws_option_table[k].alias && strcmp(ws_option_table[k].alias, arg) == 0)
            return &ws_option_table[k];
    return NULL;
}
