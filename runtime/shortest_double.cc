// shortest_double.cc: ws_format_double (shortest_double.h).
//
// The digits come from fmt's Dragonbox (fmt::detail::dragonbox::to_decimal,
// the routine behind fmt's own "{}", and fmt's decimal writer), the layout
// is written here: fmt's "{}"
// turns to exponent notation from 1e16, where %.17g, and so the length
// guarantee, keeps fixed notation up to 1e17. Debian ships fmt only as a
// shared library; header-only keeps wheelsim free of one more library to
// resolve at start-up.
#define FMT_HEADER_ONLY
#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "shortest_double.h"

namespace {

// Decimal digits of n, most significant first, into d; returns their count.
// fmt's own writer, two digits per step.
int digits_of(uint64_t n, char d[20])
{
    const int k = fmt::detail::count_digits(n);
    fmt::detail::format_decimal(d, n, k);
    return k;
}

int copy(char *buf, const char *s)
{
    const size_t n = std::strlen(s);
    std::memcpy(buf, s, n);
    return static_cast<int>(n);
}

}  // namespace

extern "C" int ws_format_double(double v, char *buf)
{
    char *p = buf;
    if (std::signbit(v))
        *p++ = '-';
    if (std::isnan(v))
        return static_cast<int>(p - buf) + copy(p, "nan");
    if (std::isinf(v))
        return static_cast<int>(p - buf) + copy(p, "inf");
    if (v == 0.0) {
        *p++ = '0';
        return static_cast<int>(p - buf);
    }

    // |v| = sig 10^e with sig's trailing zeros removed: n digits, the first
    // one at the decimal position x.
    const auto dec = fmt::detail::dragonbox::to_decimal(std::fabs(v));
    char d[20];
    const int n = digits_of(dec.significand, d);
    const int x = dec.exponent + n - 1;

    if (x >= -4 && x < 17) {
        // %.17g's fixed range (precision 17): [1e-4, 1e17).
        if (x < 0) {
            *p++ = '0';
            *p++ = '.';
            for (int i = 0; i < -x - 1; i++)
                *p++ = '0';
            std::memcpy(p, d, n);
            p += n;
        } else if (n <= x + 1) {
            std::memcpy(p, d, n);
            p += n;
            for (int i = n; i <= x; i++)
                *p++ = '0';
        } else {
            std::memcpy(p, d, x + 1);
            p += x + 1;
            *p++ = '.';
            std::memcpy(p, d + x + 1, n - x - 1);
            p += n - x - 1;
        }
        return static_cast<int>(p - buf);
    }

    // Exponent notation as printf writes it: d[.ddd]e(+|-)XX[X].
    *p++ = d[0];
    if (n > 1) {
        *p++ = '.';
        std::memcpy(p, d + 1, n - 1);
        p += n - 1;
    }
    *p++ = 'e';
    *p++ = x < 0 ? '-' : '+';
    const int ax = x < 0 ? -x : x;
    if (ax >= 100)
        *p++ = static_cast<char>('0' + ax / 100);
    *p++ = static_cast<char>('0' + ax / 10 % 10);
    *p++ = static_cast<char>('0' + ax % 10);
    return static_cast<int>(p - buf);
}
