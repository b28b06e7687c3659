// model_reader.cpp: see model_reader.h.
#include "model_reader.h"
#include "model_bounds.h"

using namespace GiNaC;

// Refuses a model quantity of absurd magnitude (see model_bounds.h).
void check_magnitude(double v, const std::string &where, const std::string &what)
{
    if (std::fabs(v) > magnitude_limit)
        throw gen_error(where, what + " = " + shortest_decimal(v) + " is absurd (beyond " + shortest_decimal(magnitude_limit) + ")");
}

void check_value(const Reader &rd, Model &m, const ex &e, const toml::node &n, const std::string &what, Sign sign)
{
    double v = evaluate_number(e.subs(m.defaults()), rd.where(n) + ": " + what);
    check_magnitude(v, rd.where(n), what);
    if (sign == Sign::Positive && !(v > 0)) throw gen_error(rd.where(n), what + " must be positive (is " + shortest_decimal(v) + ")");
    if (sign == Sign::NonNegative && v < 0) throw gen_error(rd.where(n), what + " must not be negative (is " + shortest_decimal(v) + ")");
    std::string text = n.is_string() ? std::string(*n.value<std::string_view>()) : shortest_decimal(v);
    Bound b = sign == Sign::Positive ? Bound::Positive : sign == Sign::NonNegative ? Bound::NonNegative : Bound::Finite;
    m.checks.push_back({what, text, e, b});
}

ex checked(const Reader &rd, Model &m, const toml::table &t, const char *key, const std::string &owner, long line, Sign sign)
{
    const toml::node &n = rd.need(t, key, owner, line);
    std::string what = owner + " " + key;
    ex e = rd.expression(n, what);
    check_value(rd, m, e, n, what, sign);
    return e;
}

bool flag(const Reader &rd, const toml::table &t, const char *key, const std::string &owner, long line, bool required)
{
    const toml::node *n = t.get(key);
    if (!n) {
        if (required) rd.need(t, key, owner, line);
        return false;
    }
    if (!n->is_boolean()) throw gen_error(rd.where(*n), owner + " " + key + " must be true or false");
    return *n->value<bool>();
}