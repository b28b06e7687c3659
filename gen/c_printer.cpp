// c_printer.cpp: precedence-aware printing with operation counting.
#include "c_printer.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

using namespace GiNaC;

OpCount &OpCount::operator+=(const OpCount &o)
{
    add += o.add;
    mul += o.mul;
    div += o.div;
    call += o.call;
    return *this;
}

namespace {

enum Prec { SUM = 1, PRODUCT = 2, UNARY = 3 };

struct Writer {
    const CPrinter &pr;
    OpCount &ops;

    std::string wrap(const std::string &s, int inner, int outer) const { return inner < outer ? "(" + s + ")" : s; }

    // True if e prints with a leading minus: a negative number or a product with
    // a negative coefficient.
    static bool negative(const ex &e)
    {
        if (is_a<numeric>(e)) return ex_to<numeric>(e).is_negative();
        if (is_a<mul>(e)) {
            ex c = e.op(e.nops() - 1);
            return is_a<numeric>(c) && ex_to<numeric>(c).is_negative();
        }
        return false;
    }

    std::string number(const numeric &n) const
    {
        if (!n.is_real()) throw std::runtime_error("complex number in an expression");
        return pr.literal(n.to_double());
    }

    // Text of e, and the precedence of its outermost operator.
    std::string print(const ex &e, int &prec)
    {
        if (is_a<numeric>(e)) {
            const numeric &n = ex_to<numeric>(e);
            if (n.is_negative()) {
                prec = UNARY;
                ops.add++;
                return "-" + number(-n);
            }
            prec = UNARY;
            return number(n);
        }
        if (is_a<symbol>(e)) {
            prec = UNARY;
            return ex_to<symbol>(e).get_name();
        }
        if (is_a<constant>(e)) {
            prec = UNARY;
            return pr.literal(ex_to<numeric>(evalf(e)).to_double());
        }
        if (is_a<add>(e)) return sum(e, prec);
        if (is_a<mul>(e) || is_a<power>(e)) return product(e, prec);
        if (is_a<function>(e)) return call(e, prec);
        throw std::runtime_error("cannot print this expression as C");
    }

    std::string operand(const ex &e, int outer)
    {
        int p;
        std::string s = print(e, p);
        return wrap(s, p, outer);
    }

    std::string sum(const ex &e, int &prec)
    {
        std::string out;
        for (size_t i = 0; i < e.nops(); ++i) {
            ex term = e.op(i);
            bool neg = negative(term);
            std::string t = operand(neg ? ex(-term) : term, PRODUCT);
            if (i == 0) {
                out = neg ? "-" + t : t;
                if (neg) ops.add++;
            } else {
                out += neg ? " - " + t : " + " + t;
                ops.add++;
            }
        }
        prec = SUM;
        return out;
    }

    // x^n for integer n > 0, as a product.
    std::string repeated(const ex &base, long n)
    {
        std::string b = operand(base, UNARY);
        std::string out = b;
        for (long i = 1; i < n; ++i) {
            out += "*" + b;
            ops.mul++;
        }
        return out;
    }

    // A factor with positive exponent: its text and precedence.
    std::string factor(const ex &base, const numeric &exponent, int &prec)
    {
        if (exponent.is_integer()) {
            long n = exponent.to_long();
            prec = n == 1 ? 0 : PRODUCT;
            if (n == 1) return print(base, prec);
            return repeated(base, n);
        }
        if (exponent == numeric(1, 2)) {
            ops.call++;
            prec = UNARY;
            return pr.prefix + "_SQRT(" + operand(base, SUM) + ")";
        }
        if (exponent.is_rational() && exponent.denom() == 2) {
            // x^(k/2) = sqrt(x) * x^((k-1)/2)
            long k = exponent.numer().to_long();
            int p;
            std::string root = factor(base, numeric(1, 2), p);
            std::string rest = repeated(base, (k - 1) / 2);
            ops.mul++;
            prec = PRODUCT;
            return root + "*" + rest;
        }
        throw std::runtime_error("unsupported exponent in an expression");
    }

    std::string product(const ex &e, int &prec)
    {
        std::vector<std::pair<ex, numeric>> up, down;
        numeric coeff = 1;
        auto split = [&](const ex &f) {
            if (is_a<numeric>(f)) {
                coeff *= ex_to<numeric>(f);
            } else if (is_a<power>(f) && is_a<numeric>(f.op(1))) {
                numeric n = ex_to<numeric>(f.op(1));
                (n.is_negative() ? down : up).emplace_back(f.op(0), n.is_negative() ? -n : n);
            } else {
                up.emplace_back(f, numeric(1));
            }
        };
        if (is_a<mul>(e))
            for (size_t i = 0; i < e.nops(); ++i) split(e.op(i));
        else
            split(e);
        if (is_a<power>(e) && !is_a<numeric>(e.op(1))) throw std::runtime_error("symbolic exponent in an expression");

        bool neg = coeff.is_negative();
        if (neg) coeff = -coeff;
        std::vector<std::string> num;
        // A rational coefficient p/q prints as p and a divisor q, so 1/3 stays exact
        // in the last bit as far as C division allows.
        numeric cn = coeff.numer(), cd = coeff.denom();
        if (!coeff.is_rational()) num.push_back(number(coeff));
        else if (cn != 1) num.push_back(number(cn));
        for (auto &[base, n] : up) {
            int p;
            std::string s = factor(base, n, p);
            num.push_back(wrap(s, p, PRODUCT));
        }
        std::vector<std::string> den;
        if (coeff.is_rational() && cd != 1) den.push_back(number(cd));
        for (auto &[base, n] : down) {
            int p;
            std::string s = factor(base, n, p);
            den.push_back(wrap(s, p, PRODUCT));
        }
        std::string out;
        if (num.empty()) num.push_back(pr.literal(1.0));
        for (size_t i = 0; i < num.size(); ++i) {
            if (i) ops.mul++;
            out += (i ? "*" : "") + num[i];
        }
        if (!den.empty()) {
            std::string d;
            for (size_t i = 0; i < den.size(); ++i) {
                if (i) ops.mul++;
                d += (i ? "*" : "") + den[i];
            }
            ops.div++;
            out += "/" + (den.size() > 1 || d.find_first_of("*/") != std::string::npos ? "(" + d + ")" : d);
        }
        if (neg) {
            ops.add++;
            prec = UNARY;
            return "-" + (num.size() > 1 || !den.empty() ? "(" + out + ")" : out);
        }
        prec = PRODUCT;
        return out;
    }

    std::string call(const ex &e, int &prec)
    {
        std::string name = ex_to<function>(e).get_name();
        std::string macro;
        for (const char *f : {"sin", "cos", "tan", "atan", "atan2", "exp", "log"})
            if (name == f) macro = name;
        if (macro.empty()) throw std::runtime_error("function " + name + " cannot be printed as C");
        for (auto &ch : macro) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
        std::string args;
        for (size_t i = 0; i < e.nops(); ++i) args += (i ? ", " : "") + operand(e.op(i), SUM);
        ops.call++;
        prec = UNARY;
        return pr.prefix + "_" + macro + "(" + args + ")";
    }
};

}  // namespace

std::string CPrinter::literal(double v) const
{
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    std::string s = buf;
    // Shortest text that reads back as the same double keeps the files legible.
    for (int digits = 1; digits <= 17; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, v);
        if (std::strtod(buf, nullptr) == v) {
            s = buf;
            break;
        }
    }
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return prefix + "_LIT(" + s + ")";
}

std::string CPrinter::print(const ex &e, OpCount &ops) const
{
    Writer w{*this, ops};
    int prec;
    return w.print(e, prec);
}
