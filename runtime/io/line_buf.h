/* line_buf.h: one line of comma-separated output, built in memory and
 * written with one fwrite instead of one fprintf per field.
 *
 * Numbers are written by ws_format_double (shortest_double.h), so every
 * double reads back exactly. A line longer than the buffer is written in
 * pieces; ws_line_end flushes when asked. */
#ifndef WS_LINE_BUF_H
#define WS_LINE_BUF_H

#include <stddef.h>
#include <stdio.h>

#define WS_LINE_CAP 4096

typedef struct ws_line {
    FILE *out;
    size_t n;           /* characters in b */
    int fields;         /* fields on the line so far, for the separators */
    int err;            /* a write failed */
    char b[WS_LINE_CAP];
} ws_line;

void ws_line_start(ws_line *l, FILE *out);
/* Append one field, preceded by a comma unless it is the line's first. */
void ws_line_num(ws_line *l, double v);
void ws_line_str(ws_line *l, const char *s);
/* Append the newline, write the line out and, if flush, fflush the stream.
 * Returns 0, or -1 when any write of the line failed (errno says which). */
int ws_line_end(ws_line *l, int flush);

#endif
