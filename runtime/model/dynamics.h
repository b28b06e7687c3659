/* dynamics.h: one evaluation of a model's reduced dynamics at a state,
 * shared by the plant and a computed-torque law at the same parameters,
 * and the two solves built on it. */
#ifndef WS_DYNAMICS_H
#define WS_DYNAMICS_H

#include "wheel_model.h"

/* The most velocities and inputs the fixed-size solves below handle. */
#define WS_DYN_MAX_NU 8
#define WS_DYN_MAX_TAU 16

/* What the solves need of H and E where the model's descriptor says they do
 * not depend on the state (reduced_mass_constant, input_map_constant), made
 * at most once per parameter vector instead of at every evaluation: H^-1
 * (by L D L^T, which also checks that H is positive definite), H^-1 E where
 * both are constant, and E^+ (by ws_computed_torque's own solve) where E is
 * constant and not 2 x 2 beside a varying H (Cramer's rule at every
 * evaluation costs less than the cache's parameter check). A solve is then
 * a product: no chain of substitutions at every evaluation. Forming H^-1
 * can cost up to cond(H) of the L D L^T solve's accuracy: exact for the
 * diagonal H of the models that have a constant one, and within
 * test_dynamics' componentwise bound on every model. p holds the
 * parameters they were made at; ws_dynamics_cache_at makes them anew for
 * other parameters, so none is used at parameters it was not made at. */
typedef struct ws_dynamics_cache {
    double *p;         /* nparam, the owner's storage (not the parameters' own) */
    int made;          /* p and the parts below are set */
    int h_const, e_const; /* which of the parts below it holds */
    int h_ok, e_ok;    /* H positive definite, E of full row rank */
    double H_inv[WS_DYN_MAX_NU * WS_DYN_MAX_NU];     /* nnu x nnu */
    double H_inv_E[WS_DYN_MAX_NU * WS_DYN_MAX_TAU];  /* nnu x ntau, row-major */
    double E_plus[WS_DYN_MAX_TAU * WS_DYN_MAX_NU];   /* ntau x nnu, row-major */
} ws_dynamics_cache;

/* An empty cache whose parameters live in p_store[nparam]. */
void ws_dynamics_cache_init(ws_dynamics_cache *c, double p_store[]);

/* Whether a cache keeps anything for m (else ws_dynamics_cache_at returns
 * NULL, and a caller may skip it). */
int ws_dynamics_cacheable(const ws_model *m);

/* c with its parts made for m at the parameters p[nparam], from H and E as
 * the dynamics function gave them there (at any state): remade when p
 * differs from the parameters they were made at, else kept. Returns c, or
 * NULL where m's H and E both depend on the state (nothing to keep). */
ws_dynamics_cache *ws_dynamics_cache_at(ws_dynamics_cache *c, const ws_model *m, const double p[], const double H[],
                                        const double E[]);

/* H nudot + h = E tau and qdot = S nu at one state and the parameters p it
 * was evaluated at (the model's dynamics function fills the arrays); cache
 * is NULL, or what ws_dynamics_cache_at returned for these p, H and E. */
typedef struct ws_dynamics {
    const double *p;   /* nparam */
    const double *H;   /* nnu x nnu, row-major */
    const double *h;   /* nnu */
    const double *E;   /* nnu x ntau, row-major */
    const double *qdot; /* nq */
    const ws_dynamics_cache *cache;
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

/* ws_computed_torque on d's H, h and E, with d's cached E^+ where E does
 * not depend on the state. ws_dynamics_nudot likewise uses d's cached H^-1
 * where H does not. */
int ws_dynamics_torque(const ws_model *m, const ws_dynamics *d, const double a[], double tau[]);

#endif
