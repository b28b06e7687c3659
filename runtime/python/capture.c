/* capture.c: the runtime's printing into memory (see capture.h). */
#define _POSIX_C_SOURCE 200809L   /* open_memstream */
#include "capture.h"

#include <stdlib.h>
#include <string.h>

int wdpy_capture_begin(wdpy_capture *c)
{
    FILE *err, *out;
    memset(c, 0, sizeof *c);
    err = open_memstream(&c->err, &c->err_len);
    out = err ? open_memstream(&c->out, &c->out_len) : NULL;
    if (!out) {
        if (err)
            fclose(err);
        free(c->err);
        return -1;
    }
    fflush(stderr);
    fflush(stdout);
    c->saved_err = stderr;
    c->saved_out = stdout;
    /* The C library's streams are variables in glibc, and every message of
     * the runtime goes through them. */
    stderr = err;
    stdout = out;
    return 0;
}

void wdpy_capture_end(wdpy_capture *c)
{
    FILE *err = stderr, *out = stdout;
    stderr = c->saved_err;
    stdout = c->saved_out;
    fclose(err);
    fclose(out);
}

void wdpy_last_message(const char *text, const char *skip, char *line, size_t n)
{
    static const char prefix[] = "wheelsim: ";
    const char *s = text, *found = NULL;
    size_t len;
    if (n == 0)
        return;
    line[0] = '\0';
    while (s && *s) {
        if (strncmp(s, prefix, sizeof prefix - 1) == 0 && !(skip && strncmp(s, skip, strlen(skip)) == 0))
            found = s;
        s = strchr(s, '\n');
        s = s ? s + 1 : NULL;
    }
    if (!found)
        return;
    len = strcspn(found, "\n");
    if (len >= n)
        len = n - 1;
    memcpy(line, found, len);
    line[len] = '\0';
}
