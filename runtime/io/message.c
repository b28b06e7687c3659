/* message.c: one-line error messages into a caller's buffer (see message.h). */
#include "message.h"

#include <stdarg.h>
#include <stdio.h>

int ws_message(char *err, size_t n, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, n, fmt, ap);
    va_end(ap);
    return -1;
}
