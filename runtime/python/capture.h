/* capture.h: what the runtime prints, into memory: the C library's stderr
 * and stdout are replaced by memory streams for the length of a call, so
 * that a caller in-process gets wheelsim's messages as text. Not for
 * concurrent use: the streams are the process's. */
#ifndef WDPY_CAPTURE_H
#define WDPY_CAPTURE_H

#include <stddef.h>
#include <stdio.h>

typedef struct wdpy_capture {
    FILE *saved_err, *saved_out;
    char *err, *out;
    size_t err_len, out_len;
} wdpy_capture;

/* Starts capturing; returns 0, or -1 (nothing changed) if no memory stream
 * could be opened. */
int wdpy_capture_begin(wdpy_capture *c);

/* Restores stderr and stdout; c->err and c->out hold the text (malloc'd,
 * NUL-terminated, never NULL after a successful begin). */
void wdpy_capture_end(wdpy_capture *c);

/* The last line of text starting with "wheelsim: " that does not start
 * with skip (NULL: none), copied into line[n] without its newline; "" if
 * there is none. */
void wdpy_last_message(const char *text, const char *skip, char *line, size_t n);

#endif
