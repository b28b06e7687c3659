/* run_table.c: a run table, read and drawn (see run_table.h). */
#include "run_table.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_randist.h>

#include "message.h"

/* The one table of the columns besides the parameters. */
static const struct {
    const char *name;
    ws_column_kind kind;
    int index;
} fixed_columns[] = {
    { "run", WS_COL_RUN, 0 },           { "seed", WS_COL_SEED, 0 },
    { "from_x", WS_COL_FROM, 0 },       { "from_y", WS_COL_FROM, 1 },     { "from_theta", WS_COL_FROM, 2 },
    { "to_x", WS_COL_TO, 0 },           { "to_y", WS_COL_TO, 1 },         { "to_theta", WS_COL_TO, 2 },
    { "kx", WS_COL_GAIN, WS_GAIN_KX },  { "ky", WS_COL_GAIN, WS_GAIN_KY }, { "ktheta", WS_COL_GAIN, WS_GAIN_KTHETA },
    { "kv1", WS_COL_GAIN, WS_GAIN_KV1 }, { "kv2", WS_COL_GAIN, WS_GAIN_KV2 },
    { "ksigma", WS_COL_GAIN, WS_GAIN_KSIGMA },
};
#define NFIXED (sizeof fixed_columns / sizeof fixed_columns[0])

static char *read_all(const char *path)
{
    FILE *f = fopen(path, "rb");
    char *text = NULL;
    size_t n = 0, cap = 0, got;
    if (!f)
        return NULL;
    do {
        if (n + 4096 + 1 > cap) {
            char *more = realloc(text, cap = 2 * cap + 8192);
            if (!more) {
                free(text);
                fclose(f);
                errno = ENOMEM;
                return NULL;
            }
            text = more;
        }
        got = fread(text + n, 1, cap - n - 1, f);
        n += got;
    } while (got > 0);
    if (ferror(f)) {
        free(text);
        fclose(f);
        errno = EIO;
        return NULL;
    }
    fclose(f);
    text[n] = '\0';
    return text;
}

/* Cut the line s (NUL-ended, no newline) into at most max cells in place:
 * commas split outside quotes and parentheses; a quoted cell loses its
 * quotes and "" becomes ". Returns the count, which may exceed max (the
 * cells past max are not stored), or -1 for an unterminated quote. */
static int split(char *s, const char **cell, int max)
{
    int n = 0;
    for (;;) {
        char *w = s, *start = s;
        int depth = 0;
        if (*s == '"') {
            for (s++;; s++) {
                if (*s == '\0')
                    return -1;
                if (*s == '"' && s[1] == '"')
                    *w++ = *++s;
                else if (*s == '"')
                    break;
                else
                    *w++ = *s;
            }
            s++;
            if (*s != ',' && *s != '\0')
                return -1;
        } else {
            for (; *s && (*s != ',' || depth > 0); s++) {
                depth += (*s == '(') - (*s == ')');
                *w++ = *s;
            }
        }
        if (n < max)
            cell[n] = start;
        n++;
        if (*s == '\0') {
            *w = '\0';
            return n;
        }
        *w = '\0';
        s++;
    }
}

/* NAME~normal(a,b) or NAME~uniform(a,b) after the '~'. */
static int distribution(ws_table *t, ws_table_column *c, const char *d, char *err, size_t errlen)
{
    const char *open = strchr(d, '('), *comma = open ? strchr(open, ',') : NULL;
    const size_t len = strlen(d);
    if (open && comma && len > 0 && d[len - 1] == ')' &&
        !t->number(open + 1, comma, &c->a) && !t->number(comma + 1, d + len - 1, &c->b)) {
        if ((size_t)(open - d) == 6 && !strncmp(d, "normal", 6) && c->b > 0.0)
            c->draw = WS_DRAW_NORMAL;
        else if ((size_t)(open - d) == 7 && !strncmp(d, "uniform", 7) && c->a < c->b)
            c->draw = WS_DRAW_UNIFORM;
    }
    if (c->draw == WS_DRAW_NONE)
        return ws_message(err, errlen, "%s:1, column '%s': expected NAME~normal(MEAN,SD) with SD > 0 "
                          "or NAME~uniform(LOW,HIGH) with LOW < HIGH", t->path, c->head);
    return 0;
}

static int param_index(const ws_model *m, const char *name)
{
    int i;
    for (i = 0; i < m->nparam; i++)
        if (!strcmp(m->param_names[i], name))
            return i;
    return -1;
}

