// c_printer.cpp: precedence-aware printing with operation counting. Throws
// std::runtime_error for what C cannot express.
#include "c_printer.h"
#include "names.h"

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <vector>

using namespace GiNaC;

namespace {

enum Prec { SUM = 1, PRODUCT = 2, UNARY = 3 };

struct Writer {
    const CPrinter &pr;
    OpCount &ops;

    bool named(const Node *n) const { return pr.names && pr.names->count(n); }
    std::string number(const numeric &n) const { return pr.literal(n.to_double()); }

    // Text of n (by name where it is a temporary, unless self_by_name is
    // false), and its outermost precedence.
    std::string node(const Node *n, int &prec, bool self_by_name = true)
    {
        if (self_by_name && named(n)) {
            prec = UNARY;
            return pr.names->at(n);
        }
        switch (n->kind) {
        case Node::Num:
            return signed_text(1, n, prec, self_by_name);
        case Node::Sym:
            prec = UNARY;
            return n->name;
        case Node::Add:
            return sum(n, prec);
        case Node::Mul:
        case Node::Pow:
            return magnitude(1, n, prec, self_by_name);
        case Node::Call:
            return call(n, prec);
        }
        throw std::runtime_error("unknown node");
    }

    static bool negative(const numeric &c, const Node *n)
    {
        return n->kind == Node::Num ? (c * n->num).is_negative() : c.is_negative();
    }

    // c * n with its sign. Unary minus binds tighter than * and / in C but
    // flips the sign exactly, so only a sum needs parentheses after it.
    std::string signed_text(const numeric &c, const Node *n, int &prec, bool self_by_name = true)
    {
        std::string s = magnitude(c, n, prec, self_by_name);
        if (!negative(c, n)) return s;
        ops.add++;
        std::string out = "-" + (prec < PRODUCT ? "(" + s + ")" : s);
        prec = UNARY;
        return out;
    }

    std::string sum(const Node *n, int &prec)
    {
        if (n->kids.size() == 1) return signed_text(n->coeffs[0], n->kids[0], prec);
        std::string out;
        for (size_t i = 0; i < n->kids.size(); ++i) {
            int p;
            bool neg = negative(n->coeffs[i], n->kids[i]);
            std::string t = magnitude(n->coeffs[i], n->kids[i], p);
            if (p < PRODUCT) t = "(" + t + ")";
            if (i == 0) out = neg ? "-" + t : t;
            else out += (neg ? " - " : " + ") + t;
            if (i || neg) ops.add++;
        }
        prec = SUM;
        return out;
    }

    // x^k for integer k > 0, as a product of k copies.
    std::string repeated(const Node *base, long k)
    {
        int p;
        std::string b = node(base, p);
        if (p < UNARY) b = "(" + b + ")";
        std::string out = b;
        for (long i = 1; i < k; ++i) {
            out += "*" + b;
            ops.mul++;
        }
        return out;
    }

    // Named powers base^(sign k), largest k first, that make up base^(sign n);
    // n is left with what they do not cover.
    std::vector<std::string> defined_powers(const Node *base, long &n, int sign, const Node *self)
    {
        std::vector<std::string> parts;
        if (!pr.defined) return parts;
        for (long k = n; k >= 1 && n > 0; --k) {
            if (sign > 0 && k == 1) break;  // x itself needs no name
            long e = sign * k;
            if (self && self->kind == Node::Pow && self->kids[0] == base && self->num == e) continue;  // not in its own definition
            auto it = pr.defined->by_power.find({base->id, e});
            if (it == pr.defined->by_power.end()) continue;
            while (n >= k) {
                parts.push_back(it->second);
                n -= k;
            }
        }
        return parts;
    }

    // base^e for e > 0.
    std::string factor(const Node *base, const numeric &e, int &prec, const Node *self = nullptr)
    {
        if (e.is_integer()) {
            long k = e.to_long();
            if (k == 1) return node(base, prec);
            std::vector<std::string> parts = defined_powers(base, k, 1, self);
            prec = PRODUCT;
            std::string out;
            for (auto &p : parts) out += (out.empty() ? "" : "*") + p;
            if (k > 0) out += (out.empty() ? "" : "*") + repeated(base, k);
            ops.mul += parts.size() - (k > 0 ? 0 : 1);
            if (parts.size() == 1 && k == 0) prec = UNARY;
            return out;
        }
        if (e.is_rational() && e.denom() == 2) {
            ops.call++;
            int p;
            std::string root = pr.prefix + "_SQRT(" + node(base, p) + ")";
            long k = e.numer().to_long();
            prec = UNARY;
            if (k == 1) return root;
            ops.mul++;
            prec = PRODUCT;
            return root + "*" + repeated(base, (k - 1) / 2);
        }
        throw std::runtime_error("unsupported exponent in an expression");
    }

