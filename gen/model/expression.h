// expression.h: reading the expressions inside model files.
#ifndef GEN_EXPRESSION_H
#define GEN_EXPRESSION_H

#include <ginac/ginac.h>
#include <string>

// Parse `text` with GiNaC's parser, knowing only the symbols in `known` and the
// constant pi. Decimal literals become exact rationals (0.1 -> 1/10), so the
// derivation never sees a floating-point number. Throws gen_error at `where`.
GiNaC::ex parse_expression(const std::string &text, const GiNaC::symtab &known,
                           const std::string &where);

// The shortest decimal text that reads back as v (TOML floats arrive as double).
std::string shortest_decimal(double v);

// Evaluate a parameter-free expression to a finite double; throws gen_error.
double evaluate_number(const GiNaC::ex &e, const std::string &where);

#endif
