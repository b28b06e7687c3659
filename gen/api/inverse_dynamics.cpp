// inverse_dynamics.cpp: the torques of a desired motion, tau from
// H nudot + h = E tau. tau = E^T (E E^T)^-1 (H nudot + h): the exact tau
// where E is square and invertible, the minimum-norm one where there are
// more independent inputs than velocities; absent where some direction of nu
// has no input (under-actuated), since no tau reaches an arbitrary nudot.
#include "firmware_api.h"
#include "names.h"
#include "linear.h"
#include "straight_line.h"

using namespace GiNaC;

Made make_inverse_dynamics(Derivation &d)
{
    const Mechanics &k = d.k;
    const ApiInputs &in = d.in;
    size_t n = k.nnu(), m = k.ntau();
    Rows E(n, exvector(m));
    for (size_t i = 0; i < n; ++i)
        for (size_t j = 0; j < m; ++j) E[i][j] = k.E(i, j);
    size_t rank = row_structure(E, k.angles).kept.size();
    if (rank < n) {
        return lacked("under-actuated: E = S^T B has rank " + std::to_string(rank) + " < " + std::to_string(n) +
                      " velocities, so not every nudot has a torque");
    }
    // H and h as reduced_mass and reduced_bias print them, by name; then the
    // LDL^T solve of E E^T y = H nudot + h on locals, since a symbolic
    // inverse multiplies out the steering angles.
    Locals L;
    std::vector<Assignment> Hh = find_function(d.fs, "reduced_mass").values, h = find_function(d.fs, "reduced_bias").values;
    Hh.insert(Hh.end(), h.begin(), h.end());
    exvector v = straight_line(Hh, L);
    for (size_t i = 0; i < n; ++i)
        for (size_t j = 0; j < m; ++j) E[i][j] = L.define(E[i][j]);
    Rows K(n, exvector(n)), f(n, exvector(1));
    for (size_t i = 0; i < n; ++i) {
        for (size_t j = 0; j <= i; ++j) {
            ex s = 0;
            for (size_t l = 0; l < m; ++l) s += E[i][l] * E[j][l];
            K[i][j] = K[j][i] = L.define(s);
        }
        ex s = v[n * n + i];
        for (size_t j = 0; j < n; ++j) s += v[i * n + j] * in.nudot.symbols[j];
        f[i][0] = s;
    }
    Rows y = spd_solve(K, f, L);
    matrix tau(m, 1);
    for (size_t t = 0; t < m; ++t) {
        ex s = 0;
        for (size_t i = 0; i < n; ++i) s += E[i][t] * y[i][0];
        tau(t, 0) = s;
    }
    std::string how = m == n ? "E is square: the exact tau = E^-1 (H nudot + h)"
                             : "more inputs than velocities: the minimum-norm tau";
    FunctionSpec id = matrix_function({in.state, in.nudot}, arg::tau, "tau[NTAU] = [" + symbol_list(k.tau) + "]", tau, {});
    id.locals = L.needed_by(id.values);
    return made(id, how);
}
