// odometry.cpp: wheel rates from the state, and the reverse, the
// dead-reckoning step: the least-squares nu from measured wheel rates.
#include "firmware_api.h"
#include "linear.h"

#include <algorithm>

using namespace GiNaC;

void odometry_functions(const Mechanics &k, const ApiInputs &in, std::vector<FunctionSpec> &fs,
                        std::vector<OmittedFunction> &omitted)
{
    // The wheel angles are the last coordinates of q, one per wheel.
    size_t nw = k.nq() - 3 - k.castor_q.size(), first = 3 + k.castor_q.size(), n = k.nnu();
    matrix rates(nw, 1);
    std::vector<symbol> measured;
    for (size_t w = 0; w < nw; ++w) {
        ex v = 0;
        for (size_t j = 0; j < n; ++j) v += k.S(first + w, j) * k.nu[j];
        rates(w, 0) = v;
        measured.push_back(k.qdot[first + w]);
    }
    fs.push_back(matrix_function("wheel_speeds", "Wheel rates phidot = S_phi nu: the rows of qdot = S nu for the wheel angles.",
                                 {in.state}, "dphi", "dphi[NWHEEL] = [" + symbol_list(measured) + "]",
                                 rates, in.nus));

    // Least squares over the driven wheels when their rates determine nu
    // (the usual encoders), otherwise over all wheels: nu = (S_w^T S_w)^-1 S_w^T dphi.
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
            exvector row(n);
            for (size_t j = 0; j < n; ++j) row[j] = k.S(first + i, j);
            r.push_back(row);
        }
        return row_structure(r, k.angles).kept.size();
    };
    bool driven = rank_of(used) == n;
    if (!driven) used = rows_of(false);
    if (rank_of(used) < n) {
        omitted.push_back({"odometry", "the wheel rates do not determine nu"});
        return;
    }
    Rows K(n, exvector(n)), I(n, exvector(n, 0)), Y;
    for (size_t i = 0; i < n; ++i) {
        I[i][i] = 1;
        for (size_t j = 0; j < n; ++j) {
            ex s = 0;
            for (size_t w : used) s += k.S(first + w, i) * k.S(first + w, j);
            K[i][j] = trig_reduce(s, k.angles);
        }
    }
    if (!symbolic_solve(K, I, k.angles, Y)) {
        omitted.push_back({"odometry", "S_w^T S_w is singular"});
        return;
    }
    matrix nu(n, 1);
    for (size_t i = 0; i < n; ++i) {
        ex s = 0;
        for (size_t w : used) {
            ex coeff = 0;
            for (size_t j = 0; j < n; ++j) coeff += Y[i][j] * k.S(first + w, j);
            s += trig_reduce(coeff, k.angles) * measured[w];
        }
        nu(i, 0) = s;
    }
    std::string which = driven ? "the driven wheels" : "all wheels (the driven ones alone do not determine nu)";
    fs.push_back(matrix_function(
        "odometry",
        "Dead reckoning: the least-squares nu = (S_w^T S_w)^-1 S_w^T dphi from the measured rates of " + which +
            ", S_w their rows of S at q. Rates of the other wheels are read but not used. Exact on the constraint manifold.",
        {in.q, InputArray{"dphi_measured", measured, "dphi_measured[NWHEEL] = [" + symbol_list(measured) + "]"}},
        "nu", "nu[NNU] = [" + symbol_list(k.nu) + "]", nu, in.trig));
}
