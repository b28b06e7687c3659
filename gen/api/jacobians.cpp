// jacobians.cpp: derivatives of the state-space right-hand side, for an EKF,
// LQR or MPC (d state_dot / d state, d state_dot / d tau) and for
// calibration (d state_dot / d p). Forward-mode differentiation of rhs as
// printed, on its shared subexpressions (straight_line.h): differentiating
// the expanded rhs would square its size on steered robots. Angles
// differentiate through their sine and cosine symbols (trig.h: partial).
#include "firmware_api.h"
#include "names.h"
#include "straight_line.h"
#include "trig.h"

#include <functional>

using namespace GiNaC;

namespace {

// Entries (rows, from column `first`, `cols` of them) of J as outputs.
std::vector<Assignment> entries(const matrix &J, size_t first, size_t cols, const std::string &name)
{
    std::vector<Assignment> out;
    for (unsigned i = 0; i < J.rows(); ++i)
        for (size_t j = 0; j < cols; ++j) out.push_back({name + "[" + std::to_string(i * cols + j) + "]", J(i, first + j)});
    return out;
}

}  // namespace

// d/dx and d/dtau in one pass: one variable per state entry, then per input.
Made make_rhs_jacobian(Derivation &d)
{
    const Mechanics &k = d.k;
    size_t nq = k.nq(), nx = nq + k.nnu(), ntau = k.ntau();
    Locals xl;
    exvector f = straight_line(find_function(d.fs, "rhs").values, xl);
    matrix J = forward_derivatives(f, 0, nx + ntau, [&](const ex &e, size_t j) -> ex {
        if (j < nq) return partial(e, j, k.q, k.angles);
        if (j < nx) return e.diff(k.nu[j - nq]);
        return e.diff(k.tau[j - nx]);
    }, xl);
    FunctionSpec both;
    both.inputs = {d.in.state, d.in.tau};
    both.output = arg::Jx;
    both.rows = both.cols = nx;
    both.layout = "Jx[NX*NX], row-major";
    both.values = entries(J, 0, nx, arg::Jx);
    std::vector<Assignment> jtau = entries(J, nx, ntau, arg::Jtau);
    both.values.insert(both.values.end(), jtau.begin(), jtau.end());
    both.extra_outputs.push_back({arg::Jtau, "Jtau[NX*NTAU], row-major", nx, ntau});
    both.locals = xl.needed_by(both.values);
    return made(both);
}

Made make_rhs_param_jacobian(Derivation &d)
{
    const Mechanics &k = d.k;
    const Model &m = d.m;
    size_t nx = k.nq() + k.nnu(), np = m.params.size();
    // A radical (a square root of a polynomial in the angles' sines and
    // cosines, whose coefficients may be parameters) is a symbol of its own:
    // d sqrt(u) / dp = (du / dp) / (2 sqrt(u)).
    std::function<ex(const ex &, const symbol &)> by_param = [&](const ex &e, const symbol &p) {
        ex dp = e.has(p) ? derivative(e, p) : ex(0);
        for (const Angle &a : k.angles)
            if (a.is_radical() && e.has(a.s)) dp += derivative(e, a.s) * by_param(a.square, p) / (2 * a.s);
        return dp;
    };
    Locals pl;
    exvector f = straight_line(find_function(d.fs, "rhs").values, pl);
    matrix Jp = forward_derivatives(f, 0, np, [&](const ex &e, size_t j) { return by_param(e, m.params[j].sym); }, pl);
    FunctionSpec sens;
    sens.inputs = {d.in.state, d.in.tau};
    sens.output = arg::Jp;
    sens.rows = nx;
    sens.cols = np;
    sens.layout = "Jp[NX*NPARAM], row-major";
    sens.values = entries(Jp, 0, np, arg::Jp);
    sens.locals = pl.needed_by(sens.values);
    return made(sens);
}
