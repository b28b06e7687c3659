/* plan_path.c: the flat planner's path (see plan_path.h). */
#include "plan_path.h"

void ws_plan_path_init(ws_plan *pl, const double ci[2], const double cf[2], const double fi[2],
                       const double ff[2], double k)
{
    int i;
    for (i = 0; i < 2; i++) {
        const double p0 = ci[i], p1 = cf[i], v0 = k * fi[i], v1 = k * ff[i];
        pl->p_i[i] = p0;
        pl->p_f[i] = p1;
        pl->a[i] = v1 - 3.0 * p1;
        pl->b[i] = v0 + 3.0 * p0;
        /* p0 h0 + v0 h1 + v1 h4 + p1 h5 of the quintic Hermite basis without
         * its second-derivative terms, in powers of s. */
        pl->quintic[i][0] = p0;
        pl->quintic[i][1] = v0;
        pl->quintic[i][2] = 0.0;
        pl->quintic[i][3] = 10.0 * (p1 - p0) - 6.0 * v0 - 4.0 * v1;
        pl->quintic[i][4] = 15.0 * (p0 - p1) + 8.0 * v0 + 7.0 * v1;
        pl->quintic[i][5] = 6.0 * (p1 - p0) - 3.0 * (v0 + v1);
    }
}

static void cubic(const ws_plan *pl, int i, double s, double d[5])
{
    const double pf = pl->p_f[i], pi = pl->p_i[i], a = pl->a[i], b = pl->b[i];
    const double s1 = s - 1.0;
    d[0] = s * s * s * pf - s1 * s1 * s1 * pi + a * s * s * s1 + b * s * s1 * s1;
    d[1] = 3.0 * s * s * pf - 3.0 * s1 * s1 * pi + a * (3.0 * s * s - 2.0 * s)
         + b * (3.0 * s * s - 4.0 * s + 1.0);
    d[2] = 6.0 * s * pf - 6.0 * s1 * pi + a * (6.0 * s - 2.0) + b * (6.0 * s - 4.0);
    d[3] = 6.0 * (pf - pi + a + b);
    d[4] = 0.0;
}

static void quintic(const ws_plan *pl, int i, double s, double d[5])
{
    const double *c = pl->quintic[i];
    d[0] = c[0] + s * (c[1] + s * (c[2] + s * (c[3] + s * (c[4] + s * c[5]))));
    d[1] = c[1] + s * (2.0 * c[2] + s * (3.0 * c[3] + s * (4.0 * c[4] + s * 5.0 * c[5])));
    d[2] = 2.0 * c[2] + s * (6.0 * c[3] + s * (12.0 * c[4] + s * 20.0 * c[5]));
    d[3] = 6.0 * c[3] + s * (24.0 * c[4] + s * 60.0 * c[5]);
    d[4] = 24.0 * c[4] + s * 120.0 * c[5];
}

void ws_plan_path(const ws_plan *pl, int i, double s, double d[5])
{
    if (pl->straight_ends)
        quintic(pl, i, s, d);
    else
        cubic(pl, i, s, d);
}
