/* line_buf.c: buffered comma-separated lines (see line_buf.h). */
#include "line_buf.h"

#include <string.h>

#include "shortest_double.h"

static void spill(ws_line *l)
{
    if (l->n > 0 && fwrite(l->b, 1, l->n, l->out) != l->n)
        l->err = 1;
    l->n = 0;
}

/* Make room for need characters (at most WS_LINE_CAP). */
static void reserve(ws_line *l, size_t need)
{
    if (l->n + need > WS_LINE_CAP)
        spill(l);
}

void ws_line_start(ws_line *l, FILE *out)
{
    l->out = out;
    l->n = 0;
    l->fields = 0;
    l->err = 0;
}

static void separator(ws_line *l)
{
    if (l->fields++ > 0)
        l->b[l->n++] = ',';
}

void ws_line_num(ws_line *l, double v)
{
    reserve(l, 1 + WS_DOUBLE_BUF);
    separator(l);
    l->n += (size_t)ws_format_double(v, l->b + l->n);
}

void ws_line_str(ws_line *l, const char *s)
{
    const size_t len = strlen(s);
    reserve(l, 1);
    separator(l);
    if (len > WS_LINE_CAP / 2) {
        spill(l);
        if (fwrite(s, 1, len, l->out) != len)
            l->err = 1;
        return;
    }
    reserve(l, len);
    memcpy(l->b + l->n, s, len);
    l->n += len;
}

int ws_line_end(ws_line *l, int flush)
{
    reserve(l, 1);
    l->b[l->n++] = '\n';
    spill(l);
    /* fflush reports the errors that buffered writes deferred (a full disk). */
    if ((flush && fflush(l->out) == EOF) || ferror(l->out))
        l->err = 1;
    l->fields = 0;
    return l->err ? -1 : 0;
}
