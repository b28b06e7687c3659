/* replay.c: read and interpolate a logged input history (see replay.h). */
#define _POSIX_C_SOURCE 200809L   /* getline */
#include "replay.h"
#include "message.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>

/* Upper bound on columns: more is not a log anyone wrote by hand or tool. */
#define MAX_COLUMNS 4096

/* Split line (modified in place) at commas into at most max fields. Returns
 * the field count, or max + 1 when there are more. */
static int split(char *line, char **field, int max)
{
    int n = 0;
    char *s = line;
    for (;;) {
        char *c = strchr(s, ',');
        if (n == max)
            return max + 1;
        field[n++] = s;
        if (!c)
            return n;
        *c = '\0';
        s = c + 1;
    }
}

static void chomp(char *line)
{
    size_t n = strlen(line);
    while (n > 0 && (line[n - 1] == '\n' || line[n - 1] == '\r'))
        line[--n] = '\0';
}

static int finite_number(const char *s, double *v)
{
    char *stop;
    errno = 0;
    *v = strtod(s, &stop);
    return stop != s && *stop == '\0' && errno != ERANGE && isfinite(*v);
}

/* Where column want sits among ncol, in *col (-1: absent). */
static int find_column(const char *want, char **name, int ncol, int *col, char *err, size_t errlen)
{
    int j;
    *col = -1;
    for (j = 0; j < ncol; j++)
        if (strcmp(name[j], want) == 0) {
            if (*col >= 0)
                return ws_message(err, errlen, "line 1: column '%s' appears twice", want);
            *col = j;
        }
    return 0;
}

/* Where each column sits: col[0] for t, col[1 + k] for input k, then
 * col[1 + ntau + i] for state i (-1 where absent; all or none count). */
static int find_columns(ws_replay *r, const ws_model *m, char **name, int ncol, int *col, char *err,
                        size_t errlen)
{
    const int nx = m->nq + m->nnu;
    int k, found = 0;
    for (k = 0; k <= m->ntau; k++) {
        const char *want = k == 0 ? "t" : m->tau_names[k - 1];
        if (find_column(want, name, ncol, &col[k], err, errlen))
            return -1;
        if (col[k] < 0)
            return ws_message(err, errlen, "line 1: no column '%s' (needs t and one column per input of "
                        "model %s)", want, m->name);
    }
    for (k = 0; k < nx; k++) {
        if (find_column(k < m->nq ? m->q_names[k] : m->nu_names[k - m->nq], name, ncol,
                        &col[1 + m->ntau + k], err, errlen))
            return -1;
        found += col[1 + m->ntau + k] >= 0;
    }
    r->has_state = found == nx;
    return 0;
}

/* Upper bound on a line: MAX_COLUMNS numbers of 30 characters each. A
 * longer one is refused rather than read into ever more memory (/dev/zero
 * has no newline at all). */
#define MAX_LINE (MAX_COLUMNS * 30L)

/* f read in blocks, each line found with memchr: a character at a time
 * took twice the time of getline on a 500 MB log. */
#define BLOCK 65536
typedef struct block_reader {
    FILE *f;
    size_t have, at;   /* bytes in b, and the first not yet taken */
    char b[BLOCK];
} block_reader;

/* Make room for need bytes in *line (*cap), up to MAX_LINE + 1. */
static int room(char **line, size_t *cap, size_t need, long lineno, char *err, size_t errlen)
{
    size_t want = *cap ? *cap : 256;
    char *grown;
    if (need <= *cap)
        return 0;
    if (need > (size_t)MAX_LINE + 1)
        return ws_message(err, errlen, "line %ld: longer than %ld bytes", lineno, MAX_LINE);
    while (want < need)
        want *= 2;
    if (want > (size_t)MAX_LINE + 1)
        want = (size_t)MAX_LINE + 1;
    grown = realloc(*line, want);
    if (!grown)
        return ws_message(err, errlen, "line %ld: out of memory for a line of %lu bytes", lineno,
                          (unsigned long)need);
    *line = grown;
    *cap = want;
    return 0;
}

/* Line lineno into *line (grown as needed, *cap bytes), its newline kept.
 * Returns its length, 0 at the end of the file, or -1 with the message: a
 * read error, a NUL byte, a line too long, no memory for it. */
