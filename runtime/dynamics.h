/* dynamics.h: one evaluation of a model's reduced dynamics at a state,
 * shared by the plant and a computed-torque law at the same parameters,
 * and the two solves built on it. */
#ifndef WS_DYNAMICS_H
#define WS_DYNAMICS_H

#include "wheel_model.h"

/* The most velocities and inputs the fixed-size solves below handle. */
#define WS_DYN_MAX_NU 8
#define WS_DYN_MAX_TAU 16

/* The factors of H and E that the model's descriptor says do not depend on
 * the state (reduced_mass_constant, input_map_constant), made at most once
 * per parameter vector instead of at every evaluation: H's L D L^T, and E's
 * LU where it is square or E E^T's L D L^T where it is wide. p holds the
 * parameters they were made at; a solve at other parameters makes them
 * anew, so none is ever used at parameters it was not made at. */
typedef struct ws_dynamics_cache {
    double *p;         /* nparam, the owner's storage (not the parameters' own) */
    int made;          /* p and the factors below are set */
    int h_ok, e_ok;    /* H positive definite, E of full row rank */
    double H[WS_DYN_MAX_NU * WS_DYN_MAX_NU];
    double E[WS_DYN_MAX_NU * WS_DYN_MAX_NU];
    int piv[WS_DYN_MAX_NU];
} ws_dynamics_cache;

/* An empty cache whose parameters live in p_store[nparam]. */
void ws_dynamics_cache_init(ws_dynamics_cache *c, double p_store[]);

/* H nudot + h = E tau and qdot = S nu at one state and the parameters p it
 * was evaluated at (the model's dynamics function fills the arrays); cache,
 * when not NULL, keeps the factors of the state-independent parts. */
typedef struct ws_dynamics {
    const double *p;   /* nparam */
    const double *H;   /* nnu x nnu, row-major */
    const double *h;   /* nnu */
    const double *E;   /* nnu x ntau, row-major */
    const double *qdot; /* nq */
    ws_dynamics_cache *cache;
} ws_dynamics;

/* Whether d, when not NULL, was evaluated at the parameters p[nparam] of m:
 * then a torque law at p may use it instead of evaluating its own. */
int ws_dynamics_at(const ws_dynamics *d, const ws_model *m, const double p[]);

/* nudot = H^-1 (E tau - h) into nudot[nnu]. Returns 0, or -1 when H is not
 * finite or not positive definite to working precision (definite.h). */
int ws_dynamics_nudot(const ws_model *m, const ws_dynamics *d, const double tau[], double nudot[]);

/* G = E E^T (n x n) for E of n x nt, row-major. */
void ws_dynamics_gram(int n, int nt, const double E[], double G[]);

/* The computed torque tau = E^+ (H a + h) for the acceleration a[nnu]:
 * E^-1 where E is square (LU with partial pivoting), and the least-norm
 * E^T (E E^T)^-1 where the robot is over-actuated (ntau > nnu). Returns 0,
 * GSL_ESING when E (or E E^T) is numerically singular, GSL_EINVAL for
 * fewer inputs than velocities or sizes over the limits above. */
int ws_computed_torque(int nnu, int ntau, const double H[], const double h[], const double E[],
                       const double a[], double tau[]);

/* ws_computed_torque on d's H, h and E, with the cached factors of E where
 * E does not depend on the state. */
int ws_dynamics_torque(const ws_model *m, const ws_dynamics *d, const double a[], double tau[]);

#endif
