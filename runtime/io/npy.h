/* npy.h: the simulation's rows as a NumPy .npy file (format version 1.0),
 * for runs too long for text.
 *
 * One record per output row, of a structured dtype whose fields are the CSV
 * columns (csv.h), in the same order and under the same names, each '<f8'
 * (little-endian double): numpy.load(path)['x'] is the x column. The shape
 * in the header is the number of rows; it is written in a fixed-width field
 * and rewritten by ws_npy_finish, so the file must be a regular file. Rows
 * are not flushed one by one (stdio buffers them); ws_npy_finish flushes and
 * writes the count, after a successful run and after a failed one, so the
 * rows written so far are kept and the shape counts them. */
#ifndef WS_NPY_H
#define WS_NPY_H

#include <stdio.h>

#include "sim.h"
#include "wheel_model.h"

typedef struct ws_npy {
    long shape_at;        /* file offset of the shape's fixed-width count */
    long data_at;         /* file offset of the first record */
    long record;          /* bytes per record */
} ws_npy;

/* Write the header (shape 0). Returns 0, GSL_ENOMEM, or GSL_EFAILED on a
 * write error or a header that does not fit version 1.0 (65535 bytes:
 * thousands of columns). */
int ws_npy_header(FILE *out, ws_npy *w, const ws_model *m, int with_mu);

/* Append one record; arguments as for ws_csv_row. Returns 0, or GSL_EFAILED
 * on a write error. */
int ws_npy_row(FILE *out, const ws_npy *w, const ws_model *m, const double p[], const ws_sim_row *row,
               const double *ref, const double *mu);

/* Flush the stream and rewrite the shape with the number of whole records
 * in the file (after a write error, those that reached it). Returns 0, or
 * GSL_EFAILED (errno says why; ESPIPE on a pipe); the shape is rewritten
 * even when flushing the last records failed. */
int ws_npy_finish(FILE *out, const ws_npy *w);

/* After a write error, through fd once the stream is closed: cut the file
 * after its last whole record and rewrite the shape to count them, into
 * *records. Returns 0, or GSL_EFAILED (errno; the header itself is not
 * whole when the file is shorter than it). */
int ws_npy_repair(int fd, const ws_npy *w, unsigned long *records);

#endif
