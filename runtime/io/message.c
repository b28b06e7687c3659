/* message.c: one-line error messages into a caller's buffer (see message.h). */
#include "message.h"

#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

typedef struct out {
    char *s;
    size_t n, len;   /* len counts what did not fit too */
} out;

static void put(out *o, const char *s, size_t k)
{
    if (o->n > 0 && o->len < o->n - 1) {
        const size_t fit = k < o->n - 1 - o->len ? k : o->n - 1 - o->len;
        memcpy(o->s + o->len, s, fit);
        o->s[o->len + fit] = '\0';
    }
    o->len += k;
}

/* Echoed text: at most max bytes of s, each control or non-ASCII byte as
 * \xNN, "..." where it was cut if mark (printf's own cut, an explicit
 * precision, has none). */
static void echo(out *o, const char *s, size_t max, int mark)
{
    size_t i;
    if (!s) {
        put(o, "(null)", 6);
        return;
    }
    for (i = 0; s[i] && i < max; i++) {
        const unsigned char c = (unsigned char)s[i];
        char hex[5];
        if (c >= 0x20 && c < 0x7f) {
            put(o, s + i, 1);
        } else {
            snprintf(hex, sizeof hex, "\\x%02X", c);
            put(o, hex, 4);
        }
    }
    if (s[i] && mark)
        put(o, "...", 3);
}

/* One conversion other than %s, formatted by snprintf with its argument. */
static void convert(out *o, const char *spec, char length, char conv, va_list *ap)
{
    char b[512];
    int k = 0;
    if (conv == 'd' || conv == 'i' || conv == 'c') {
        k = length == 'l' ? snprintf(b, sizeof b, spec, va_arg(*ap, long))
            : length == 'q' ? snprintf(b, sizeof b, spec, va_arg(*ap, long long))
            : length == 'z' ? snprintf(b, sizeof b, spec, va_arg(*ap, size_t))
            : length == 'j' ? snprintf(b, sizeof b, spec, va_arg(*ap, intmax_t))
            : length == 't' ? snprintf(b, sizeof b, spec, va_arg(*ap, ptrdiff_t))
                            : snprintf(b, sizeof b, spec, va_arg(*ap, int));
    } else if (strchr("uoxX", conv)) {
        k = length == 'l' ? snprintf(b, sizeof b, spec, va_arg(*ap, unsigned long))
            : length == 'q' ? snprintf(b, sizeof b, spec, va_arg(*ap, unsigned long long))
            : length == 'z' ? snprintf(b, sizeof b, spec, va_arg(*ap, size_t))
            : length == 'j' ? snprintf(b, sizeof b, spec, va_arg(*ap, uintmax_t))
            : length == 't' ? snprintf(b, sizeof b, spec, va_arg(*ap, ptrdiff_t))
                            : snprintf(b, sizeof b, spec, va_arg(*ap, unsigned));
    } else if (strchr("eEfFgGaA", conv)) {
        k = length == 'L' ? snprintf(b, sizeof b, spec, va_arg(*ap, long double))
                          : snprintf(b, sizeof b, spec, va_arg(*ap, double));
    } else if (conv == 'p') {
        k = snprintf(b, sizeof b, spec, va_arg(*ap, void *));
    }
    if (k > 0)
        put(o, b, (size_t)k < sizeof b ? (size_t)k : sizeof b - 1);
}

/* A format's conversion at *f (after its '%'), the '*'s resolved into the
 * spec's digits. */
static const char *conversion(out *o, const char *f, va_list *ap)
{
    char spec[64] = "%";
    size_t k = 1;
    int prec = -1, star = 0;
    char length = 0;
    while (*f && strchr("-+ #0", *f) && k < 8)
        spec[k++] = *f++;
    if (*f == '*')
        k += (size_t)snprintf(spec + k, sizeof spec - k, "%d", va_arg(*ap, int)), f++;
    while (*f >= '0' && *f <= '9' && k < 24)
        spec[k++] = *f++;
    if (*f == '.') {
        spec[k++] = *f++;
        if (*f == '*')   /* a run-time length, as of an echoed name: bounded too */
            prec = va_arg(*ap, int), f++, star = 1;
        else
            for (prec = 0; *f >= '0' && *f <= '9'; f++)
                prec = 10 * prec + (*f - '0');
        k += (size_t)snprintf(spec + k, sizeof spec - k, "%d", prec < 0 ? 0 : prec);
    }
    while (*f && strchr("hlLzjtq", *f) && k < 48) {
        length = *f == 'l' && length == 'l' ? 'q' : *f == 'h' ? length : *f;
        spec[k++] = *f++;
    }
    if (*f == '\0')
        return f;
    spec[k++] = *f;
    spec[k] = '\0';
    if (*f == 's')
        echo(o, va_arg(*ap, const char *), prec >= 0 && !(star && prec > WS_ECHO_MAX) ? (size_t)prec
                                           : WS_ECHO_MAX, prec < 0 || (star && prec > WS_ECHO_MAX));
    else if (*f == '%')
        put(o, "%", 1);
    else
        convert(o, spec, length, *f, ap);
    return f + 1;
}

int ws_vmessage(char *err, size_t n, const char *fmt, va_list ap)
{
    out o = { err, n, 0 };
    va_list aq;
    const char *f = fmt;
    va_copy(aq, ap);
    if (n > 0)
        err[0] = '\0';
    while (*f) {
        const char *pc = strchr(f, '%');
        const size_t lit = pc ? (size_t)(pc - f) : strlen(f);
        put(&o, f, lit);
        f += lit;
        if (*f == '%')
            f = conversion(&o, f + 1, &aq);
    }
    va_end(aq);
    return -1;
}

int ws_message(char *err, size_t n, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    ws_vmessage(err, n, fmt, ap);
    va_end(ap);
    return -1;
}

void ws_error(const char *fmt, ...)
{
    char line[1024];
    va_list ap;
    va_start(ap, fmt);
    ws_vmessage(line, sizeof line, fmt, ap);
    va_end(ap);
    fprintf(stderr, "wheelsim: %s\n", line);
}
