// odometry.cpp: wheel rates from the state, and the reverse, the
// dead-reckoning step: the least-squares nu from measured wheel rates.
#include "firmware_api.h"
#include "names.h"
#include "linear.h"
#include "straight_line.h"

#include <algorithm>

using namespace GiNaC;

void odometry_functions(const Mechanics &k, const ApiInputs &in, const FunctionSelection &build,
                        std::vector<FunctionSpec> &fs, std::vector<OmittedFunction> &omitted)
{
    // q = [pose, castor angles, steering coordinates, wheel angles], and
    // nu = [eta; zeta] with zeta the steering rates.
    size_t ns = k.steer_q.size(), first = 3 + k.castor_q.size() + ns, nw = k.nq() - first, n = k.nnu(), neta = n - ns;
    matrix rates(nw, 1);
    std::vector<symbol> wheel, measured;
    for (size_t i : k.steer_q) measured.push_back(k.qdot[i]);
    for (size_t w = 0; w < nw; ++w) {
        ex v = 0;
        for (size_t j = 0; j < n; ++j) v += k.S(first + w, j) * k.nu[j];
        rates(w, 0) = v;
        wheel.push_back(k.qdot[first + w]);
    }
    measured.insert(measured.end(), wheel.begin(), wheel.end());
    if (build.has("wheel_speeds"))
        fs.push_back(matrix_function("wheel_speeds", "Wheel rates phidot = S_phi nu: the rows of qdot = S nu for the wheel angles.",
                                     {in.state}, arg::dphi, "dphi[NWHEEL] = [" + symbol_list(wheel) + "]",
                                     rates, in.nus));
    if (!build.has("odometry")) return;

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
        omitted.push_back({"odometry", "the wheel rates do not determine the platform velocities"});
        return;
    }
    // The normal equations, solved by LDL^T on locals: a symbolic inverse
    // would multiply out the steering angles.
    Locals L;
    Rows Se, K(neta, exvector(neta)), R(neta, exvector(1));
    exvector residual;
    for (size_t w : used) {
        exvector row(neta);
        for (size_t j = 0; j < neta; ++j) row[j] = L.define(k.S(first + w, j));
        Se.push_back(row);
        ex d = wheel[w];
        for (size_t z = 0; z < ns; ++z) d -= k.S(first + w, neta + z) * measured[z];
        residual.push_back(d);
    }
    for (size_t i = 0; i < neta; ++i) {
        for (size_t j = 0; j <= i; ++j) {
            ex s = 0;
            for (auto &row : Se) s += row[i] * row[j];
            K[i][j] = K[j][i] = L.define(s);
        }
        ex s = 0;
        for (size_t w = 0; w < used.size(); ++w) s += Se[w][i] * residual[w];
        R[i][0] = s;
    }
    // The normal equations square S_e's condition number; one step of
    // refinement on the residual (the corrected semi-normal equations)
    // brings the error of a consistent fit back to about cond(S_e) eps.
    Ldl factors = ldl_factor(K, L);
    Rows X = ldl_solve(factors, R, L), R2(neta, exvector(1));
    exvector left(used.size());
    for (size_t w = 0; w < used.size(); ++w) {
        ex d = residual[w];
        for (size_t j = 0; j < neta; ++j) d -= Se[w][j] * X[j][0];
        left[w] = L.define(d);
    }
    for (size_t i = 0; i < neta; ++i) {
        ex s = 0;
        for (size_t w = 0; w < used.size(); ++w) s += Se[w][i] * left[w];
        R2[i][0] = s;
    }
    Rows dX = ldl_solve(factors, R2, L);
    for (size_t i = 0; i < neta; ++i) X[i][0] = X[i][0] + dX[i][0];
    matrix nu(n, 1);
    for (size_t i = 0; i < neta; ++i) nu(i, 0) = X[i][0];
    for (size_t z = 0; z < ns; ++z) nu(neta + z, 0) = measured[z];
    std::string which = driven ? "the driven wheels" : "all wheels (the driven ones alone do not determine them)";
    FunctionSpec odo = matrix_function(
        "odometry",
        "Dead reckoning: nu from measured rates. The steering rates zeta are taken as measured; the platform "
        "velocities eta are the least-squares fit (S_e^T S_e)^-1 S_e^T (dphi - S_z zeta) to the wheel rates of " + which +
            ", S_e and S_z the eta and zeta columns of their rows of S at q. Rates of the other wheels are read but "
            "not used. Exact on the constraint manifold.",
        {in.q, InputArray{arg::dphi_measured, measured,
                          "dphi_measured[NSTEER+NWHEEL] = [" + symbol_list(measured) + "]: steering, then wheel rates"}},
        arg::nu, "nu[NNU] = [" + symbol_list(k.nu) + "]", nu, {});
    odo.locals = L.needed_by(odo.values);
    fs.push_back(odo);
}
