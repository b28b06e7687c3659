// horner.cpp: recursive Horner nesting.
#include "horner.h"

using namespace GiNaC;

namespace {

ex nest(const ex &e, const std::vector<symbol> &vars, size_t i)
{
    if (i == vars.size()) return collect_common_factors(e);
    const symbol &x = vars[i];
    if (!e.has(x)) return nest(e, vars, i + 1);
    int lo = e.ldegree(x), hi = e.degree(x);
    if (lo < 0) return collect_common_factors(e);  // not a polynomial in x: leave it
    ex result = 0;
    for (int k = hi; k >= lo; --k) result = result * x + nest(e.coeff(x, k), vars, i + 1);
    return lo > 0 ? result * pow(x, lo) : result;
}

}  // namespace

ex horner(const ex &e, const std::vector<symbol> &vars)
{
    return nest(e.expand(), vars, 0);
}
