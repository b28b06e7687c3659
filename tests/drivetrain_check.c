/* drivetrain_check.c: the generated C of tests/drivetrain/motor_drive.toml
 * (two wheels on DC gearmotors with friction) against closed forms and an
 * energy balance kept by this file alone, from the model's parameters.
 *
 *   drivetrain_check steady U   straight run at constant voltage U on both
 *                               motors, Coulomb friction off: prints the
 *                               closed-form figures and the generated ones
 *   drivetrain_check energy U1 U2 [planted]
 *                               turning run from rest with all friction on:
 *                               prints |T - T(0) - (W_el - W_R - W_f)| / max T;
 *                               "planted" counts the rotors' energy here, for
 *                               the variant whose M lacks them
 *
 * The shell test (tests/drivetrain.sh) holds the figures to their bounds. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "motor_drive.h"

#define NQ MOTOR_DRIVE_NQ
#define NX MOTOR_DRIVE_NX
#define NT MOTOR_DRIVE_NTAU
#define NW MOTOR_DRIVE_NWHEEL

typedef struct {
    double x[NX], w[3]; /* state; W_el, W_R, W_f */
} aug;

/* The wheels end q; wheel k's motor is input k (both wheels are driven). */
static double wheel_rate(const double xdot[], int k) { return xdot[NQ - NW + k]; }

static void deriv(const aug *a, const double u[], const motor_drive_params *p, aug *d)
{
    int k;
    motor_drive_rhs(a->x, u, p, d->x);
    d->w[0] = d->w[1] = d->w[2] = 0.0;
    for (k = 0; k < NW; k++) {
        double om = wheel_rate(d->x, k);
        double i = (u[k] - p->k_e * p->n * om) / p->R_a;
        d->w[0] += u[k] * i;
        d->w[1] += p->R_a * i * i;
        d->w[2] += p->b_w * om * om + p->c_w * om * om / sqrt(om * om + p->s_w * p->s_w);
    }
}

static void rk4(aug *a, const double u[], const motor_drive_params *p, double h)
{
    aug k1, k2, k3, k4, t;
    int i;
    deriv(a, u, p, &k1);
    for (i = 0; i < NX; i++) t.x[i] = a->x[i] + 0.5 * h * k1.x[i];
    deriv(&t, u, p, &k2);
    for (i = 0; i < NX; i++) t.x[i] = a->x[i] + 0.5 * h * k2.x[i];
    deriv(&t, u, p, &k3);
    for (i = 0; i < NX; i++) t.x[i] = a->x[i] + h * k3.x[i];
    deriv(&t, u, p, &k4);
    for (i = 0; i < NX; i++) a->x[i] += h / 6.0 * (k1.x[i] + 2 * k2.x[i] + 2 * k3.x[i] + k4.x[i]);
    for (i = 0; i < 3; i++) a->w[i] += h / 6.0 * (k1.w[i] + 2 * k2.w[i] + 2 * k3.w[i] + k4.w[i]);
}

/* Straight at voltage U: v' H_vv = 2 (n k_t/R) U / r - 2 (n^2 k_t k_e/R + b) v / r^2,
 * H_vv = m_c + 2 m_w + 2 (I_w + n^2 J_m) / r^2, so the wheels settle at
 * omega = n k_t U / (n^2 k_t k_e + R b) with time constant tau_m. */
static int steady(double U, motor_drive_params *p)
{
    double n = p->n, r = p->r;
    double c = 2.0 * (n * n * p->k_t * p->k_e / p->R_a + p->b_w) / (r * r);
    double H = p->m_c + 2.0 * p->m_w + 2.0 * (p->I_w + n * n * p->J_m) / (r * r);
    double omega = n * p->k_t * U / (n * n * p->k_t * p->k_e + p->R_a * p->b_w), vss = omega * r, tau_m = H / c;
    double x[NX] = {0}, xd[NX], u[NT], Jx[NX * NX], Jt[NX * NT], nudot[MOTOR_DRIVE_NNU] = {0}, inv[NT];
    double worst = 0.0, h = tau_m / 400.0;
    aug a;
    int k, s;
    p->c_w = 0.0; /* the closed form is for viscous friction */
    for (k = 0; k < NT; k++) u[k] = U;
    x[NQ] = vss;
    motor_drive_rhs(x, u, p, xd);
    motor_drive_rhs_jacobian(x, u, p, Jx, Jt);
    motor_drive_inverse_dynamics(x, nudot, p, inv);
    printf("omega_ss %.17g\nwheel_rate_at_ss %.17g\n", omega, wheel_rate(xd, 0));
    printf("vdot_at_ss %.17g\nvdot_scale %.17g\n", xd[NQ], vss / tau_m);
    printf("tau_m %.17g\njacobian_tau_m %.17g\n", tau_m, -1.0 / Jx[NQ * NX + NQ]);
    for (k = 0; k < NT; k++) printf("inverse_voltage_%d %.17g\n", k, inv[k]);
    memset(&a, 0, sizeof a);
    for (s = 1; s <= 1200; s++) {
        double t = s * h, want = vss * (1.0 - exp(-t / tau_m));
        rk4(&a, u, p, h);
        if (fabs(a.x[NQ] - want) > worst) worst = fabs(a.x[NQ] - want);
    }
    printf("step_response_error %.17g\nv_ss %.17g\n", worst / vss, vss);
    return 0;
}

static int energy(double U1, double U2, int planted, const motor_drive_params *p)
{
    double u[NT] = {U1, U2}, T0, peak = 0.0, worst = 0.0, h = 1e-3;
    aug a;
    int s, k;
    memset(&a, 0, sizeof a);
    T0 = motor_drive_kinetic_energy(a.x, p);
    for (s = 0; s < 3000; s++) {
        double xd[NX], T;
        rk4(&a, u, p, h);
        T = motor_drive_kinetic_energy(a.x, p);
        if (planted) {
            motor_drive_rhs(a.x, u, p, xd);
            for (k = 0; k < NW; k++) T += 0.5 * p->J_m * p->n * p->n * wheel_rate(xd, k) * wheel_rate(xd, k);
        }
        if (T > peak) peak = T;
        if (fabs(T - T0 - (a.w[0] - a.w[1] - a.w[2])) > worst) worst = fabs(T - T0 - (a.w[0] - a.w[1] - a.w[2]));
    }
    printf("energy_residual %.17g\npeak_T %.17g\nW_el %.17g\nW_R %.17g\nW_f %.17g\n", worst / peak, peak, a.w[0], a.w[1],
           a.w[2]);
    return 0;
}

int main(int argc, char **argv)
{
    motor_drive_params p;
    motor_drive_params_default(&p);
    /* The balance W_el - W_R = mechanical work holds for SI constants, k_e = k_t. */
    p.k_e = p.k_t;
    if (argc == 3 && strcmp(argv[1], "steady") == 0) return steady(atof(argv[2]), &p);
    if ((argc == 4 || argc == 5) && strcmp(argv[1], "energy") == 0)
        return energy(atof(argv[2]), atof(argv[3]), argc == 5 && strcmp(argv[4], "planted") == 0, &p);
    fprintf(stderr, "usage: drivetrain_check steady U | energy U1 U2 [planted]\n");
    return 2;
}