    // |c| * n: numerator factors, then one division by the product of the
    // denominator factors.
    std::string magnitude(numeric c, const Node *n, int &prec, bool self_by_name = true)
    {
        if (n->kind == Node::Num && !(self_by_name && named(n))) {
            prec = UNARY;
            return number(abs(c * n->num));
        }
        c = abs(c);
        std::vector<std::pair<const Node *, numeric>> up, down;
        std::vector<const Node *> factors;
        if (n->kind == Node::Mul && !(self_by_name && named(n))) factors = n->kids;
        else factors = {n};
        for (const Node *f : factors) {
            bool self = f == n && !self_by_name;
            if (f->kind == Node::Pow && (self || !named(f))) {
                numeric e = f->num;
                (e.is_negative() ? down : up).emplace_back(f->kids[0], e.is_negative() ? -e : e);
            } else {
                up.emplace_back(f, numeric(1));
            }
        }
        // p/q with q a power of two is exact as one literal; other q divide,
        // which rounds once instead of twice.
        numeric q = c.is_rational() ? c.denom() : numeric(1), odd = q;
        while (odd > 1 && irem(odd, 2).is_zero()) odd = odd / 2;
        bool exact = c.is_rational() && odd == 1;
        std::vector<std::string> num, den;
        int single_prec = UNARY;
        if (!c.is_rational() || (exact && q != 1)) num.push_back(number(c));
        else if (c.numer() != 1) num.push_back(number(c.numer()));
        for (auto &[b, e] : up) {
            int p;
            std::string s = factor(b, e, p, self_by_name ? nullptr : n);
            single_prec = p;
            num.push_back(p < PRODUCT ? "(" + s + ")" : s);
        }
        if (c.is_rational() && !exact) den.push_back(number(q));
        const Node *self = self_by_name ? nullptr : n;
        for (auto &[b, e] : down) {
            long k = e.is_integer() ? e.to_long() : 0;
            std::vector<std::string> named_parts = defined_powers(b, k, -1, self);
            for (auto &np : named_parts) num.push_back(np);  // a defined 1/x^j: multiply
            if (named_parts.empty()) k = -1;                 // nothing defined: divide by all of it
            if (k == 0) continue;
            int p;
            std::string s = factor(b, k > 0 ? numeric(k) : e, p, self);
            den.push_back(p < PRODUCT ? "(" + s + ")" : s);
        }
        if (num.empty()) num.push_back(pr.literal(1.0));
        std::string out;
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
        prec = num.size() == 1 && den.empty() ? std::max<int>(single_prec, PRODUCT) : PRODUCT;
        if (num.size() == 1 && den.empty() && single_prec < PRODUCT) prec = UNARY;  // it is parenthesised
        return out;
    }

    std::string call(const Node *n, int &prec)
    {
        if (!find_math_function(n->name)) throw std::runtime_error("function " + n->name + " cannot be printed as C");
        std::string macro = n->name;
        for (auto &ch : macro) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
        std::string args;
        for (size_t i = 0; i < n->kids.size(); ++i) {
            int p;
            args += (i ? ", " : "") + node(n->kids[i], p);
        }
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
    // The shortest text that reads back as the same double keeps files legible.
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

std::string CPrinter::print(const Value &v, OpCount &ops) const
{
    Writer w{*this, ops};
    int prec;
    if (!v.node) {
        Node k(Node::Num);
        k.num = 1;
        return w.signed_text(v.coeff, &k, prec);
    }
    return w.signed_text(v.coeff, v.node, prec);
}

std::string CPrinter::define(const Node *n, OpCount &ops) const
{
    Writer w{*this, ops};
    int prec;
    return w.node(n, prec, false);
}

std::string CPrinter::print(const ex &e, OpCount &ops) const
{
    Arena arena;
    CPrinter plain{prefix, nullptr, nullptr};
    return plain.print(arena.convert(e), ops);
}
