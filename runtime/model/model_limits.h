/* model_limits.h: the limits a model's numbers are held to, one statement
 * for the runtime's checks and the generator's (plain C, for both). */
#ifndef WS_MODEL_LIMITS_H
#define WS_MODEL_LIMITS_H

/* No physical quantity in SI units is that large: a model's value beyond
 * it in size is absurd. */
#define WS_MODEL_ABSURD 1e12

/* A matrix is numerically singular where a pivot falls below this fraction
 * of its largest (diagonal) entry: that ratio bounds its condition number
 * from below, and past 1e12 (in the model's SI units; real robots sit near
 * 1e2) a solve keeps fewer than 4 of a double's 16 digits. The reduced
 * mass matrix H must pass it to be positive definite. */
#define WS_MODEL_PIVOT_TOL 1e-12

/* A start lies on the model's singular set where a condition falls below
 * this fraction of its value with every angle 0 (nonzero, or wheelgen
 * refuses the model): about 1e-9 rad from the set, S's entries grow past a
 * billion times their size. */
#define WS_MODEL_SINGULAR_TOL 1e-9

#endif
