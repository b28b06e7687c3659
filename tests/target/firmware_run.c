/* firmware_run.c: what a firmware does with the generated code, as one
 * program built for the host (double) and for a Cortex-M4 (float,
 * -D<NAME>_REAL_FLOAT), whose outputs tests/target_cortex_m4.sh compares.
 * It integrates rhs with fixed-step RK4 at 1 kHz for 1 s under constant
 * torques from rest, then evaluates every firmware function at a fixed
 * state, exact in float, and prints each result as "label v0 v1 ..." with 9 significant
 * digits. The model comes from -DMODEL=<name> -DMODEL_UPPER=<NAME>
 * -DMODEL_HEADER='"<name>.h"'; its defaults are the parameters. With
 * -DBAKED the same names are those of the baked variant (<name>_baked),
 * whose functions have the defaults folded in and no params argument.
 * -DNO_NORMAL_LOADS and -DNO_INVERSE_DYNAMICS leave out what a model does
 * not have (normal loads need three or more contacts; inverse dynamics
 * inputs that reach every velocity). */
#include <stdio.h>

#include MODEL_HEADER

#define CAT2(a, b) a##b
#define CAT(a, b) CAT2(a, b)
#define FN(name) CAT(MODEL, CAT(_, name))
#define REAL CAT(MODEL, _real)
#define NQ CAT(MODEL_UPPER, _NQ)
#define NNU CAT(MODEL_UPPER, _NNU)
#define NTAU CAT(MODEL_UPPER, _NTAU)
#define NC CAT(MODEL_UPPER, _NC)
#define NX CAT(MODEL_UPPER, _NX)
#define NPARAM CAT(MODEL_UPPER, _NPARAM)
#define NWHEEL CAT(MODEL_UPPER, _NWHEEL)
#define NCASTOR CAT(MODEL_UPPER, _NCASTOR)
#define NSTEER CAT(MODEL_UPPER, _NSTEER)

/* P_ is a call's params argument: none in the baked variant. */
#ifdef BAKED
typedef int params;
#define P_
#define PARAMS_DEFAULT(p) ((void)(p))
#else
typedef CAT(MODEL, _params) params;
#define P_ p,
#define PARAMS_DEFAULT(p) FN(params_default)(p)
#endif

static void print(const char *label, const REAL *v, int n)
{
    int i;
    printf("%s", label);
    for (i = 0; i < n; ++i) printf(" %.9e", (double)v[i]);
    printf("\n");
}

static void rk4(const REAL x[], const REAL tau[], const params *p, REAL dt, REAL out[])
{
    REAL k1[NX], k2[NX], k3[NX], k4[NX], y[NX];
    const REAL half = (REAL)0.5, sixth = (REAL)1 / (REAL)6;
    int i;
    (void)p;
    FN(rhs)(x, tau, P_ k1);
    for (i = 0; i < NX; ++i) y[i] = x[i] + half * dt * k1[i];
    FN(rhs)(y, tau, P_ k2);
    for (i = 0; i < NX; ++i) y[i] = x[i] + half * dt * k2[i];
    FN(rhs)(y, tau, P_ k3);
    for (i = 0; i < NX; ++i) y[i] = x[i] + dt * k3[i];
    FN(rhs)(y, tau, P_ k4);
    for (i = 0; i < NX; ++i) out[i] = x[i] + dt * sixth * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

int main(void)
{
    params pv;
    const params *p = &pv;
    REAL x[NX] = {0}, tau[NTAU], xdot[NX], nudot[NNU];
    REAL lambda[NC], F[2 * NWHEEL], dphi[NWHEEL], nu[NNU];
    REAL measured[NSTEER + NWHEEL];   /* odometry's input: steering rates, then wheel rates */
    REAL Jx[NX * NX], Jtau[NX * NTAU];
    const REAL dt = (REAL)0.001;
    int i, step;

    PARAMS_DEFAULT(&pv);
    /* Constant torques of different sizes, so that the robot turns as it goes. */
    for (i = 0; i < NTAU; ++i) tau[i] = (REAL)(1 + i);
    for (step = 0; step < 1000; ++step) {
        REAL next[NX];
        rk4(x, tau, p, dt, next);
        for (i = 0; i < NX; ++i) x[i] = next[i];
    }
    print("state", x, NX);

    /* The fixed state: multiples of 1/8, the same in float and double. */
    for (i = 0; i < NX; ++i) x[i] = (REAL)0.125 * (REAL)((i * 3) % 11) - (REAL)0.5;
    FN(rhs)(x, tau, P_ xdot);
    for (i = 0; i < NNU; ++i) nudot[i] = xdot[NQ + i];
    (void)nudot;   /* read by normal_loads and inverse_dynamics, when the model has them */
    print("rhs", xdot, NX);
    FN(constraint_forces)(x, tau, P_ lambda);
    print("constraint_forces", lambda, NC);
    FN(contact_forces)(x, tau, P_ F);
    print("contact_forces", F, 2 * NWHEEL);
#ifndef NO_NORMAL_LOADS
    {
        REAL N[NWHEEL];
        FN(normal_loads)(x, nudot, P_ N);
        print("normal_loads", N, NWHEEL);
    }
#endif
#ifndef NO_INVERSE_DYNAMICS
    {
        REAL tau_id[NTAU];
        FN(inverse_dynamics)(x, nudot, P_ tau_id);
        print("inverse_dynamics", tau_id, NTAU);
    }
#endif
    FN(rhs_jacobian)(x, tau, P_ Jx, Jtau);
    print("rhs_jacobian_x", Jx, NX * NX);
    print("rhs_jacobian_tau", Jtau, NX * NTAU);
#ifndef BAKED   /* the baked variant has no parameters to differentiate by */
    {
        REAL Jp[NX * NPARAM];
        FN(rhs_param_jacobian)(x, tau, p, Jp);
        print("rhs_param_jacobian", Jp, NX * NPARAM);
    }
#endif
    FN(wheel_speeds)(x, P_ dphi);
    print("wheel_speeds", dphi, NWHEEL);
    for (i = 0; i < NSTEER; ++i) measured[i] = xdot[3 + NCASTOR + i];
    for (i = 0; i < NWHEEL; ++i) measured[NSTEER + i] = dphi[i];
    FN(odometry)(x, measured, P_ nu);
    print("odometry", nu, NNU);
    printf("done\n");
    return 0;
}
