// expression.cpp: model-file expressions -> exact GiNaC expressions.
#include "expression.h"
#include "error.h"
#include "expression_limits.h"
#include "model_bounds.h"
#include "names.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

using namespace GiNaC;

namespace {

// GiNaC's messages carry a second line naming its own source, and its parser
// reports every position as "line 0, column 0": keep only what helps.
std::string first_line(const std::string &s)
{
    std::string line = s.substr(0, s.find('\n'));
    const std::string noise = "GiNaC: parse error at line 0, column 0: ";
    size_t at = line.find(noise);
    return at == std::string::npos ? line : line.erase(at, noise.size());
}

bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Rewrite every decimal literal as an exact fraction: "0.25" -> "(25/100)",
// "1.5e-3" -> "(15/10000)". Integers pass through unchanged.
std::string exact_literals(const std::string &text, const std::string &where)
{
    std::string out;
    size_t i = 0;
    while (i < text.size()) {
        char c = text[i];
        bool starts_number = std::isdigit(static_cast<unsigned char>(c)) ||
                             (c == '.' && i + 1 < text.size() &&
                              std::isdigit(static_cast<unsigned char>(text[i + 1])));
        if (!starts_number || (i > 0 && ident_char(text[i - 1]))) {
            // Copy identifiers whole so digits inside names (m_1) stay names.
            if (ident_char(c)) {
                while (i < text.size() && ident_char(text[i])) out += text[i++];
            } else {
                out += text[i++];
            }
            continue;
        }
        std::string digits;
        int scale = 0;  // value = digits * 10^scale
        while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) digits += text[i++];
        bool decimal = false;
        if (i < text.size() && text[i] == '.') {
            decimal = true;
            ++i;
            while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) {
                digits += text[i++];
                --scale;
            }
        }
        if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
            size_t j = i + 1;
            int sign = 1;
            if (j < text.size() && (text[j] == '+' || text[j] == '-')) sign = text[j++] == '-' ? -1 : 1;
            if (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) {
                long e = 0;
                while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) {
                    e = e * 10 + (text[j++] - '0');
                    if (e > number_max_digits) throw gen_error(where, "number out of range in '" + text + "'");
                }
                scale += static_cast<int>(sign * e);
                decimal = true;
                i = j;
            }
        }
        if (i < text.size() && ident_char(text[i]))
            throw gen_error(where, "malformed number in '" + text + "'");
        if (!decimal) {
            out += digits;
            continue;
        }
        if (scale >= 0)
            out += "(" + digits + std::string(scale, '0') + ")";
        else
            out += "(" + digits + "/1" + std::string(-scale, '0') + ")";
    }
    return out;
}

void check_shape(const std::string &text, const std::string &where)
{
    if (text.size() > expression_max_length)
        throw gen_error(where, "expression longer than " + std::to_string(expression_max_length) + " characters");
    int depth = 0;
    for (char c : text) {
        if (static_cast<unsigned char>(c) >= 0x80 || (std::iscntrl(static_cast<unsigned char>(c)) && c != ' '))
            throw gen_error(where, "expression contains a character outside printable ASCII");
        if (c == '(') depth++;
        if (c == ')') depth--;
        if (depth > expression_max_depth)
            throw gen_error(where, "expression nested deeper than " + std::to_string(expression_max_depth) + " levels");
    }
}

void check_functions(const ex &e, const std::string &text, const std::string &where)
{
    if (is_a<function>(e)) {
        std::string name = ex_to<function>(e).get_name();
        if (!find_math_function(name))  // anything else GiNaC knows is refused here
            throw gen_error(where, "function '" + name + "' is not supported in '" + text + "'");
    }
    if (is_a<constant>(e) && !e.is_equal(Pi)) {
        std::ostringstream name;
        name << e;
        throw gen_error(where, "constant '" + name.str() + "' is not supported");
    }
    if (e.info(info_flags::numeric) && !e.info(info_flags::real))
        throw gen_error(where, "complex number in '" + text + "'");
    for (size_t k = 0; k < e.nops(); ++k) check_functions(e.op(k), text, where);
}

}  // namespace

ex parse_expression(const std::string &text, const symtab &known, const std::string &where)
{
    check_shape(text, where);
    if (text.find_first_not_of(" \t") == std::string::npos)
        throw gen_error(where, "empty expression");
    std::string exact = exact_literals(text, where);
    check_expression_limits(exact, text, where);
    symtab table = known;
    table["pi"] = Pi;
    parser reader(table, true);
    ex e;
    try {
        e = reader(exact);
    } catch (const std::invalid_argument &err) {
        // GiNaC's parser says 'find_or_insert_symbol: symbol "m_x" not found' for
        // an unknown name, and appends a second line naming its own source.
        std::string what = first_line(err.what());
        size_t q1 = what.find("symbol \""), q2 = q1 == std::string::npos ? q1 : what.find('"', q1 + 8);
        if (what.find("not found") != std::string::npos && q2 != std::string::npos)
            throw gen_error(where, "unknown parameter '" + what.substr(q1 + 8, q2 - q1 - 8) + "' in '" + text + "'");
        throw gen_error(where, "cannot parse '" + text + "': " + what);
    } catch (const std::exception &err) {
        throw gen_error(where, "cannot evaluate '" + text + "': " + first_line(err.what()));
    }
    check_functions(e, text, where);
    return e;
}

std::string shortest_decimal(double v)
{
    char buf[64];
    for (int digits = 1; digits <= 17; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, v);
        if (std::strtod(buf, nullptr) == v) break;
    }
    return buf;
}

double evaluate_number(const ex &e, const std::string &where)
{
    ex value;
    try {
        value = evalf(e);
    } catch (const std::exception &err) {
        throw gen_error(where, std::string("cannot evaluate: ") + err.what());
    }
    if (!is_a<numeric>(value) || !value.info(info_flags::real))
        throw gen_error(where, "does not evaluate to a real number");
    double v = ex_to<numeric>(value).to_double();
    if (!std::isfinite(v)) throw gen_error(where, "value is not finite");
    return v;
}
