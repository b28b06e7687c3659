/* firmware_run.c: what a firmware does with the generated code, as one
 * program built for the host (double) and for a Cortex-M4 (float,
 * -D<NAME>_REAL_FLOAT), whose outputs tests/target_cortex_m4.sh compares.
 * It integrates rhs with fixed-step RK4 at 1 kHz for 1 s under constant
 * torques from rest, then evaluates every firmware function at a fixed
 * state, exact in float, and prints each result as "label v0 v1 ..." with 9 significant
 * digits. The model comes from -DMODEL=<name> -DMODEL_UPPER=<NAME>
 * -DMODEL_HEADER='"<name>.h"'; its defaults are the parameters. */
#include <stdio.h>

#include MODEL_HEADER

#define CAT2(a, b) a##b
#define CAT(a, b) CAT2(a, b)
#define FN(name) CAT(MODEL, CAT(_, name))
#define REAL CAT(MODEL, _real)
#define PARAMS CAT(MODEL, _params)
#define NQ CAT(MODEL_UPPER, _NQ)
#define NNU CAT(MODEL_UPPER, _NNU)
#define NTAU CAT(MODEL_UPPER, _NTAU)
#define NC CAT(MODEL_UPPER, _NC)
#define NX CAT(MODEL_UPPER, _NX)
#define NPARAM CAT(MODEL_UPPER, _NPARAM)
#define NWHEEL CAT(MODEL_UPPER, _NWHEEL)

static void print(const char *label, const REAL *v, int n)
{
    int i;
    printf("%s", label);
    for (i = 0; i < n; ++i) printf(" %.9e", (double)v[i]);
    printf("\n");
}

static void rk4(const REAL x[], const REAL tau[], const PARAMS *p, REAL dt, REAL out[])
{
    REAL k1[NX], k2[NX], k3[NX], k4[NX], y[NX];
    const REAL half = (REAL)0.5, sixth = (REAL)1 / (REAL)6;
    int i;
    FN(rhs)(x, tau, p, k1);
    for (i = 0; i < NX; ++i) y[i] = x[i] + half * dt * k1[i];
    FN(rhs)(y, tau, p, k2);
    for (i = 0; i < NX; ++i) y[i] = x[i] + half * dt * k2[i];
    FN(rhs)(y, tau, p, k3);
    for (i = 0; i < NX; ++i) y[i] = x[i] + dt * k3[i];
    FN(rhs)(y, tau, p, k4);
    for (i = 0; i < NX; ++i) out[i] = x[i] + dt * sixth * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

int main(void)
{
    PARAMS p;
    REAL x[NX] = {0}, tau[NTAU], xdot[NX], nudot[NNU];
    REAL lambda[NC], F[2 * NWHEEL], N[NWHEEL], tau_id[NTAU], dphi[NWHEEL], nu[NNU];
    REAL Jx[NX * NX], Jtau[NX * NTAU], Jp[NX * NPARAM];
    const REAL dt = (REAL)0.001;
    int i, step;

    FN(params_default)(&p);
    /* Constant torques of different sizes, so that the robot turns as it goes. */
    for (i = 0; i < NTAU; ++i) tau[i] = (REAL)(1 + i);
    for (step = 0; step < 1000; ++step) {
        REAL next[NX];
        rk4(x, tau, &p, dt, next);
        for (i = 0; i < NX; ++i) x[i] = next[i];
    }
    print("state", x, NX);

    /* The fixed state: multiples of 1/8, the same in float and double. */
    for (i = 0; i < NX; ++i) x[i] = (REAL)0.125 * (REAL)((i * 3) % 11) - (REAL)0.5;
    FN(rhs)(x, tau, &p, xdot);
    for (i = 0; i < NNU; ++i) nudot[i] = xdot[NQ + i];
    print("rhs", xdot, NX);
    FN(constraint_forces)(x, tau, &p, lambda);
    print("constraint_forces", lambda, NC);
    FN(contact_forces)(x, tau, &p, F);
    print("contact_forces", F, 2 * NWHEEL);
    FN(normal_loads)(x, nudot, &p, N);
    print("normal_loads", N, NWHEEL);
    FN(inverse_dynamics)(x, nudot, &p, tau_id);
    print("inverse_dynamics", tau_id, NTAU);
    FN(rhs_jacobian)(x, tau, &p, Jx, Jtau);
    print("rhs_jacobian_x", Jx, NX * NX);
    print("rhs_jacobian_tau", Jtau, NX * NTAU);
    FN(rhs_param_jacobian)(x, tau, &p, Jp);
    print("rhs_param_jacobian", Jp, NX * NPARAM);
    FN(wheel_speeds)(x, &p, dphi);
    print("wheel_speeds", dphi, NWHEEL);
    FN(odometry)(x, dphi, &p, nu);
    print("odometry", nu, NNU);
    printf("done\n");
    return 0;
}
