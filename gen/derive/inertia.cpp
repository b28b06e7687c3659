// inertia.cpp: H = S^T M S must be positive definite (see inertia.h).
#include "inertia.h"
#include "error.h"
#include "expression.h"
#include "model_bounds.h"

#include <cmath>
#include <vector>

using namespace GiNaC;

namespace {

// Castor angles at which H is evaluated: generic values, no multiple of
// pi/2, distinct for each castor, so that no symmetry of the model hides a
// singularity and none is created by one.
double sample_angle(size_t sample, size_t castor)
{
    static const double base[] = {0.3, 1.9, -2.4};
    return base[sample] + 0.7 * static_cast<double>(castor);
}

}  // namespace

void check_inertia(const Model &m, const Mechanics &k)
{
    const size_t n = k.nnu();
    exmap defaults = m.defaults();
    for (size_t sample = 0; sample < 3; ++sample) {
        exmap at = defaults;
        for (size_t c = 1; c < k.angles.size(); ++c) {
            if (k.angles[c].is_radical()) continue;
            double b = sample_angle(sample, c - 1);
            at[k.q[k.angles[c].index]] = b;  // an expression may hold the angle itself (delta^2)
            at[k.angles[c].s] = std::sin(b);
            at[k.angles[c].c] = std::cos(b);
        }
        for (auto &a : k.angles)
            if (a.is_radical()) at[a.s] = std::sqrt(evaluate_number(a.square.subs(at), m.source + ": H"));
        std::vector<double> H(n * n);
        for (size_t i = 0; i < n; ++i)
            for (size_t j = 0; j < n; ++j) H[i * n + j] = evaluate_number(k.H(i, j).subs(at, subs_options::no_pattern), m.source + ": H");
        // Cholesky: pivot j is the inertia velocity j adds beyond the ones
        // before it; below definiteness_threshold, no inertia at all.
        double diag_max = 0;
        for (size_t j = 0; j < n; ++j) diag_max = std::fmax(diag_max, H[j * n + j]);
        for (size_t j = 0; j < n; ++j) {
            double d = H[j * n + j];
            for (size_t q = 0; q < j; ++q) d -= H[j * n + q] * H[j * n + q];
            if (!(d > definiteness_threshold * diag_max)) {
                size_t neta = k.velocities.size();
                long line = j < m.velocities.size() ? m.velocities[j].line
                            : j >= neta                 ? m.steering[j - neta].line
                                                        : 0;
                throw gen_error(at_line(m.source, line),
                                "velocity '" + k.nu[j].get_name() + "' has no inertia: the reduced mass matrix H is singular at the "
                                "default parameters (give the platform or the wheels that move with it mass or inertia)");
            }
            d = std::sqrt(d);
            H[j * n + j] = d;
            for (size_t i = j + 1; i < n; ++i) {
                double s = H[i * n + j];
                for (size_t q = 0; q < j; ++q) s -= H[i * n + q] * H[j * n + q];
                H[i * n + j] = s / d;
            }
        }
    }
}
