// expression_limits.cpp: see expression_limits.h. A recursive-descent reader
// of GiNaC's expression grammar that builds nothing: each subexpression is
// summarised by what bounds the work GiNaC would do on it.
#include "expression_limits.h"
#include "error.h"
#include "model_bounds.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace {

struct Size {
    bool number = false;    // literals and + - * / and integer powers: GiNaC computes it exactly
    bool constant = false;  // no parameter or coordinate: its value is known here
    double value = NAN;     // if constant (inf or nan where out of a double's range)
    double num = 0, den = 0;  // if number: bounds on log10 of its numerator and denominator
    double terms = 1;       // a bound on the terms of its expansion
};

struct Unparsed {};  // a syntax error: GiNaC's parser reports it better

// Terms of (t terms)^k multiplied out: the monomials of degree k in t
// variables, C(t + k - 1, k), in floating point (it only meets a limit).
double multinomial(double t, double k)
{
    double n = 1;
    for (double i = 1; i <= k && n <= expansion_max_terms; ++i) n = n * (t + i - 1) / i;
    return n;
}

double call_value(const std::string &f, const std::vector<double> &a)
{
    if (a.size() == 1) {
        double x = a[0];
        if (f == "sin") return std::sin(x);
        if (f == "cos") return std::cos(x);
        if (f == "tan") return std::tan(x);
        if (f == "atan") return std::atan(x);
        if (f == "exp") return std::exp(x);
        if (f == "log") return std::log(x);
        if (f == "sqrt") return std::sqrt(x);
    }
    if (a.size() == 2 && f == "atan2") return std::atan2(a[0], a[1]);
    return NAN;  // not a function of the model file: parse_expression refuses it
}

class Reader {
public:
    Reader(const std::string &s, const std::string &text, const std::string &where) : s(s), text(text), where(where) {}

    void check()
    {
        sum();
        if (peek() != '\0') throw Unparsed{};
    }

private:
    const std::string &s, &text, &where;
    size_t i = 0;
    int nodes = 0;

    char peek()
    {
        while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
        return i < s.size() ? s[i] : '\0';
    }

    void node()
    {
        if (++nodes > expression_max_nodes)
            throw gen_error(where, "expression of more than " + std::to_string(expression_max_nodes) + " numbers, names and operators in '" +
                                       text + "'");
    }

    Size bounded(Size r)
    {
        if (!(r.terms <= expansion_max_terms))
            throw gen_error(where, "'" + text + "' would expand into more than " + std::to_string(static_cast<int>(expansion_max_terms)) +
                                       " terms");
        return r;
    }

    Size sum()
    {
        Size r = product();
        for (char c = peek(); c == '+' || c == '-'; c = peek()) {
            ++i;
            node();
            Size b = product();
            r.number = r.number && b.number;
            r.constant = r.constant && b.constant;
            r.value = c == '+' ? r.value + b.value : r.value - b.value;
            r.num = std::fmax(r.num + b.den, b.num + r.den) + std::log10(2.0);  // p/q + r/s = (ps + rq)/(qs)
            r.den += b.den;
            r.terms += b.terms;
            r = bounded(r);
        }
        return r;
    }

    Size product()
    {
        Size r = unary();
        for (char c = peek(); c == '*' || c == '/'; c = peek()) {
            ++i;
            node();
            Size b = unary();
            r.number = r.number && b.number;
            r.constant = r.constant && b.constant;
            r.value = c == '*' ? r.value * b.value : r.value / b.value;
            r.num += c == '*' ? b.num : b.den;
            r.den += c == '*' ? b.den : b.num;
            if (c == '*') r.terms *= b.terms;  // a quotient expands over its numerator's terms
            r = bounded(r);
        }
        return r;
    }

    Size unary()
    {
        char c = peek();
        if (c != '-' && c != '+') return power();
        ++i;
        node();
        Size r = unary();
        if (c == '-') r.value = -r.value;
        return r;
    }

