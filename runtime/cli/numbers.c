/* numbers.c: numbers and lists of numbers as options give them (see numbers.h). */
#include "numbers.h"

#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "message.h"

/* A finite number spanning all of [s, end). */
int ws_parse_number(const char *s, const char *end, double *v)
{
    char buf[128], *stop;
    size_t len = (size_t)(end - s);
    if (len == 0 || len >= sizeof buf)
        return -1;
    memcpy(buf, s, len);
    buf[len] = '\0';
    errno = 0;
    *v = strtod(buf, &stop);
    if (stop == buf || *stop != '\0' || !isfinite(*v))
        return -1;
    return 0;
}

/* Exactly n comma-separated finite numbers. Returns the count found when it
 * is not n (or -1 for a malformed entry). */
int ws_parse_vector(const char *s, double *v, int n)
{
    int k = 0;
    for (;;) {
        const char *c = strchr(s, ',');
        const char *end = c ? c : s + strlen(s);
        double x;
        if (ws_parse_number(s, end, &x))
            return -1;
        if (k < n)
            v[k] = x;
        k++;
        if (!c)
            break;
        s = c + 1;
    }
    return k == n ? n : k;
}

int ws_vector_option(const char *opt, const char *val, double *v, int n,
                     char *err, size_t errlen)
{
    int k = ws_parse_vector(val, v, n);
    if (k < 0)
        return ws_message(err, errlen, "%s %s: not a list of %d finite numbers", opt, val, n);
    if (k != n)
        return ws_message(err, errlen, "%s %s: %d values, expected %d", opt, val, k, n);
    return 0;
}

/* A number with a lower bound: > 0 (positive) or >= 0. */
int ws_number_option(const char *opt, const char *val, double *v, int positive,
                     char *err, size_t errlen)
{
    if (ws_parse_number(val, val + strlen(val), v))
        return ws_message(err, errlen, "%s %s: not a finite number", opt, val);
    /* strtod's ERANGE on a finite result: the text underflowed to 0 or a
     * subnormal; "must be positive" would not say why. */
    if (errno == ERANGE && fabs(*v) < DBL_MIN)
        return ws_message(err, errlen, "%s %s: underflows: its size is below the smallest normal "
                          "double, %.3g", opt, val, DBL_MIN);
    if (positive ? !(*v > 0.0) : !(*v >= 0.0))
        return ws_message(err, errlen, "%s %s: must be %s", opt, val, positive ? "positive" : "non-negative");
    return 0;
}
