// checks.cpp: identities every derivation must satisfy, proven symbolically
// (zero tests modulo s^2 + c^2 = 1 after normal()).
#include "checks.h"
#include "error.h"

using namespace GiNaC;

namespace {

void require(bool ok, const std::string &source, const std::string &what)
{
    if (!ok) throw gen_error(source, "internal check failed: " + what);
}

bool is_zero_matrix(const matrix &a, const std::vector<Angle> &angles)
{
    for (unsigned i = 0; i < a.rows(); ++i)
        for (unsigned j = 0; j < a.cols(); ++j)
            if (!trig_is_zero(a(i, j), angles)) return false;
    return true;
}

bool symmetric(const matrix &a, const std::vector<Angle> &angles)
{
    return is_zero_matrix(ex_to<matrix>(a.sub(a.transpose())), angles);
}

bool free_of_theta(const matrix &a, const Angle &theta)
{
    for (unsigned i = 0; i < a.rows(); ++i)
        for (unsigned j = 0; j < a.cols(); ++j)
            if (a(i, j).has(theta.s) || a(i, j).has(theta.c)) return false;
    return true;
}

}  // namespace

void check_mechanics(const Mechanics &k, const std::string &source)
{
    require(is_zero_matrix(k.A.mul(k.S), k.angles), source, "A S != 0");
    matrix ns = k.N.mul(k.S);
    require(is_zero_matrix(ex_to<matrix>(ns.sub(ex_to<matrix>(unit_matrix(k.nnu())))), k.angles), source, "N S != I");
    require(symmetric(k.H, k.angles), source, "H is not symmetric");
    require(free_of_theta(k.H, k.angles[0]), source, "H depends on theta");
    require(free_of_theta(k.h, k.angles[0]), source, "h depends on theta");
}
