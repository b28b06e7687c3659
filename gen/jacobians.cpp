// jacobians.cpp: derivatives of the state-space right-hand side, for an EKF,
// LQR or MPC (d state_dot / d state, d state_dot / d tau) and for
// calibration (d state_dot / d p). Angles differentiate through their sine
// and cosine symbols (trig.h: partial).
#include "firmware_api.h"

using namespace GiNaC;

namespace {

exvector rhs_entries(const Mechanics &k)
{
    exvector f;
    for (size_t i = 0; i < k.nq(); ++i) {
        ex v = 0;
        for (size_t j = 0; j < k.nnu(); ++j) v += k.S(i, j) * k.nu[j];
        f.push_back(v);
    }
    f.insert(f.end(), k.nudot.begin(), k.nudot.end());
    return f;
}

}  // namespace

void jacobian_functions(const Model &m, const Mechanics &k, const ApiInputs &in, std::vector<FunctionSpec> &fs)
{
    exvector f = rhs_entries(k);
    size_t nx = f.size(), nq = k.nq(), ntau = k.ntau();
    matrix Jx(nx, nx), Jtau(nx, ntau), Jp(nx, m.params.size());
    for (size_t i = 0; i < nx; ++i) {
        for (size_t j = 0; j < nq; ++j) Jx(i, j) = partial(f[i], j, k.q, k.angles);
        for (size_t j = 0; j < k.nnu(); ++j) Jx(i, nq + j) = f[i].diff(k.nu[j]);
        for (size_t j = 0; j < ntau; ++j) Jtau(i, j) = f[i].diff(k.tau[j]);
        for (size_t j = 0; j < m.params.size(); ++j) Jp(i, j) = f[i].diff(m.params[j].sym);
    }
    FunctionSpec both = matrix_function("rhs_jacobian",
                                        "Jacobians of rhs: Jx = d state_dot / d state and Jtau = d state_dot / d tau, row-major, "
                                        "for linearisation: delta state_dot = Jx delta state + Jtau delta tau.",
                                        {in.state, in.tau}, "Jx", "Jx[NX*NX], row-major", Jx, {});
    FunctionSpec second = matrix_function("", "", {}, "Jtau", "", Jtau, {});
    both.values.insert(both.values.end(), second.values.begin(), second.values.end());
    both.extra_outputs.push_back({"Jtau", "Jtau[NX*NTAU], row-major"});
    fs.push_back(both);
    fs.push_back(matrix_function("rhs_param_jacobian",
                                 "Sensitivity of rhs to the parameters: Jp = d state_dot / d p, row-major, one column per field "
                                 "of the params struct in its order, each field varied alone (a default that is an "
                                 "expression of other parameters is not followed).",
                                 {in.state, in.tau}, "Jp", "Jp[NX*NPARAM], row-major", Jp, {}));
}
