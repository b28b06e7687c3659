/* carve.h: several model-sized arrays of doubles in one zeroed allocation,
 * laid out by one list, so that no size formula is written apart from the
 * offsets it must match. */
#ifndef WS_CARVE_H
#define WS_CARVE_H

#include <stdlib.h>

typedef struct ws_part {
    double **at; /* set to the part's first element */
    size_t n;    /* its length */
} ws_part;

/* The block holding every part, in order, each *at set into it; NULL when
 * out of memory (then no *at is set). free() releases it. */
static inline double *ws_carve(const ws_part parts[], size_t nparts)
{
    size_t i, total = 0;
    double *mem, *d;
    for (i = 0; i < nparts; i++)
        total += parts[i].n;
    mem = calloc(total > 0 ? total : 1, sizeof(double));
    if (!mem)
        return NULL;
    for (d = mem, i = 0; i < nparts; d += parts[i].n, i++)
        *parts[i].at = d;
    return mem;
}

#endif
