// inverse_dynamics.cpp: the torques of a desired motion, tau from
// H nudot + h = E tau. Exact where E is square and invertible; the
// minimum-norm tau = E^T (E E^T)^-1 (H nudot + h) where there are more
// independent inputs than velocities; absent where some direction of nu has
// no input (under-actuated), since no tau reaches an arbitrary nudot.
#include "firmware_api.h"
#include "linear.h"

using namespace GiNaC;

void inverse_dynamics_function(const Mechanics &k, const ApiInputs &in, std::vector<FunctionSpec> &fs,
                               std::vector<OmittedFunction> &omitted)
{
    size_t n = k.nnu(), m = k.ntau();
    Rows E(n, exvector(m));
    for (size_t i = 0; i < n; ++i)
        for (size_t j = 0; j < m; ++j) E[i][j] = k.E(i, j);
    size_t rank = row_structure(E, k.angles).kept.size();
    if (rank < n) {
        omitted.push_back({"inverse_dynamics", "under-actuated: E = S^T B has rank " + std::to_string(rank) + " < " +
                                                   std::to_string(n) + " velocities, so not every nudot has a torque"});
        return;
    }
    exvector f(n);  // H nudot + h
    for (size_t i = 0; i < n; ++i) {
        f[i] = k.h(i, 0);
        for (size_t j = 0; j < n; ++j) f[i] += k.H(i, j) * in.nudot.symbols[j];
    }
    // Y = (E E^T)^-1, or E^-1 when square; tau = E^T Y f, or Y f.
    Rows K(n, exvector(n)), I(n, exvector(n, 0)), Y;
    for (size_t i = 0; i < n; ++i) {
        I[i][i] = 1;
        for (size_t j = 0; j < n; ++j) {
            ex s = 0;
            if (m == n) s = E[i][j];
            else
                for (size_t l = 0; l < m; ++l) s += E[i][l] * E[j][l];
            K[i][j] = trig_reduce(s, k.angles);
        }
    }
    if (!symbolic_solve(K, I, k.angles, Y)) {
        omitted.push_back({"inverse_dynamics", "E E^T is singular"});
        return;
    }
    matrix tau(m, 1);
    for (size_t t = 0; t < m; ++t) {
        ex s = 0;
        for (size_t i = 0; i < n; ++i) {
            ex coeff = 0;
            if (m == n) coeff = Y[t][i];
            else
                for (size_t l = 0; l < n; ++l) coeff += E[l][t] * Y[l][i];
            s += trig_reduce(coeff, k.angles) * f[i];
        }
        tau(t, 0) = s;
    }
    std::string how = m == n ? "E is square: the exact tau = E^-1 (H nudot + h)"
                             : "more inputs than velocities: the minimum-norm tau = E^T (E E^T)^-1 (H nudot + h)";
    fs.push_back(matrix_function("inverse_dynamics",
                                 "Torques for a desired motion: tau from H nudot + h = E tau (paper eq. 3); " + how + ".",
                                 {in.state, in.nudot}, "tau", "tau[NTAU] = [" + symbol_list(k.tau) + "]", tau, in.nus));
}