static long read_line(block_reader *rd, char **line, size_t *cap, long lineno, char *err, size_t errlen)
{
    size_t n = 0;
    for (;;) {
        const char *from, *nl, *nul;
        size_t take;
        if (rd->at == rd->have) {
            errno = 0;
            rd->have = fread(rd->b, 1, BLOCK, rd->f);
            rd->at = 0;
            if (rd->have == 0 && ferror(rd->f))
                return ws_message(err, errlen, "line %ld: read error: %s", lineno,
                                  strerror(errno ? errno : EIO));
            if (rd->have == 0)
                return (long)n;   /* the end, after a last line without a newline */
        }
        from = rd->b + rd->at;
        nl = memchr(from, '\n', rd->have - rd->at);
        take = nl ? (size_t)(nl - from) + 1 : rd->have - rd->at;
        nul = memchr(from, '\0', take);
        if (nul)
            return ws_message(err, errlen, "line %ld: a NUL byte at column %lu (not a text file)", lineno,
                              (unsigned long)(n + (size_t)(nul - from) + 1));
        if (room(line, cap, n + take + 1, lineno, err, errlen))
            return -1;
        memcpy(*line + n, from, take);
        n += take;
        (*line)[n] = '\0';
        rd->at += take;
        if (nl)
            return (long)n;
    }
}

static int grow(ws_replay *r, long *cap)
{
    const long n = *cap ? 2 * *cap : 256;
    double *t = realloc(r->t, sizeof(double) * (size_t)n);
    double *tau;
    if (!t)
        return -1;
    r->t = t;
    tau = realloc(r->tau, sizeof(double) * (size_t)n * (size_t)r->ntau);
    if (!tau)
        return -1;
    r->tau = tau;
    *cap = n;
    return 0;
}

/* The header, line 1: where t and each input are among its ncol columns. */
static int read_header(ws_replay *r, const ws_model *m, char *line, char **field, int *ncol, int *col,
                       char *err, size_t errlen)
{
    *ncol = split(line, field, MAX_COLUMNS);
    if (*ncol > MAX_COLUMNS)
        return ws_message(err, errlen, "line 1: more than %d columns", MAX_COLUMNS);
    return find_columns(r, m, field, *ncol, col, err, errlen);
}

/* A row after the header, appended to *r (cap rows allocated). */
static int read_row(ws_replay *r, const ws_model *m, char *line, long lineno, char **field,
                    int ncol, const int *col, long *cap, char *err, size_t errlen)
{
    int n, k;
    if (line[0] == '\0')
        return ws_message(err, errlen, "line %ld: empty line", lineno);
    n = split(line, field, ncol);
    if (n != ncol)
        return ws_message(err, errlen, "line %ld: %s%d fields, the header has %d", lineno,
                          n > ncol ? "more than " : "", n > ncol ? ncol : n, ncol);
    if (r->nrow == *cap && grow(r, cap))
        return ws_message(err, errlen, "line %ld: out of memory", lineno);
    for (k = 0; k <= m->ntau; k++) {
        double v;
        if (!finite_number(field[col[k]], &v))
            return ws_message(err, errlen, "line %ld: column '%s': '%.40s' is not a finite number",
                              lineno, k ? m->tau_names[k - 1] : "t", field[col[k]]);
        if (k == 0)
            r->t[r->nrow] = v;
        else
            r->tau[r->nrow * r->ntau + k - 1] = v;
    }
    for (k = 0; r->nrow == 0 && r->has_state && k < m->nq + m->nnu; k++)
        if (!finite_number(field[col[1 + m->ntau + k]], &r->x0[k]))
            return ws_message(err, errlen, "line %ld: column '%s': '%.40s' is not a finite number", lineno,
                              k < m->nq ? m->q_names[k] : m->nu_names[k - m->nq], field[col[1 + m->ntau + k]]);
    if (r->nrow == 0 && r->t[0] != 0.0)
        return ws_message(err, errlen, "line %ld: the first time is %.17g; the history must start "
                          "at t = 0", lineno, r->t[0]);
    if (r->nrow > 0 && !(r->t[r->nrow] > r->t[r->nrow - 1]))
        return ws_message(err, errlen, "line %ld: t = %.17g does not increase (previous row %.17g)",
                          lineno, r->t[r->nrow], r->t[r->nrow - 1]);
    r->nrow++;
    return 0;
}

