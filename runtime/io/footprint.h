/* footprint.h: the robot's footprint in the world frame, for figures.
 *
 * A footprint file starts with two lines,
 *   # wheelsim footprint: model NAME, source FILE, N wheels
 *   t,part,name,x1,y1,x2,y2
 * and then holds one block per output row, blocks separated by one blank
 * line (as gnuplot reads blocks). Each line of a block is a segment from
 * (x1, y1) to (x2, y2) in the world frame, in m:
 *   outline,platform   one edge of the platform outline (closed polygon);
 *   wheel,NAME         one line per wheel, in model order: a bar of length
 *                      2r through the wheel centre along its rolling
 *                      direction, with a castor's or steered wheel's
 *                      steering angle from q;
 *   com,mass_centre    the mass centre of the whole robot, wheels included
 *                      (a segment of length 0).
 * The outline is fixed to the body: the convex hull of each fixed wheel's
 * bar and each steering axis, padded by half the largest wheel radius, so
 * that a robot whose wheels sit on one line still gets an area. */
#ifndef WS_FOOTPRINT_H
#define WS_FOOTPRINT_H

#include <stdio.h>

#include "wheel_model.h"

typedef struct ws_footprint {
    const ws_model *m;
    const double *p;    /* nparam, the plant's, kept by the caller */
    int nhull;
    double *hull;       /* 2 nhull: outline vertices in the body frame, counter-clockwise */
    double *geo;        /* WS_WHEEL_NGEO nwheel: wheel_geometry(p) */
    double *M;          /* nq nq: mass matrix scratch */
    double *beta;       /* nsteerable: steering_angles(q) scratch */
} ws_footprint;

/* Prepare the footprint of model m at parameters p. Returns 0, GSL_EINVAL
 * when the model has no wheel geometry, or GSL_ENOMEM. */
int ws_footprint_init(ws_footprint *f, const ws_model *m, const double p[]);
void ws_footprint_free(ws_footprint *f);

/* Write the two header lines. Returns 0, or GSL_EFAILED on a write error. */
int ws_footprint_header(FILE *out, const ws_footprint *f);

/* Write the block of time t at the coordinates q[nq], preceded by a blank
 * line unless it is the first, and fflush the stream if flush. Returns 0,
 * or GSL_EFAILED on a write error. */
int ws_footprint_block(FILE *out, ws_footprint *f, double t, const double q[], int first, int flush);

#endif
