/* shortest_double.h: the shortest decimal text that reads back as the same
 * double, for the runtime's number output.
 *
 * The digits are the shortest that strtod maps back to v bit for bit (fmt's
 * Dragonbox), in %g's style: "0.1", "1e+16", "-0", "5e-324", "inf", "-inf",
 * "nan", "-nan". No locale is consulted, so the decimal point is always '.'.
 * Never longer than printf's %.17g of the same value. */
#ifndef WS_SHORTEST_DOUBLE_H
#define WS_SHORTEST_DOUBLE_H

#ifdef __cplusplus
extern "C" {
#endif

/* The longest output is 24 characters ("-2.2250738585072014e-308"); the
 * buffer's size leaves room for a terminating NUL the caller may add, and
 * for the printer's stores past the text (26 bytes at most). */
#define WS_DOUBLE_BUF 32

/* Write v into buf[WS_DOUBLE_BUF], without a terminating NUL, and return
 * its length. The bytes after the text, up to WS_DOUBLE_BUF, may be
 * overwritten too: the printer stores fixed widths. */
int ws_format_double(double v, char *buf);

#ifdef __cplusplus
}
#endif

#endif
