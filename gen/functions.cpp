// functions.cpp: the generated API, one entry per function of generated/<name>.h.
#include "functions.h"
#include "firmware_api.h"
#include "horner.h"

using namespace GiNaC;

namespace {

std::string join(const std::vector<std::string> &names, size_t from = 0)
{
    std::string out;
    for (size_t i = from; i < names.size(); ++i) out += (i > from ? ", " : "") + names[i];
    return out;
}

std::vector<std::string> names_of(const std::vector<symbol> &s)
{
    std::vector<std::string> n;
    for (auto &x : s) n.push_back(x.get_name());
    return n;
}

}  // namespace

std::string symbol_list(const std::vector<symbol> &s) { return join(names_of(s)); }

FunctionSpec matrix_function(const std::string &name, const std::string &doc, std::vector<InputArray> inputs,
                             const std::string &output, const std::string &layout, const matrix &m,
                             const std::vector<symbol> &nest)
{
    FunctionSpec f{name, doc, std::move(inputs), output, m.rows(), m.cols(), layout, {}, {}};
    for (unsigned i = 0; i < m.rows(); ++i)
        for (unsigned j = 0; j < m.cols(); ++j)
            f.values.push_back({output + "[" + std::to_string(i * m.cols() + j) + "]", nest.empty() ? m(i, j) : horner(m(i, j), nest)});
    return f;
}

ApiInputs api_inputs(const Mechanics &k)
{
    std::vector<symbol> qd(k.qdot.begin(), k.qdot.end()), state(k.q.begin(), k.q.end()), nudot;
    state.insert(state.end(), k.nu.begin(), k.nu.end());
    for (auto &n : k.nu) nudot.push_back(symbol("d" + n.get_name()));
    ApiInputs in{{"q", k.q, "q[NQ] = [" + symbol_list(k.q) + "]"},
                 {"qdot", qd, "qdot[NQ] = [" + symbol_list(qd) + "]"},
                 {"nu", k.nu, "nu[NNU] = [" + symbol_list(k.nu) + "]"},
                 {"state", state, "state[NX] = [q; nu] = [" + symbol_list(state) + "]"},
                 {"tau", k.tau, "tau[NTAU] = [" + symbol_list(k.tau) + "]"},
                 {"nudot", nudot, "nudot[NNU] = [" + symbol_list(nudot) + "]"},
                 {}, qd, k.nu};
    for (auto &a : k.angles) {
        in.trig.push_back(a.s);
        in.trig.push_back(a.c);
    }
    in.rates.insert(in.rates.end(), in.trig.begin(), in.trig.end());
    in.nus.insert(in.nus.end(), in.trig.begin(), in.trig.end());
    return in;
}

std::vector<FunctionSpec> model_functions(const Model &m, const Mechanics &k, std::vector<OmittedFunction> *omitted)
{
    ApiInputs in = api_inputs(k);
    const InputArray &q = in.q, &qdot = in.qdot, &nu = in.nu, &x = in.state, &tau = in.tau;
    const std::vector<symbol> &trig = in.trig, &rates = in.rates, &nus = in.nus;

    std::vector<FunctionSpec> fs;

    fs.push_back(matrix_function("constraint_matrix",
                                 "Constraint matrix A(q) of A(q) qdot = 0 (paper eq. 9-11): the rolling row of every wheel, then its no-slip row.",
                                 {q}, "A", "A[NC*NQ], row-major", k.A, trig));

    fs.push_back(matrix_function("null_space",
                                 "Null-space matrix S(q) with A S = 0 and qdot = S nu (paper eq. 12).",
                                 {q}, "S", "S[NQ*NNU], row-major", k.S, trig));

    fs.push_back(matrix_function("mass_matrix",
                                 "Inertia matrix M(q) = d^2 T / dqdot^2 of the Lagrangian form M qdd + V = B tau - A^T lambda (paper eq. 2).",
                                 {q}, "M", "M[NQ*NQ], row-major, symmetric", k.M, trig));

    fs.push_back(matrix_function("bias_forces",
                                 "Coriolis and centrifugal forces V(q, qdot) = d/dt(M) qdot - dT/dq of paper eq. 2 (planar: no gravity).",
                                 {q, qdot}, "V", "V[NQ]", k.V, rates));

    fs.push_back(matrix_function("reduced_mass",
                                 "Reduced inertia H(q) = S^T M S of the state-space form (paper eq. 3).",
                                 {q}, "H", "H[NNU*NNU], row-major, symmetric", k.H, trig));

    fs.push_back(matrix_function("reduced_bias",
                                 "Reduced bias h(q, nu) = S^T (M Sdot nu + V) of H nudot + h = E tau (paper eq. 3, corrected).",
                                 {q, nu}, "h", "h[NNU]", k.h, nus));

    fs.push_back(matrix_function("input_map",
                                 "Input matrix E = S^T B: the torques' generalised force on nu (omitted from the paper's eq. 3).",
                                 {q}, "E", "E[NNU*NTAU], row-major", k.E, trig));

    FunctionSpec f{"rhs", "State-space right-hand side of paper eq. 3, written with S^T B: state_dot = [S nu; H^-1 (E tau - h)].", {x, tau}, "state_dot", k.nq() + k.nnu(), 1, "state_dot[NX] = [qdot; nudot]", {}, {}};
    matrix snu = k.S.mul(column(k.nu));
    for (size_t i = 0; i < k.nq(); ++i) f.values.push_back({"state_dot[" + std::to_string(i) + "]", horner(snu(i, 0), nus)});
    for (size_t i = 0; i < k.nnu(); ++i) f.values.push_back({"state_dot[" + std::to_string(k.nq() + i) + "]", k.nudot[i]});
    fs.push_back(f);

    f = {"kinetic_energy", "Kinetic energy T = 1/2 nu^T H nu = 1/2 qdot^T M qdot on the constraint manifold.", {x}, "", 0, 0, "", {}, {}};
    f.values.push_back({"return", horner(k.energy, nus)});
    fs.push_back(f);

    // The firmware API, each derived in its own file from the quantities above.
    std::vector<OmittedFunction> none;
    firmware_functions(m, k, in, fs, omitted ? *omitted : none);
    return fs;
}