/* What column c's name (cut at its '~', the target in name) sets. */
static int target(const ws_table *t, ws_table_column *c, char *name, const ws_model *m, char *err,
                  size_t errlen)
{
    size_t k;
    const int plant = !strncmp(name, "plant.", 6);
    for (k = 0; k < NFIXED; k++)
        if (!strcmp(fixed_columns[k].name, name)) {
            c->kind = fixed_columns[k].kind;
            c->index = fixed_columns[k].index;
            if (c->draw != WS_DRAW_NONE && (c->kind == WS_COL_RUN || c->kind == WS_COL_SEED))
                return ws_message(err, errlen, "%s:1, column '%s': %s cannot be drawn", t->path, c->head, name);
            return 0;
        }
    c->name = plant ? name + 6 : name;
    c->kind = plant ? WS_COL_PLANT_PARAM : WS_COL_PARAM;
    c->index = param_index(m, c->name);
    if (c->index < 0)
        return ws_message(err, errlen, "%s:1, column '%s': model %s has no parameter '%s', and it is "
                          "none of run, seed, from_x/y/theta, to_x/y/theta, kx, ky, ktheta, kv1, kv2, "
                          "ksigma", t->path, c->head, m->name, c->name);
    return 0;
}

static int header(ws_table *t, char *line, const ws_model *m, char *err, size_t errlen)
{
    const char *cell[1024];
    char *names = t->names = malloc(strlen(line) + 1);
    int n = names ? split(line, cell, 1024) : 0, i, j;
    if (!names)
        return ws_message(err, errlen, "%s: out of memory", t->path);
    if (n < 0)
        return ws_message(err, errlen, "%s:1: an unterminated quote in the header", t->path);
    if (n > 1024)
        return ws_message(err, errlen, "%s:1: more than 1024 columns", t->path);
    t->col = calloc((size_t)n, sizeof *t->col);
    if (!t->col)
        return ws_message(err, errlen, "%s: out of memory", t->path);
    t->ncol = n;
    t->run_col = t->seed_col = -1;
    for (i = 0; i < n; i++) {
        ws_table_column *c = &t->col[i];
        const char *tilde = strchr(cell[i], '~');
        const size_t len = tilde ? (size_t)(tilde - cell[i]) : strlen(cell[i]);
        c->head = cell[i];
        memcpy(names, cell[i], len);
        names[len] = '\0';
        if ((tilde && distribution(t, c, tilde + 1, err, errlen)) || target(t, c, names, m, err, errlen))
            return -1;
        names += len + 1;
        for (j = 0; j < i; j++)
            if (t->col[j].kind == c->kind && t->col[j].index == c->index)
                return ws_message(err, errlen, "%s:1, column '%s': sets what column '%s' sets",
                                  t->path, c->head, t->col[j].head);
        if (c->kind == WS_COL_RUN)
            t->run_col = i;
        if (c->kind == WS_COL_SEED)
            t->seed_col = i;
    }
    return 0;
}

/* The next line of *s, cut at its end ("\n" or "\r\n"); NULL at the end. */
static char *next_line(char **s)
{
    char *line = *s, *nl;
    if (*line == '\0')
        return NULL;
    nl = strchr(line, '\n');
    *s = nl ? nl + 1 : line + strlen(line);
    if (nl)
        *nl = '\0';
    if (nl && nl > line && nl[-1] == '\r')
        nl[-1] = '\0';
    return line;
}

static int blank(const char *s)
{
    return s[strspn(s, " \t\r")] == '\0';
}

static int rows(ws_table *t, char *s, int lineno, char *err, size_t errlen)
{
    size_t cap = 1;
    const char *p;
    char *line;
    for (p = s; *p; p++)
        cap += *p == '\n';
    t->cell = calloc(cap * (size_t)t->ncol, sizeof *t->cell);
    t->line = calloc(cap, sizeof *t->line);
    t->ncells = calloc(cap, sizeof *t->ncells);
    if (!t->cell || !t->line || !t->ncells)
        return ws_message(err, errlen, "%s: out of memory", t->path);
    while ((line = next_line(&s)) != NULL) {
        lineno++;
        if (blank(line))
            continue;
        t->line[t->nrows] = lineno;
        t->ncells[t->nrows] = split(line, t->cell + (size_t)t->nrows * (size_t)t->ncol, t->ncol);
        t->nrows++;
    }
    if (t->nrows == 0)
        return ws_message(err, errlen, "%s: the table has a header but no rows", t->path);
    return 0;
}

int ws_table_read(ws_table *t, const char *path, const ws_model *m, ws_number_fn *number,
                  char *err, size_t errlen)
{
    char *s, *head;
    memset(t, 0, sizeof *t);
    t->path = path;
    t->number = number;
    t->text = read_all(path);
    if (!t->text)
        return ws_message(err, errlen, "--table %s: cannot read: %s", path, strerror(errno));
    s = t->text;
    /* A spreadsheet's UTF-8 byte order mark is not part of the first name. */
    if (!strncmp(s, "\xEF\xBB\xBF", 3))
        s += 3;
    while ((head = next_line(&s)) != NULL && blank(head))
        ;
    if (!head) {
        ws_table_free(t);
        return ws_message(err, errlen, "%s: the table is empty (no header, no rows)", path);
    }
    if (header(t, head, m, err, errlen) || rows(t, s, 1, err, errlen) ||
        !(t->rng = gsl_rng_alloc(gsl_rng_mt19937))) {
        if (!t->rng && !*err)
            ws_message(err, errlen, "%s: out of memory", path);
        ws_table_free(t);
        return -1;
    }
    return 0;
}

