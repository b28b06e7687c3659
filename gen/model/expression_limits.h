// expression_limits.h: the size an expression may grow to, checked on its text
// before GiNaC reads it. GiNaC's parser evaluates as it reads (10^(10^10) is
// multiplied out there), so the check cannot wait for the parsed expression.
#ifndef GEN_EXPRESSION_LIMITS_H
#define GEN_EXPRESSION_LIMITS_H

#include <string>

// Throws gen_error at `where` if `exact` (an expression whose number literals
// are integers, as parse_expression hands them to GiNaC) holds more nodes than
// allowed, a power of a number whose exact value would have more digits than
// allowed, a power of anything else with a larger exponent than allowed or
// with a non-constant exponent, or a subexpression whose expansion would have
// more terms than allowed (model_bounds.h). `text` is the expression as
// written, for the message. A syntax error is left to GiNaC's parser.
void check_expression_limits(const std::string &exact, const std::string &text, const std::string &where);

#endif
