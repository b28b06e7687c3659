/* message.h: one-line error messages into a caller's buffer. */
#ifndef WS_MESSAGE_H
#define WS_MESSAGE_H

#include <stddef.h>

/* Format the message into err[n] (printf-style) and return -1, so a parser
 * can `return ws_message(err, n, ...)` where it finds bad input. */
int ws_message(char *err, size_t n, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

#endif