void ws_table_free(ws_table *t)
{
    if (t->rng)
        gsl_rng_free(t->rng);
    free(t->col);
    free(t->cell);
    free(t->line);
    free(t->ncells);
    free(t->names);
    free(t->text);
    memset(t, 0, sizeof *t);
}

void ws_table_where(const ws_table *t, int row, char *buf, size_t n)
{
    snprintf(buf, n, "%s:%d (row %d)", t->path, t->line[row], row + 1);
}

/* The generator's seed from the row's seed and id: FNV-1a over the id,
 * mixed with the seed by splitmix64's finalizer, folded to the 32 bits
 * that mt19937 takes. The same row gives the same draw on any machine. */
static unsigned long draw_seed(unsigned long long seed, const char *id)
{
    unsigned long long h = 1469598103934665603ULL;
    for (; *id; id++)
        h = (h ^ (unsigned char)*id) * 1099511628211ULL;
    h ^= seed * 0x9E3779B97F4A7C15ULL;
    h = (h ^ (h >> 30)) * 0xBF58476D1CE4E5B9ULL;
    h = (h ^ (h >> 27)) * 0x94D049BB133111EBULL;
    h ^= h >> 31;
    return (unsigned long)((h ^ (h >> 32)) & 0xFFFFFFFFULL);
}

/* A run id names a trajectory file: letters, digits, '-', '_' and '.',
 * not starting with '.'. */
static int valid_id(const char *s)
{
    return *s && *s != '.' && s[strspn(s, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789-_.")] == '\0';
}

/* The row's id and seed. */
static int id_and_seed(const ws_table *t, int row, const char *const *cell, const char *where,
                       char *id, size_t idlen, unsigned long long *seed, char *err, size_t errlen)
{
    if (t->run_col >= 0 && *cell[t->run_col]) {
        if (!valid_id(cell[t->run_col]) || strlen(cell[t->run_col]) >= idlen)
            return ws_message(err, errlen, "%s, column 'run': '%.40s' is not an id (letters, digits, "
                              "-, _ and ., not first, at most %zu)", where, cell[t->run_col], idlen - 1);
        strcpy(id, cell[t->run_col]);
    } else {
        snprintf(id, idlen, "%d", row + 1);
    }
    if (t->seed_col >= 0 && *cell[t->seed_col]) {
        const char *s = cell[t->seed_col];
        char *stop;
        errno = 0;
        *seed = strtoull(s, &stop, 10);
        if (!(*s >= '0' && *s <= '9') || *stop || errno)
            return ws_message(err, errlen, "%s, column 'seed': '%.40s' is not a non-negative integer",
                              where, s);
    }
    return 0;
}

int ws_table_row(ws_table *t, int row, unsigned long table_seed, double v[], char *id, size_t idlen,
                 char *err, size_t errlen)
{
    const char *const *cell = t->cell + (size_t)row * (size_t)t->ncol;
    unsigned long long seed = table_seed;
    char where[300];
    int k;
    ws_table_where(t, row, where, sizeof where);
    snprintf(id, idlen, "%d", row + 1);
    for (k = 0; k < t->ncol; k++)
        v[k] = NAN;   /* also for a row refused before its values */
    if (t->ncells[row] < 0)
        return ws_message(err, errlen, "%s: an unterminated quote", where);
    if (t->ncells[row] != t->ncol)
        return ws_message(err, errlen, "%s: %d cells, but the header has %d columns", where,
                          t->ncells[row], t->ncol);
    if (id_and_seed(t, row, cell, where, id, idlen, &seed, err, errlen))
        return -1;
    gsl_rng_set(t->rng, draw_seed(seed, id));
    for (k = 0; k < t->ncol; k++) {
        const ws_table_column *c = &t->col[k];
        const char *s = cell[k];
        if (c->kind == WS_COL_RUN || c->kind == WS_COL_SEED)
            continue;
        if (c->draw != WS_DRAW_NONE && *s)
            return ws_message(err, errlen, "%s, column '%s': a drawn column takes no value, '%.40s' given",
                              where, c->head, s);
        if (c->draw == WS_DRAW_NORMAL)
            v[k] = c->a + gsl_ran_gaussian(t->rng, c->b);
        else if (c->draw == WS_DRAW_UNIFORM)
            v[k] = gsl_ran_flat(t->rng, c->a, c->b);
        else if (*s && t->number(s, s + strlen(s), &v[k]))
            return ws_message(err, errlen, "%s, column '%s': '%.40s' is not a finite number", where,
                              c->head, s);
    }
    return 0;
}
