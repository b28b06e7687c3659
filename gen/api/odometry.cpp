// odometry.cpp: wheel rates from the state, and the reverse, the
// dead-reckoning step: the least-squares nu from measured wheel rates.
#include "firmware_api.h"
#include "names.h"
#include "linear.h"
#include "straight_line.h"

#include <algorithm>

using namespace GiNaC;

namespace {

// q = [pose, castor angles, steering coordinates, wheel angles]: the index
// in q of the first wheel angle.
size_t first_wheel(const Mechanics &k) { return 3 + k.castor_q.size() + k.steer_q.size(); }

// The wheel angles' rates, qdot of each.
std::vector<symbol> wheel_rates(const Mechanics &k)
{
    return std::vector<symbol>(k.qdot.begin() + static_cast<long>(first_wheel(k)), k.qdot.end());
}

// The least-squares x of Se x = residual by the normal equations, on
// locals. They square Se's condition number; one step of refinement on the
// residual (the corrected semi-normal equations) brings the error of a
// consistent fit back to about cond(Se) eps.
Rows refined_fit(const Rows &Se, const exvector &residual, Locals &L)
{
    size_t neta = Se.empty() ? 0 : Se[0].size(), nrow = Se.size();
    Rows K(neta, exvector(neta)), R(neta, exvector(1));
    for (size_t i = 0; i < neta; ++i) {
        for (size_t j = 0; j <= i; ++j) {
            ex s = 0;
            for (auto &row : Se) s += row[i] * row[j];
            K[i][j] = K[j][i] = L.define(s);
        }
        ex s = 0;
        for (size_t w = 0; w < nrow; ++w) s += Se[w][i] * residual[w];
        R[i][0] = s;
    }
    Ldl factors = ldl_factor(K, L);
    Rows X = ldl_solve(factors, R, L), R2(neta, exvector(1));
    exvector left(nrow);
    for (size_t w = 0; w < nrow; ++w) {
        ex d = residual[w];
        for (size_t j = 0; j < neta; ++j) d -= Se[w][j] * X[j][0];
        left[w] = L.define(d);
    }
    for (size_t i = 0; i < neta; ++i) {
        ex s = 0;
        for (size_t w = 0; w < nrow; ++w) s += Se[w][i] * left[w];
        R2[i][0] = s;
    }
    Rows dX = ldl_solve(factors, R2, L);
    for (size_t i = 0; i < neta; ++i) X[i][0] = X[i][0] + dX[i][0];
    return X;
}

}  // namespace

Made make_wheel_speeds(Derivation &d)
{
    const Mechanics &k = d.k;
    size_t first = first_wheel(k), nw = k.nq() - first;
    matrix rates(nw, 1);
    for (size_t w = 0; w < nw; ++w) {
        ex v = 0;
        for (size_t j = 0; j < k.nnu(); ++j) v += k.S(first + w, j) * k.nu[j];
        rates(w, 0) = v;
    }
    return made(matrix_function({d.in.state}, arg::dphi, "dphi[NWHEEL] = [" + symbol_list(wheel_rates(k)) + "]", rates,
                                d.in.nus));
}

Made make_odometry(Derivation &d)
{
    // nu = [eta; zeta] with zeta the steering rates.
    const Mechanics &k = d.k;
    const ApiInputs &in = d.in;
    size_t ns = k.steer_q.size(), first = first_wheel(k), nw = k.nq() - first, n = k.nnu(), neta = n - ns;
    std::vector<symbol> wheel = wheel_rates(k), measured;
    for (size_t i : k.steer_q) measured.push_back(k.qdot[i]);
    measured.insert(measured.end(), wheel.begin(), wheel.end());

    // zeta is measured (the steering encoders); eta is the least-squares fit
    // of the wheel rates less zeta's share, over the driven wheels when their
    // rates determine eta (the usual encoders), otherwise over all wheels:
    // eta = (S_e^T S_e)^-1 S_e^T (dphi - S_z zeta), S_e and S_z the wheel rows'
    // eta and zeta columns.
    auto rows_of = [&](bool driven_only) {
        std::vector<size_t> w;
        for (size_t i = 0; i < nw; ++i)
            if (!driven_only || std::find(k.driven_q.begin(), k.driven_q.end(), first + i) != k.driven_q.end()) w.push_back(i);
        return w;
    };
    std::vector<size_t> used = rows_of(true);
    auto rank_of = [&](const std::vector<size_t> &w) {
        Rows r;
        for (size_t i : w) {
            exvector row(neta);
            for (size_t j = 0; j < neta; ++j) row[j] = k.S(first + i, j);
            r.push_back(row);
        }
        return row_structure(r, k.angles).kept.size();
    };
    bool driven = rank_of(used) == neta;
    if (!driven) used = rows_of(false);
    if (rank_of(used) < neta) {
        return lacked("the wheel rates do not determine the platform velocities");
    }
    // The normal equations, solved by LDL^T on locals: a symbolic inverse
    // would multiply out the steering angles.
    Locals L;
    Rows Se;
    exvector residual;
    for (size_t w : used) {
        exvector row(neta);
        for (size_t j = 0; j < neta; ++j) row[j] = L.define(k.S(first + w, j));
        Se.push_back(row);
        ex d = wheel[w];
        for (size_t z = 0; z < ns; ++z) d -= k.S(first + w, neta + z) * measured[z];
        residual.push_back(d);
    }
    Rows X = refined_fit(Se, residual, L);
    matrix nu(n, 1);
    for (size_t i = 0; i < neta; ++i) nu(i, 0) = X[i][0];
    for (size_t z = 0; z < ns; ++z) nu(neta + z, 0) = measured[z];
    std::string which = driven ? "the driven wheels" : "all wheels (the driven ones alone do not determine them)";
    FunctionSpec odo = matrix_function(
        {in.q, InputArray{arg::dphi_measured, measured,
                          "dphi_measured[NSTEER+NWHEEL] = [" + symbol_list(measured) + "]: steering, then wheel rates"}},
        arg::nu, "nu[NNU] = [" + symbol_list(k.nu) + "]", nu, {});
    odo.locals = L.needed_by(odo.values);
    return made(odo, which);
}
