/* replay.h: an input history read from CSV, replayed as a torque law.
 *
 * The file's first line names its columns: `t` and one column per input,
 * named as the model names its inputs (tau_names), in any order; other
 * columns are ignored, so wheelsim's own output replays as it is. Every
 * further line holds one number per column. Times start at 0 and increase
 * strictly. Between rows the torque is interpolated linearly, or held from
 * the row at or before t (zero-order hold); past the last row the last
 * torques are held. When the header also names every state column of the
 * model (wheelsim's own CSV does), the first row's state is the state the
 * logged run started from. A line is read whole or refused: a read error,
 * a NUL byte or a line beyond any log's width is an error, never an end of
 * file. */
#ifndef WS_REPLAY_H
#define WS_REPLAY_H

#include <stddef.h>
#include <stdio.h>

#include "dynamics.h"
#include "torque_law.h"
#include "wheel_model.h"

typedef struct ws_replay {
    int ntau;
    long nrow;
    int hold;          /* 1: zero-order hold; 0: linear */
    double *t;         /* nrow */
    double *tau;       /* nrow x ntau, in the model's input order */
    int has_state;     /* the file has every state column */
    double *x0;        /* nq + nnu: the first row's state, if has_state */
} ws_replay;

/* Read the history for model m from f. Returns 0, or -1 with one line in
 * err, "line N: what is wrong" (or without the line where none applies);
 * *r then holds nothing to free. */
int ws_replay_load(ws_replay *r, const ws_model *m, FILE *f, int hold, char *err, size_t errlen);

/* The last row's time. */
double ws_replay_end(const ws_replay *r);

void ws_replay_free(ws_replay *r);

/* The torque law that replays *r (torque_law.h), taking over its arrays:
 * *r then holds nothing to free. The law breaks at every row's time, where
 * the torque jumps (held) or its slope does (linear), and is constant
 * between them under the hold; it has no reference. Returns 0, or
 * GSL_ENOMEM with *r unchanged. */
int ws_replay_law(ws_torque_law *law, ws_replay *r);

#endif
