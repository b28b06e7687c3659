/* footprint.c: the robot's outline, wheels and mass centre (see footprint.h). */
#include "footprint.h"

#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>

#include "line_buf.h"

/* Points around each hull point: an octagon approximates the padding disc. */
enum { PAD_POINTS = 8 };

static double cross(const double *o, const double *a, const double *b)
{
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

static int by_x_then_y(const void *pa, const void *pb)
{
    const double *a = pa, *b = pb;
    if (a[0] != b[0])
        return a[0] < b[0] ? -1 : 1;
    return (a[1] > b[1]) - (a[1] < b[1]);
}

/* Andrew's monotone chain: the convex hull of pts[2 n] (sorted in place)
 * into hull[2 (n + 1)], counter-clockwise; returns its vertex count. */
static int convex_hull(double *pts, int n, double *hull)
{
    int i, k = 0, lower;
    qsort(pts, (size_t)n, 2 * sizeof(double), by_x_then_y);
    for (i = 0; i < n; i++) {
        while (k >= 2 && cross(hull + 2 * (k - 2), hull + 2 * (k - 1), pts + 2 * i) <= 0)
            k--;
        hull[2 * k] = pts[2 * i];
        hull[2 * k + 1] = pts[2 * i + 1];
        k++;
    }
    lower = k + 1;
    for (i = n - 2; i >= 0; i--) {
        while (k >= lower && cross(hull + 2 * (k - 2), hull + 2 * (k - 1), pts + 2 * i) <= 0)
            k--;
        hull[2 * k] = pts[2 * i];
        hull[2 * k + 1] = pts[2 * i + 1];
        k++;
    }
    return k - 1;   /* the last point repeats the first */
}

int ws_footprint_init(ws_footprint *f, const ws_model *m, const double p[])
{
    const int nw = m->nwheel;
    double *pts, pad = 0.0;
    int w, j, n = 0;

    f->m = m;
    f->p = p;
    f->nhull = 0;
    f->hull = f->geo = f->M = f->beta = NULL;
    if (!m->wheel_geometry || nw < 1)
        return GSL_EINVAL;
    f->geo = malloc(sizeof(double) * (size_t)(WS_WHEEL_NGEO * nw));
    f->M = malloc(sizeof(double) * (size_t)(m->nq * m->nq));
    f->beta = malloc(sizeof(double) * (size_t)(m->nsteerable > 0 ? m->nsteerable : 1));
    /* Up to two points per wheel, each padded by PAD_POINTS. */
    pts = malloc(sizeof(double) * (size_t)(2 * 2 * nw * PAD_POINTS));
    f->hull = malloc(sizeof(double) * (size_t)(2 * (2 * nw * PAD_POINTS + 1)));
    if (!f->geo || !f->M || !f->beta || !pts || !f->hull) {
        free(pts);
        ws_footprint_free(f);
        return GSL_ENOMEM;
    }
    m->wheel_geometry(p, f->geo);
    for (w = 0; w < nw; w++)
        pad = fmax(pad, 0.5 * fabs(f->geo[WS_WHEEL_NGEO * w + WS_WHEEL_RADIUS]));
    for (w = 0; w < nw; w++) {
        const double *g = f->geo + WS_WHEEL_NGEO * w;
        /* A fixed wheel's bar is part of the body; a steered one swings, so
         * only its steering axis is. */
        static const double fixed_ends[] = { -1.0, 1.0 }, axis_only[] = { 0.0 };
        const int steered = m->wheel_steer_q1[w] != 0 || m->wheel_steerable1[w] != 0;
        const double *ends = steered ? axis_only : fixed_ends;
        const double r = g[WS_WHEEL_RADIUS], dx = -sin(g[WS_WHEEL_ANGLE]), dy = cos(g[WS_WHEEL_ANGLE]);
        int e;
        for (e = 0; e < (steered ? 1 : 2); e++)
            for (j = 0; j < PAD_POINTS; j++) {
                const double a = 6.283185307179586 * j / PAD_POINTS;   /* 2 pi j / n */
                pts[2 * n] = g[WS_WHEEL_X] + ends[e] * r * dx + pad * cos(a);
                pts[2 * n + 1] = g[WS_WHEEL_Y] + ends[e] * r * dy + pad * sin(a);
                n++;
            }
    }
    f->nhull = convex_hull(pts, n, f->hull);
    free(pts);
    return 0;
}

void ws_footprint_free(ws_footprint *f)
{
    free(f->hull);
    free(f->geo);
    free(f->M);
    free(f->beta);
    f->hull = f->geo = f->M = f->beta = NULL;
    f->nhull = 0;
}

int ws_footprint_header(FILE *out, const ws_footprint *f)
{
    fprintf(out, "# wheelsim footprint: model %s, source %s, %d wheels\n", f->m->name, f->m->source,
            f->m->nwheel);
    fputs("t,part,name,x1,y1,x2,y2\n", out);
    return fflush(out) == EOF || ferror(out) ? GSL_EFAILED : 0;
}

/* The body-frame point b in the world frame of pose q = (x, y, theta). */
static void to_world(const double q[], const double b[2], double w[2])
{
    const double c = cos(q[2]), s = sin(q[2]);
    w[0] = q[0] + c * b[0] - s * b[1];
    w[1] = q[1] + s * b[0] + c * b[1];
}

/* Write errors stay on the stream, where ws_footprint_block's ferror sees them. */
static void segment(FILE *out, double t, const char *part, const char *name, const double a[2],
                    const double b[2])
{
    ws_line l;
    ws_line_start(&l, out);
    ws_line_num(&l, t);
    ws_line_str(&l, part);
    ws_line_str(&l, name);
    ws_line_num(&l, a[0]);
    ws_line_num(&l, a[1]);
    ws_line_num(&l, b[0]);
    ws_line_num(&l, b[1]);
    (void)ws_line_end(&l, 0);
}

int ws_footprint_block(FILE *out, ws_footprint *f, double t, const double q[], int first, int flush)
{
    const ws_model *m = f->m;
    const int nq = m->nq;
    double a[2], b[2];
    int k, w;

    if (!first)
        fputc('\n', out);
    for (k = 0; k < f->nhull; k++) {
        to_world(q, f->hull + 2 * k, a);
        to_world(q, f->hull + 2 * ((k + 1) % f->nhull), b);
        segment(out, t, "outline", "platform", a, b);
    }
    if (m->nsteerable > 0)
        m->steering_angles(q, f->p, f->beta);
    for (w = 0; w < m->nwheel; w++) {
        const double *g = f->geo + WS_WHEEL_NGEO * w;
        const int sq = m->wheel_steer_q1[w], sb = m->wheel_steerable1[w];
        /* A castor turns by its q entry, a steerable wheel by its beta(sigma). */
        const double ang = g[WS_WHEEL_ANGLE] + (sq ? q[sq - 1] : sb ? f->beta[sb - 1] : 0.0);
        const double r = g[WS_WHEEL_RADIUS], d = g[WS_WHEEL_OFFSET];
        /* The wheel centre: the axis plus d (sin, -cos) of the wheel angle. */
        const double cx = g[WS_WHEEL_X] + d * sin(ang), cy = g[WS_WHEEL_Y] - d * cos(ang);
        const double e1[2] = { cx + r * sin(ang), cy - r * cos(ang) };
        const double e2[2] = { cx - r * sin(ang), cy + r * cos(ang) };
        to_world(q, e1, a);
        to_world(q, e2, b);
        segment(out, t, "wheel", m->wheel_names[w], a, b);
    }
    /* T's cross terms between the position and theta are m times the world
     * offset of the mass centre turned by 90 degrees: M[x,theta] =
     * -m (rx sin + ry cos) and M[y,theta] = m (rx cos - ry sin) of theta. */
    m->mass_matrix(q, f->p, f->M);
    if (f->M[0] > 0.0) {
        a[0] = q[0] + f->M[nq + 2] / f->M[0];
        a[1] = q[1] - f->M[2] / f->M[0];
        segment(out, t, "com", "mass_centre", a, a);
    }
    return (flush && fflush(out) == EOF) || ferror(out) ? GSL_EFAILED : 0;
}
