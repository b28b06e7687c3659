// shortest_double.cc: ws_format_double (shortest_double.h).
//
// The digits come from fmt's Dragonbox (fmt::detail::dragonbox::to_decimal,
// the routine behind fmt's own "{}"); their decimal text and the layout are
// written here: fmt's "{}" turns to exponent notation from 1e16, where
// %.17g, and so the length guarantee, keeps fixed notation up to 1e17.
// Debian ships fmt only as a shared library; header-only keeps wheelsim
// free of one more library to resolve at start-up.
//
// A row of output is mostly 16- and 17-digit numbers, so the digits are
// made eight at a time in a 64-bit word, shifted into place in registers and
// stored with fixed-width stores that may run past the text (within the
// caller's WS_DOUBLE_BUF bytes), instead of loops over the digits. Nothing
// stored is read back: a load spanning several recent stores waits for them.
//
// Dragonbox's full table of powers of ten (9.7 KB) instead of its default
// compressed one, which rebuilds an entry with 128-bit products at every
// call: the same in a tight loop, but between integration steps, where a
// row is printed, the table costs less than the arithmetic.
#define FMT_USE_FULL_CACHE_DRAGONBOX 1
#define FMT_HEADER_ONLY
#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "shortest_double.h"

namespace {

// The digits of n < 10^8, zero-padded to eight, as ASCII in a word whose
// lowest byte is the most significant digit (stored little-endian below):
// the division by 10^4, then by 100 and by 10 in every lane at once, by
// multiplications exact for those ranges (x*10486 >> 20 is x/100 for
// x < 10^4, x*103 >> 10 is x/10 for x < 100; the products stay inside their
// 32- and 16-bit lanes).
inline uint64_t eight_digits(uint32_t n)
{
    const uint64_t halves = n / 10000 | static_cast<uint64_t>(n % 10000) << 32;
    const uint64_t hundreds = (halves * 10486) >> 20 & 0x0000007F0000007Full;
    const uint64_t pairs = hundreds | (halves - 100 * hundreds) << 16;
    const uint64_t tens = (pairs * 103) >> 10 & 0x000F000F000F000Full;
    return (tens | (pairs - 10 * tens) << 8) | 0x3030303030303030ull;
}

typedef unsigned __int128 u128;

// Little-endian stores: a word's lowest byte is the first character.
inline void store8(char *p, uint64_t w)
{
    if (fmt::detail::is_big_endian())
        w = __builtin_bswap64(w);
    std::memcpy(p, &w, 8);
}

inline void store16(char *p, u128 w)
{
    store8(p, static_cast<uint64_t>(w));
    store8(p + 8, static_cast<uint64_t>(w >> 64));
}

// Pairs of decimal digits, "00" to "99", for the exponent.
const char *pair(int k)
{
    return fmt::detail::digits2(static_cast<size_t>(k));
}

// Exponent notation as printf writes it: d[.ddd]e(+|-)XX[X], from the first
// digit c0 and the other n - 1 in r; the mantissa ends by 18 characters past
// p, the exponent by 23. Returns the end.
char *exponent_form(char *p, char c0, u128 r, int n, int x)
{
    p[0] = c0;
    p[1] = '.';
    store16(p + 2, r);
    p += n > 1 ? n + 1 : 1;
    *p++ = 'e';
    *p++ = x < 0 ? '-' : '+';
    const int ax = x < 0 ? -x : x;
    if (ax >= 100) {
        *p++ = static_cast<char>('0' + ax / 100);
        std::memcpy(p, pair(ax % 100), 2);
    } else {
        std::memcpy(p, pair(ax), 2);
    }
    return p + 2;
}

}  // namespace

extern "C" int ws_format_double(double v, char *buf)
{
    char *p = buf;
    if (std::signbit(v))
        *p++ = '-';
    if (!std::isfinite(v)) {
        std::memcpy(p, std::isnan(v) ? "nan" : "inf", 3);
        return static_cast<int>(p - buf) + 3;
    }
    if (v == 0.0) {
        *p++ = '0';
        return static_cast<int>(p - buf);
    }

    // |v| = sig 10^e with sig's trailing zeros removed: n <= 17 digits, the
    // first one at the decimal position x.
    const auto dec = fmt::detail::dragonbox::to_decimal(std::fabs(v));
    const uint64_t sig = dec.significand;
    const int n = fmt::detail::count_digits(sig);
    const int x = dec.exponent + n - 1;

    // The first digit c0, and the other n - 1 in r, the second in its
    // lowest byte, zero bytes after the last.
    const bool n17 = n == 17;
    const uint64_t top = n17 ? sig / 10000000000000000ull : 0;
    const uint64_t rest = sig - top * 10000000000000000ull;
    const u128 all = eight_digits(static_cast<uint32_t>(rest / 100000000)) |
                     static_cast<u128>(eight_digits(static_cast<uint32_t>(rest % 100000000))) << 64;
    const u128 g = all >> (8 * (16 - (n17 ? 16 : n)));   // rest's n (or 16) digits
    const char c0 = n17 ? static_cast<char>('0' + top) : static_cast<char>(g);
    const u128 r = n17 ? g : g >> 8;

    // Every store below ends at most 25 characters past p, 26 past buf with
    // the sign: within WS_DOUBLE_BUF. The bounds are in the comments.
    if (x >= -4 && x < 17) {
        // %.17g's fixed range (precision 17): [1e-4, 1e17).
        if (x < 0) {
            // "0." and -x - 1 zeros (at most 3), then the n digits: ends by 22.
            std::memcpy(p, "0.000000", 8);
            p += 1 - x;
            p[0] = c0;
            store16(p + 1, r);
            return static_cast<int>(p + n - buf);
        }
        if (n <= x + 1) {
            // An integer: the n digits, then '0's up to x + 1 <= 17: ends by 17.
            const u128 zeros = ~static_cast<u128>(0) / 0xFF * '0';
            p[0] = c0;
            store16(p + 1, n17 ? r : r | zeros << (8 * (n - 1)));
            return static_cast<int>(p + x + 1 - buf);
        }
        // The x + 1 <= 16 integer digits, the point, and the n - x - 1 <= 16 - x
        // fraction digits in 8s: a second 8 only with more than 8 of them,
        // so x <= 7; ends by 25.
        p[0] = c0;
        store16(p + 1, r);
        p[x + 1] = '.';
        const u128 frac = r >> (8 * x);
        store8(p + x + 2, static_cast<uint64_t>(frac));
        if (n - x - 1 > 8)
            store8(p + x + 10, static_cast<uint64_t>(frac >> 64));
        return static_cast<int>(p + n + 1 - buf);
    }

    return static_cast<int>(exponent_form(p, c0, r, n, x) - buf);
}
