// row_choice.cpp: see row_choice.h.
#include "row_choice.h"

#include <algorithm>
#include <cmath>
#include <limits>

using namespace GiNaC;

exmap nominal_point(const Model &m, const std::vector<symbol> &q, const std::vector<Angle> &angles)
{
    exmap at = m.defaults();
    // A radical's square holds only symbols made before it: one pass in order.
    for (const Angle &a : angles) {
        if (!a.is_radical()) {
            at[q[a.index]] = 0;  // an expression may hold the angle itself (delta^2)
            at[a.s] = 0;
            at[a.c] = 1;
            continue;
        }
        double sq = value_at(a.square, at);
        at[a.s] = std::isfinite(sq) && sq >= 0 ? ex(numeric(std::sqrt(sq))) : ex(numeric(-1));
    }
    return at;
}

double value_at(const ex &e, const exmap &at)
{
    try {
        ex v = evalf(e.subs(at, subs_options::no_pattern));
        if (is_a<numeric>(v) && v.info(info_flags::real)) return ex_to<numeric>(v).to_double();
    } catch (const std::exception &) {
        // a pole at the point: undefined there
    }
    return std::numeric_limits<double>::quiet_NaN();
}

namespace {

size_t tree_size(const ex &e)
{
    size_t n = 1;
    for (const ex &o : e) n += tree_size(o);
    return n;
}

}  // namespace

std::vector<size_t> row_order(const Rows &a, const std::vector<Angle> &angles)
{
    struct Key {
        bool turns;
        size_t size, row;
    };
    std::vector<Key> keys;
    for (size_t i = 0; i < a.size(); ++i) {
        Key k{false, 0, i};
        for (const ex &e : a[i]) {
            for (const Angle &an : angles)
                if (e.has(an.s) || e.has(an.c)) k.turns = true;
            k.size += tree_size(e);
        }
        keys.push_back(k);
    }
    std::stable_sort(keys.begin(), keys.end(), [](const Key &x, const Key &y) {
        return x.turns != y.turns ? !x.turns : x.size < y.size;
    });
    std::vector<size_t> out;
    for (const Key &k : keys) out.push_back(k.row);
    return out;
}