int ws_replay_load(ws_replay *r, const ws_model *m, FILE *f, int hold, char *err, size_t errlen)
{
    char *line = NULL, **field = NULL;
    block_reader *rd;
    size_t cap = 0;
    long lineno = 0, rows_cap = 0, n;
    int *col = NULL, ncol = 0, status = -1;

    memset(r, 0, sizeof *r);
    r->ntau = m->ntau;
    r->hold = hold;
    rd = malloc(sizeof *rd);
    field = malloc(sizeof(char *) * (MAX_COLUMNS + 1));
    col = malloc(sizeof(int) * (size_t)(m->ntau + 1 + m->nq + m->nnu));
    r->x0 = malloc(sizeof(double) * (size_t)(m->nq + m->nnu));
    if (!rd || !field || !col || !r->x0) {
        ws_message(err, errlen, "out of memory");
        goto out;
    }
    rd->f = f;
    rd->have = rd->at = 0;
    while ((n = read_line(rd, &line, &cap, lineno + 1, err, errlen)) > 0) {
        lineno++;
        chomp(line);
        if (lineno == 1 ? read_header(r, m, line, field, &ncol, col, err, errlen)
                        : read_row(r, m, line, lineno, field, ncol, col, &rows_cap, err, errlen))
            goto out;
    }
    if (n < 0)
        goto out;
    if (lineno == 0) {
        ws_message(err, errlen, "the file is empty (needs a header line and rows)");
        goto out;
    }
    if (r->nrow == 0) {
        ws_message(err, errlen, "line %ld: no rows after the header", lineno);
        goto out;
    }
    status = 0;
out:
    free(rd);
    free(line);
    free(field);
    free(col);
    if (status)
        ws_replay_free(r);
    return status;
}

double ws_replay_end(const ws_replay *r)
{
    return r->t[r->nrow - 1];
}

void ws_replay_free(ws_replay *r)
{
    free(r->t);
    free(r->tau);
    free(r->x0);
    r->t = r->tau = r->x0 = NULL;
    r->nrow = 0;
}

/* The row lo with t[lo] <= t < t[lo + 1], for t[0] <= t < t[nrow - 1]
 * (and 0 for t before t[0]), by bisection. */
static long row_before(const ws_replay *r, double t)
{
    long lo = 0, hi = r->nrow - 1;
    while (hi - lo > 1) {
        const long mid = lo + (hi - lo) / 2;
        if (r->t[mid] <= t)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

static double next_row(void *ctx, double t)
{
    const ws_replay *r = ctx;
    if (t >= r->t[r->nrow - 1])
        return HUGE_VAL;
    if (t < r->t[0])
        return r->t[0];
    return r->t[row_before(r, t) + 1];
}

static int replay_torque(void *ctx, double t, const double x[], const ws_dynamics *plant, double tau[])
{
    const ws_replay *r = ctx;
    long lo, hi = r->nrow - 1;
    int k;
    (void)x;
    (void)plant;
    if (t >= r->t[hi] || hi == 0) {
        for (k = 0; k < r->ntau; k++)
            tau[k] = r->tau[hi * r->ntau + k];
        return 0;
    }
    lo = row_before(r, t);
    hi = lo + 1;
    for (k = 0; k < r->ntau; k++) {
        const double a = r->tau[lo * r->ntau + k], b = r->tau[hi * r->ntau + k];
        const double u = (t - r->t[lo]) / (r->t[hi] - r->t[lo]);
        tau[k] = r->hold ? a : a + (t < r->t[lo] ? 0.0 : u) * (b - a);
    }
    return 0;
}

static void replay_free(void *ctx)
{
    ws_replay_free(ctx);
    free(ctx);
}

int ws_replay_law(ws_torque_law *law, ws_replay *r)
{
    static const ws_torque_law none = { 0 };
    static const ws_replay empty = { 0, 0, 0, NULL, NULL, 0, NULL };
    ws_replay *own = malloc(sizeof *own);
    *law = none;
    if (!own)
        return GSL_ENOMEM;
    *own = *r;
    *r = empty;
    law->ctx = own;
    law->torque = replay_torque;
    law->next_break = next_row;
    law->hold_between_breaks = own->hold;
    law->free = replay_free;
    return 0;
}
