// model_reader.h: the model file's reader, shared by the files that read
// its tables: toml++ nodes -> expressions and checked model quantities.
#ifndef GEN_MODEL_READER_H
#define GEN_MODEL_READER_H

#include "error.h"
#include "expression.h"
#include "model.h"

// toml++ 3.3 asserts that a key starts with a key character, which a
// malformed table header such as "[ =" breaks: the parser's own code after
// the assertion reports that input as a parse error with its line, so the
// assertions are off (under NDEBUG toml++ would make them optimiser
// assumptions instead). Only the model-file readers include toml++, here.
#define TOML_ASSERT(expr) static_assert(true)
#include <toml++/toml.h>

#include <cmath>
#include <cstdio>
#include <string>

inline long line_of(const toml::node &n) { return static_cast<long>(n.source().begin.line); }

struct Reader {
    std::string file;
    GiNaC::symtab params;  // name -> symbol, filled before any expression is read

    std::string where(const toml::node &n) const { return at_line(file, line_of(n)); }

    void only_keys(const toml::table &t, std::initializer_list<const char *> allowed, const std::string &what) const
    {
        for (auto &&[key, node] : t) {
            bool ok = false;
            for (const char *a : allowed) ok = ok || key.str() == a;
            if (!ok) throw gen_error(where(node), "unknown key '" + std::string(key.str()) + "' in " + what);
        }
    }

    const toml::node &need(const toml::table &t, const char *key, const std::string &what, long line) const
    {
        const toml::node *n = t.get(key);
        if (!n) throw gen_error(at_line(file, line), what + " has no '" + key + "'");
        return *n;
    }

    // Every string of a model file is one line of text: a newline or another
    // control character could end a comment or a line of the generated C.
    std::string one_line(const toml::node &n, const std::string &what) const
    {
        std::string s(*n.value<std::string_view>());
        for (unsigned char c : s)
            if (c < 0x20 || c == 0x7f) {
                char hex[8];
                std::snprintf(hex, sizeof hex, "\\x%02x", c);
                throw gen_error(where(n), what + " holds a control character (" + hex + "): a one-line text cannot");
            }
        return s;
    }

    std::string text(const toml::node &n, const std::string &what) const
    {
        if (!n.is_string()) throw gen_error(where(n), what + " must be a string");
        return one_line(n, what);
    }

    // A number, or a string holding an expression of the parameters.
    GiNaC::ex expression(const toml::node &n, const std::string &what) const
    {
        std::string src;
        if (n.is_string())
            src = one_line(n, what);
        else if (n.is_integer())
            src = std::to_string(*n.value<int64_t>());
        else if (n.is_floating_point())
            src = shortest_decimal(*n.value<double>());
        else
            throw gen_error(where(n), what + " must be a number or an expression string");
        if (n.is_floating_point() && !std::isfinite(*n.value<double>()))
            throw gen_error(where(n), what + " is not finite");
        return parse_expression(src, params, where(n) + ": " + what);
    }
};

// Refuses a model quantity of absurd magnitude (see model_bounds.h).
void check_magnitude(double v, const std::string &where, const std::string &what);

// Checks a model quantity at the parameter defaults, and records the check.
enum class Sign { Positive, NonNegative, Any };
void check_value(const Reader &rd, Model &m, const GiNaC::ex &e, const toml::node &n, const std::string &what, Sign sign);

// The expression under `key` of t (which must have it), checked.
GiNaC::ex checked(const Reader &rd, Model &m, const toml::table &t, const char *key, const std::string &owner, long line,
                  Sign sign);

// A boolean key; absent: false, or an error when required.
bool flag(const Reader &rd, const toml::table &t, const char *key, const std::string &owner, long line, bool required);

#endif
