// A C++17 program that uses the generated C as a firmware or tool author
// would: include hilare.h, link against hilare.c compiled as C. It fails to
// link if the header loses its extern "C" guard, and checks that the name
// tables and a call through the C ABI give sensible results.
#include "hilare.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>
#include <string>

namespace {

int failures = 0;

void expect(bool ok, const std::string &what)
{
    std::printf("%s %s\n", ok ? "ok  " : "FAIL", what.c_str());
    if (!ok) ++failures;
}

template <size_t N>
bool distinct(const char *const (&names)[N])
{
    std::set<std::string> seen;
    for (const char *n : names)
        if (!n || !*n || !seen.insert(n).second) return false;
    return true;
}

}  // namespace

int main()
{
    static_assert(sizeof hilare_state_names / sizeof *hilare_state_names == HILARE_NX, "one name per state entry");
    static_assert(sizeof hilare_input_names / sizeof *hilare_input_names == HILARE_NTAU, "one name per input");
    static_assert(sizeof hilare_param_names / sizeof *hilare_param_names == HILARE_NPARAM, "one name per parameter");
    expect(distinct(hilare_state_names) && distinct(hilare_input_names) && distinct(hilare_param_names),
           "name tables hold distinct, non-empty names");

    hilare_params p;
    hilare_params_default(&p);
    std::array<hilare_real, HILARE_NX> x{}, xdot{};
    std::array<hilare_real, HILARE_NTAU> tau{};

    // At rest without torque nothing moves: every derivative is exactly zero.
    xdot.fill(1);
    hilare_rhs(x.data(), tau.data(), &p, xdot.data());
    bool rest = true;
    for (hilare_real v : xdot) rest = rest && v == 0;
    expect(rest, "hilare_rhs at rest without torque gives xdot = 0");

    // A torque on the first input accelerates: some nudot becomes nonzero
    // and finite (E has no zero column: every input drives a wheel).
    tau[0] = 1;
    hilare_rhs(x.data(), tau.data(), &p, xdot.data());
    bool moves = false, finite = true;
    for (size_t i = HILARE_NQ; i < HILARE_NX; ++i) {
        moves = moves || xdot[i] != 0;
        finite = finite && std::isfinite(xdot[i]);
    }
    expect(moves && finite, "a torque on " + std::string(hilare_input_names[0]) + " gives a finite, nonzero nudot");

    // The kinetic energy of any nonzero nu is positive (H is positive definite).
    for (size_t i = HILARE_NQ; i < HILARE_NX; ++i) x[i] = 0.5;
    hilare_real T = hilare_kinetic_energy(x.data(), &p);
    expect(T > 0 && std::isfinite(T), "hilare_kinetic_energy is positive for nonzero nu");

    std::printf("cxx_consumer: %d failures\n", failures);
    return failures ? 1 : 0;
}
