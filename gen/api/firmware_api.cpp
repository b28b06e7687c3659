// firmware_api.cpp: the firmware API in the header's order.
#include "firmware_api.h"

using namespace GiNaC;

void firmware_functions(const Model &m, const Mechanics &k, const ApiInputs &in, const FunctionSelection &build,
                        std::vector<FunctionSpec> &fs, std::vector<OmittedFunction> &omitted)
{
    ground_force_functions(m, k, in, build, fs, omitted);
    if (build.has("inverse_dynamics")) inverse_dynamics_function(k, in, fs, omitted);
    jacobian_functions(m, k, in, build, fs);
    odometry_functions(k, in, build, fs, omitted);
}

matrix generalised_acceleration(const Mechanics &k, const exvector &nudot)
{
    exvector qd(k.nq());
    for (size_t i = 0; i < k.nq(); ++i) {
        ex v = 0;
        for (size_t j = 0; j < k.nnu(); ++j) v += k.S(i, j) * k.nu[j];
        qd[i] = v;
    }
    matrix qdd(k.nq(), 1);
    for (size_t i = 0; i < k.nq(); ++i) {
        ex a = 0;
        for (size_t j = 0; j < k.nnu(); ++j) a += along(k.S(i, j), k.q, k.angles, qd) * k.nu[j] + k.S(i, j) * nudot[j];
        qdd(i, 0) = a;
    }
    return qdd;
}
