/* npy.c: the .npy output (see npy.h). */
#define _POSIX_C_SOURCE 200809L   /* fileno, fstat, pwrite */

#include "npy.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>

#include "csv.h"

enum {
    PREAMBLE = 10,       /* magic (6), version (2), header length (2) */
    ALIGN = 64,          /* NumPy pads the header so that the data start aligned */
    COUNT_WIDTH = 20,    /* digits of the largest unsigned long */
    HEADER_MAX = 65535   /* version 1.0's 16-bit header length */
};

typedef struct header_text {
    char *s;
    size_t n, cap;
} header_text;

static void append(header_text *h, const char *s)
{
    const size_t len = strlen(s);
    if (h->n + len < h->cap)
        memcpy(h->s + h->n, s, len);
    h->n += len;   /* past cap: the caller sees the overflow */
}

static void field(void *ctx, const char *prefix, const char *name)
{
    header_text *h = ctx;
    append(h, "('");
    append(h, prefix);
    append(h, name);
    append(h, "', '<f8'), ");
}

static int write_count(FILE *out, unsigned long rows)
{
    char count[COUNT_WIDTH + 1];
    snprintf(count, sizeof count, "%*lu", COUNT_WIDTH, rows);
    return fwrite(count, 1, COUNT_WIDTH, out) == COUNT_WIDTH ? 0 : -1;
}

int ws_npy_header(FILE *out, ws_npy *w, const ws_model *m, int with_mu)
{
    char *buf = malloc(HEADER_MAX + 1);
    header_text h = { buf, 0, HEADER_MAX + 1 };
    size_t count_at, total;
    unsigned char pre[PREAMBLE] = { 0x93, 'N', 'U', 'M', 'P', 'Y', 1, 0, 0, 0 };
    int status = 0;

    if (!buf)
        return GSL_ENOMEM;

    append(&h, "{'descr': [");
    ws_csv_columns(m, with_mu, field, &h);
    append(&h, "], 'fortran_order': False, 'shape': (");
    count_at = h.n;
    h.n += COUNT_WIDTH;   /* written below by write_count */
    append(&h, ",), }");
    /* Spaces, then a newline, up to the alignment. */
    total = (PREAMBLE + h.n + 1 + ALIGN - 1) / ALIGN * ALIGN;
    if (total - PREAMBLE > HEADER_MAX) {
        free(buf);
        return GSL_EFAILED;
    }
    while (PREAMBLE + h.n + 1 < total)
        append(&h, " ");
    append(&h, "\n");
    pre[8] = (unsigned char)(h.n & 0xff);
    pre[9] = (unsigned char)(h.n >> 8);

    w->shape_at = (long)(PREAMBLE + count_at);
    w->data_at = (long)total;
    w->record = 8L * ws_csv_ncolumns(m, with_mu);
    if (fwrite(pre, 1, PREAMBLE, out) != PREAMBLE || fwrite(buf, 1, count_at, out) != count_at ||
        write_count(out, 0) ||
        fwrite(buf + count_at + COUNT_WIDTH, 1, h.n - count_at - COUNT_WIDTH, out) != h.n - count_at - COUNT_WIDTH ||
        fflush(out) == EOF)
        status = GSL_EFAILED;
    free(buf);
    return status;
}

int ws_npy_row(FILE *out, const ws_npy *w, const ws_model *m, const double p[], const ws_sim_row *row,
               const double *ref, const double *mu)
{
    const int n = ws_csv_ncolumns(m, mu != NULL);
    double v[n];
    unsigned char rec[8 * n];
    ws_csv_values(m, p, row, ref, mu, v);
    /* '<f8' whatever the host's byte order. */
    for (int i = 0; i < n; i++) {
        uint64_t u;
        memcpy(&u, &v[i], sizeof u);
        for (int k = 0; k < 8; k++)
            rec[8 * i + k] = (unsigned char)(u >> (8 * k));
    }
    (void)w;
    return fwrite(rec, 1, sizeof rec, out) != sizeof rec || ferror(out) ? GSL_EFAILED : 0;
}

int ws_npy_finish(FILE *out, const ws_npy *w)
{
    char count[COUNT_WIDTH + 1];
    struct stat st;
    /* The count goes through the descriptor: after a failed flush stdio may
     * still hold records it would try to write again before any seek. The
     * file's size says how many whole records reached it. */
    const int flushed = fflush(out) != EOF;
    if (fstat(fileno(out), &st) || st.st_size < w->data_at)
        return GSL_EFAILED;
    snprintf(count, sizeof count, "%*lu", COUNT_WIDTH, (unsigned long)((st.st_size - w->data_at) / w->record));
    if (pwrite(fileno(out), count, COUNT_WIDTH, w->shape_at) != COUNT_WIDTH || !flushed)
        return GSL_EFAILED;
    return 0;
}

int ws_npy_repair(int fd, const ws_npy *w, unsigned long *records)
{
    char count[COUNT_WIDTH + 1];
    struct stat st;
    unsigned long n;
    if (fstat(fd, &st) || st.st_size < w->data_at)
        return GSL_EFAILED;
    n = (unsigned long)((st.st_size - w->data_at) / w->record);
    snprintf(count, sizeof count, "%*lu", COUNT_WIDTH, n);
    if (pwrite(fd, count, COUNT_WIDTH, w->shape_at) != COUNT_WIDTH ||
        ftruncate(fd, w->data_at + (off_t)n * w->record) != 0)
        return GSL_EFAILED;
    *records = n;
    return 0;
}