    Size power()
    {
        Size r = primary();
        while (peek() == '^') {
            ++i;
            node();
            r = raised(r, unary());
        }
        return r;
    }

    Size raised(const Size &base, const Size &x)
    {
        if (!x.constant) throw gen_error(where, "the exponent of a power must be a constant (no parameter or coordinate) in '" + text + "'");
        double k = x.value;
        bool integer = x.number && std::isfinite(k) && k == std::floor(k);
        Size r;
        r.constant = base.constant;
        r.value = std::pow(base.value, k);
        if (base.number) {
            // GiNaC multiplies a number's power out exactly, also the
            // integer part of a fractional exponent.
            double digits = std::fabs(k) * std::fmax(base.num, base.den);
            if (!(digits <= number_max_digits) || !(std::fmax(x.num, x.den) <= number_max_digits))
                throw gen_error(where, "number out of range in '" + text + "': a power of a number beyond " +
                                           std::to_string(number_max_digits) + " digits");
            r.number = integer;
            r.num = std::fabs(k) * (k < 0 ? base.den : base.num);
            r.den = std::fabs(k) * (k < 0 ? base.num : base.den);
            return r;
        }
        if (!(std::fabs(k) <= power_max_exponent))
            throw gen_error(where, "exponent beyond " + std::to_string(power_max_exponent) + " of a non-number in '" + text + "'");
        if (integer) {
            double t = multinomial(base.terms, std::fabs(k));
            bounded(Size{false, false, NAN, 0, 0, t});  // a negative power's denominator is expanded too
            r.terms = k > 0 ? t : 1;
        }
        return r;
    }

    Size primary()
    {
        char c = peek();
        node();
        if (c == '(') {
            ++i;
            Size r = sum();
            if (peek() != ')') throw Unparsed{};
            ++i;
            return r;
        }
        if (c == '{') return items("{", '}');  // GiNaC's list, refused after parsing
        if (std::isdigit(static_cast<unsigned char>(c))) {
            size_t start = i;
            while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
            Size r;
            r.number = r.constant = true;
            r.value = std::strtod(s.substr(start, i - start).c_str(), nullptr);
            // Digits as log10: 10^300 is as far as 1e300 goes.
            r.num = std::isfinite(r.value) ? std::log10(std::fmax(r.value, 1)) : static_cast<double>(i - start);
            r.den = 0;
            return r;
        }
        if (!std::isalpha(static_cast<unsigned char>(c)) && c != '_') throw Unparsed{};
        size_t start = i;
        while (i < s.size() && (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '_')) ++i;
        std::string name = s.substr(start, i - start);
        if (peek() == '(') return items(name, ')');
        // GiNaC's own constants are known to its parser; those other than pi
        // are refused after parsing.
        Size r;
        r.constant = name == "pi" || name == "Pi" || name == "Euler" || name == "Catalan";
        r.value = r.constant ? (name == "Euler" ? 0.5772156649015329 : name == "Catalan" ? 0.915965594177219 : M_PI) : NAN;
        return r;
    }

    // A call name(a, b, ...) or a list {a, b, ...}, whose opening is next.
    Size items(const std::string &name, char close)
    {
        ++i;
        Size r;
        r.constant = true;
        std::vector<double> args;
        if (peek() != close)
            for (;;) {
                Size a = sum();
                r.constant = r.constant && a.constant;
                args.push_back(a.value);
                if (peek() != ',') break;
                ++i;
            }
        if (peek() != close) throw Unparsed{};
        ++i;
        r.value = r.constant ? call_value(name, args) : NAN;
        return r;  // one term: expand() multiplies out the arguments alone
    }
};

}  // namespace

void check_expression_limits(const std::string &exact, const std::string &text, const std::string &where)
{
    try {
        Reader(exact, text, where).check();
    } catch (const Unparsed &) {
        // GiNaC's parser refuses the text with its own message.
    }
}
