/* batch_bench.c: the C side of benchmark 6, a model's rhs over a batch of
 * states in one loop through the descriptor, as wheeldyn's batch call runs
 * it (one tau and one parameter vector for all states).
 *
 *   batch_bench MODEL STATES TAU REPS
 *
 * STATES is a file of raw doubles, n states of nx each; TAU is comma-separated.
 * Prints "ns_per_state MEDIAN" over REPS timed passes, after one untimed. */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "wheel_model.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
    const ws_model *m = NULL;
    double *x, *xdot, *p, tau[64], t[101], sum = 0;
    long n, i, nx, k;
    int r, reps, j;
    FILE *f;
    char *s;
    for (j = 0; argc == 5 && ws_models[j]; j++)
        if (!strcmp(ws_models[j]->name, argv[1]))
            m = ws_models[j];
    reps = argc == 5 ? atoi(argv[4]) : 0;
    if (!m || reps < 1 || reps > 100 || m->ntau > 64 || !(f = fopen(argv[2], "rb"))) {
        fprintf(stderr, "usage: batch_bench MODEL STATES TAU REPS (1 to 100)\n");
        return 2;
    }
    nx = m->nq + m->nnu;
    fseek(f, 0, SEEK_END);
    n = ftell(f) / (long)sizeof(double) / nx;
    rewind(f);
    x = malloc(sizeof(double) * (size_t)(n * nx));
    xdot = malloc(sizeof(double) * (size_t)(n * nx));
    p = malloc(sizeof(double) * (size_t)(m->nparam + 1));
    if (!x || !xdot || !p || fread(x, sizeof(double), (size_t)(n * nx), f) != (size_t)(n * nx)) {
        free(x);
        free(xdot);
        free(p);
        fclose(f);
        return 2;
    }
    fclose(f);
    for (s = argv[3], j = 0; j < m->ntau; j++, s = strchr(s, ',') ? strchr(s, ',') + 1 : s)
        tau[j] = strtod(s, NULL);
    m->params_default(p);
    for (r = 0; r <= reps; r++) {
        const double t0 = now();
        for (i = 0; i < n; i++)
            m->rhs(x + i * nx, tau, p, xdot + i * nx);
        t[r] = (now() - t0) / (double)n;
    }
    for (k = 0; k < n * nx; k++)   /* keeps the results live */
        sum += xdot[k];
    qsort(t + 1, (size_t)reps, sizeof t[0], cmp);
    printf("ns_per_state %.6g\nchecksum %.17g\n", 1e9 * t[1 + reps / 2], sum);
    free(x);
    free(xdot);
    free(p);
    return 0;
}
