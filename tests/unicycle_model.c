/* unicycle_model.c: a hand-written test model with closed-form dynamics.
 *
 * A platform of mass m and yaw inertia J about the midpoint of its axle,
 * which carries its mass centre, on two massless driven wheels of radius 1
 * at (0, +-1): q = [x, y, theta, phi_right, phi_left], nu = [v, omega] with
 * v along body +x. Then
 *   S nu = [v cos theta, v sin theta, omega, v + omega, v - omega],
 *   H = diag(m, J), h = 0, E = S^T B = [[1, 1], [1, -1]],
 * so under constant torques v and omega grow linearly: a closed form for
 * the simulator's tests.
 *
 * The parameter fail_x makes the model fail on purpose: past x = fail_x its
 * reduced mass matrix is zero, which the simulator must report as an
 * integration failure (the default, 1e12 m, the largest value a parameter
 * may take, never triggers). */
#include <math.h>
#include <stddef.h>

#include "wheel_model.h"

enum { NQ = 5, NNU = 2, NTAU = 2 };

static const char *const q_names[NQ] = { "x", "y", "theta", "phi_right", "phi_left" };
static const char *const nu_names[NNU] = { "v", "omega" };
static const char *const tau_names[NTAU] = { "tau_right", "tau_left" };
static const char *const param_names[] = { "m", "J", "fail_x" };
static const char *const param_units[] = { "kg", "kg m^2", "m" };
static const double nu_body[NNU * 3] = { 1, 0, 0, 0, 0, 1 };
static const int driven_q[NTAU] = { 3, 4 };

static void params_default(double p[])
{
    p[0] = 2.0;
    p[1] = 0.5;
    p[2] = 1e12;
}

static const char *const param_docs[] = { "platform mass", "platform yaw inertia", "x past which H vanishes" };
static const char *const check_what[] = { "platform mass", "platform inertia" };
static const char *const check_text[] = { "m", "J" };
static const int check_bound[] = { 1, 2 };

static void check_values(const double p[], double out[])
{
    out[0] = p[0];
    out[1] = p[1];
}

static void castor_trail(const double p[], const double twist[], double beta[])
{
    (void)p;
    (void)twist;
    (void)beta;
}

static void constraint_matrix(const double q[], const double p[], double A[])
{
    /* Rolling of each wheel and the lateral no-slip of the axle. */
    const double c = cos(q[2]), s = sin(q[2]);
    int i;
    (void)p;
    for (i = 0; i < 3 * NQ; i++)
        A[i] = 0.0;
    A[0] = -c; A[1] = -s; A[2] = -1.0; A[3] = 1.0;
    A[5] = -c; A[6] = -s; A[7] = 1.0; A[9] = 1.0;
    A[10] = -s; A[11] = c;
}

static void null_space(const double q[], const double p[], double S[])
{
    (void)p;
    S[0] = cos(q[2]); S[1] = 0.0;
    S[2] = sin(q[2]); S[3] = 0.0;
    S[4] = 0.0;       S[5] = 1.0;
    S[6] = 1.0;       S[7] = 1.0;
    S[8] = 1.0;       S[9] = -1.0;
}

static void mass_matrix(const double q[], const double p[], double M[])
{
    int i;
    (void)q;
    for (i = 0; i < NQ * NQ; i++)
        M[i] = 0.0;
    M[0] = p[0];
    M[6] = p[0];
    M[12] = p[1];
}

static void bias_forces(const double q[], const double qdot[], const double p[], double V[])
{
    int i;
    (void)q;
    (void)qdot;
    (void)p;
    for (i = 0; i < NQ; i++)
        V[i] = 0.0;
}

static void reduced_mass(const double q[], const double p[], double H[])
{
    const double on = q[0] > p[2] ? 0.0 : 1.0;
    H[0] = on * p[0];
    H[1] = 0.0;
    H[2] = 0.0;
    H[3] = on * p[1];
}

static void reduced_bias(const double q[], const double nu[], const double p[], double h[])
{
    (void)q;
    (void)nu;
    (void)p;
    h[0] = 0.0;
    h[1] = 0.0;
}

static void input_map(const double q[], const double p[], double E[])
{
    (void)q;
    (void)p;
    E[0] = 1.0; E[1] = 1.0;
    E[2] = 1.0; E[3] = -1.0;
}

static void rhs(const double x[], const double tau[], const double p[], double xdot[])
{
    const double v = x[NQ], w = x[NQ + 1];
    double H[4];
    reduced_mass(x, p, H);
    xdot[0] = v * cos(x[2]);
    xdot[1] = v * sin(x[2]);
    xdot[2] = w;
    xdot[3] = v + w;
    xdot[4] = v - w;
    xdot[5] = (tau[0] + tau[1]) / H[0];
    xdot[6] = (tau[0] - tau[1]) / H[3];
}

static double kinetic_energy(const double x[], const double p[])
{
    return 0.5 * p[0] * x[NQ] * x[NQ] + 0.5 * p[1] * x[NQ + 1] * x[NQ + 1];
}

/* Two fixed wheels at (0, -1) and (0, 1), axles along body y. */
static const char *const wheel_names[] = { "right", "left" };
static const int wheel_type[] = { WS_WHEEL_FIXED, WS_WHEEL_FIXED };
static const int wheel_steer_q1[] = { 0, 0 };

static void wheel_geometry(const double p[], double out[])
{
    int k;
    (void)p;
    for (k = 0; k < 2; k++) {
        out[WS_WHEEL_NGEO * k + WS_WHEEL_X] = 0.0;
        out[WS_WHEEL_NGEO * k + WS_WHEEL_Y] = k ? 1.0 : -1.0;
        out[WS_WHEEL_NGEO * k + WS_WHEEL_ANGLE] = 1.5707963267948966;
        out[WS_WHEEL_NGEO * k + WS_WHEEL_OFFSET] = 0.0;
        out[WS_WHEEL_NGEO * k + WS_WHEEL_RADIUS] = 1.0;
    }
}

/* Designated, like the generated glue: the firmware API stays NULL. */
const ws_model unicycle_model = {
    .name = "unicycle", .source = "tests/unicycle_model.c",
    .nq = NQ, .nnu = NNU, .ntau = NTAU, .nc = 3, .nparam = 3, .ncastor = 0, .nwheel = 2,
    .q_names = q_names, .nu_names = nu_names, .tau_names = tau_names, .param_names = param_names,
    .param_units = param_units, .nu_body = nu_body, .driven_q = driven_q, .castor_q = NULL,
    .param_docs = param_docs, .mobility_degree = 2, .steer_degree = 0,
    .ncheck = 2, .check_what = check_what, .check_text = check_text, .check_bound = check_bound,
    .check_values = check_values,
    .params_default = params_default, .castor_trail = castor_trail,
    .constraint_matrix = constraint_matrix, .null_space = null_space, .mass_matrix = mass_matrix,
    .bias_forces = bias_forces, .reduced_mass = reduced_mass, .reduced_bias = reduced_bias,
    .input_map = input_map, .rhs = rhs, .kinetic_energy = kinetic_energy,
    .wheel_names = wheel_names, .wheel_type = wheel_type, .wheel_steer_q1 = wheel_steer_q1,
    .wheel_geometry = wheel_geometry,
};
