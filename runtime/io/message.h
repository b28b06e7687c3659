/* message.h: one-line error messages into a caller's buffer.
 *
 * The format is printf's, with one difference: a %s argument is echoed
 * text (an option's value, a file name, a key read from a file), which may
 * hold anything. Each control or non-ASCII byte of it is shown as \xNN, so
 * no newline or terminal escape reaches the terminal, and it is cut after
 * WS_ECHO_MAX bytes, shown with "...". An explicit precision sets another
 * bound: %.400s for a message nested in another, whose own echoes are
 * bounded already. */
#ifndef WS_MESSAGE_H
#define WS_MESSAGE_H

#include <stdarg.h>
#include <stddef.h>

/* An echo longer than a line's worth tells nothing more. */
#define WS_ECHO_MAX 80

/* Format the message into err[n] and return -1, so a parser can
 * `return ws_message(err, n, ...)` where it finds bad input. */
int ws_message(char *err, size_t n, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
int ws_vmessage(char *err, size_t n, const char *fmt, va_list ap);

/* The same message on stderr, as "wheelsim: MESSAGE" and a newline. */
void ws_error(const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 1, 2)))
#endif
    ;

#endif
