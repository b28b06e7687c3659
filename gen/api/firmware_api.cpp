// firmware_api.cpp: what the firmware API's derivations share.
#include "firmware_api.h"

using namespace GiNaC;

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
