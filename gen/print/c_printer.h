// c_printer.h: canonical expressions (expr_ir.h) -> C99 expression text. Our
// own, because GiNaC's print_csrc drops reciprocals with floating exponents
// and writes pow(x, 2.0). Integer powers become products, x^(1/2) becomes
// sqrt, and every literal and math call goes through the model's macros so
// that one source compiles in double or in float.
#ifndef GEN_C_PRINTER_H
#define GEN_C_PRINTER_H

#include "expr_ir.h"

#include <ginac/ginac.h>
#include <map>
#include <string>

struct OpCount {
    size_t add = 0, mul = 0, div = 0, call = 0;  // add counts + - and negation
    size_t total() const { return add + mul + div + call; }
};

// Temporaries already defined that are integer powers, by (base, exponent):
// a power x^n is built from a defined x^k (x^3 = tmp*x with tmp = x*x;
// 1/d^3 = tmp4*tmp0, no division).
struct DefinedPowers {
    std::map<std::pair<size_t, long>, std::string> by_power;  // (base id, exponent) -> name
    void add(const Node *n, const std::string &name)
    {
        if (n->kind == Node::Pow && n->num.is_integer()) by_power[{n->kids[0]->id, n->num.to_long()}] = name;
    }
};

struct CPrinter {
    std::string prefix;  // upper-case model name: literals are PREFIX_LIT(x), calls PREFIX_SIN(x)
    const std::map<const Node *, std::string> *names = nullptr;  // temporaries, printed by name
    const DefinedPowers *defined = nullptr;

    std::string print(const Value &v, OpCount &ops) const;
    // The definition of a temporary: n itself, its operands by name where named.
    std::string define(const Node *n, OpCount &ops) const;
    // A one-off expression (no temporaries).
    std::string print(const GiNaC::ex &e, OpCount &ops) const;
    // A number as a literal of the model's scalar type, e.g. HILARE_LIT(0.5).
    std::string literal(double v) const;
};

#endif
