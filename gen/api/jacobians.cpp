// jacobians.cpp: derivatives of the state-space right-hand side, for an EKF,
// LQR or MPC (d state_dot / d state, d state_dot / d tau) and for
// calibration (d state_dot / d p). Forward-mode differentiation of rhs as
// printed, on its shared subexpressions (straight_line.h): differentiating
// the expanded rhs would square its size on steered robots. Angles
// differentiate through their sine and cosine symbols (trig.h: partial).
#include "firmware_api.h"
#include "names.h"
#include "straight_line.h"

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

void jacobian_functions(const Model &m, const Mechanics &k, const ApiInputs &in, const FunctionSelection &build,
                        std::vector<FunctionSpec> &fs)
{
    bool state = build.has("rhs_jacobian"), params = build.has("rhs_param_jacobian");
    if (!state && !params) return;
    const std::vector<Assignment> rhs = find_function(fs, "rhs").values;  // a copy: fs grows below
    size_t nq = k.nq(), nx = nq + k.nnu(), ntau = k.ntau(), np = m.params.size();
    exvector f;

    // d/dx and d/dtau in one pass: one variable per state entry, then per input.
    if (state) {
        Locals xl;
        f = straight_line(rhs, xl);
        matrix J = forward_derivatives(f, 0, nx + ntau, [&](const ex &e, size_t j) -> ex {
            if (j < nq) return partial(e, j, k.q, k.angles);
            if (j < nx) return e.diff(k.nu[j - nq]);
            return e.diff(k.tau[j - nx]);
        }, xl);
        FunctionSpec both{"rhs_jacobian",
                          "Jacobians of rhs: Jx = d state_dot / d state and Jtau = d state_dot / d tau, row-major, "
                          "for linearisation: delta state_dot = Jx delta state + Jtau delta tau.",
                          {in.state, in.tau}, arg::Jx, nx, nx, "Jx[NX*NX], row-major", entries(J, 0, nx, arg::Jx), {}, {}, {}};
        std::vector<Assignment> jtau = entries(J, nx, ntau, arg::Jtau);
        both.values.insert(both.values.end(), jtau.begin(), jtau.end());
        both.extra_outputs.push_back({arg::Jtau, "Jtau[NX*NTAU], row-major"});
        both.locals = xl.needed_by(both.values);
        fs.push_back(both);
    }
    if (!params) return;

    // A radical (a square root of a polynomial in the angles' sines and
    // cosines, whose coefficients may be parameters) is a symbol of its own:
    // d sqrt(u) / dp = (du / dp) / (2 sqrt(u)).
    std::function<ex(const ex &, const symbol &)> by_param = [&](const ex &e, const symbol &p) {
        ex d = e.diff(p);
        for (const Angle &a : k.angles)
            if (a.is_radical() && e.has(a.s)) d += e.diff(a.s) * by_param(a.square, p) / (2 * a.s);
        return d;
    };
    Locals pl;
    f = straight_line(rhs, pl);
    matrix Jp = forward_derivatives(f, 0, np, [&](const ex &e, size_t j) { return by_param(e, m.params[j].sym); }, pl);
    FunctionSpec sens{"rhs_param_jacobian",
                      "Sensitivity of rhs to the parameters: Jp = d state_dot / d p, row-major, one column per field "
                      "of the params struct in its order, each field varied alone (a default that is an "
                      "expression of other parameters is not followed).",
                      {in.state, in.tau}, arg::Jp, nx, np, "Jp[NX*NPARAM], row-major", entries(Jp, 0, np, arg::Jp), {}, {}, {}};
    sens.locals = pl.needed_by(sens.values);
    fs.push_back(sens);
}
