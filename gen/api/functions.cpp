// functions.cpp: the generated API, one entry per function of generated/<name>.h.
#include "functions.h"
#include "firmware_api.h"
#include "horner.h"
#include "join.h"
#include "names.h"

#include <algorithm>
#include <functional>
#include <stdexcept>

using namespace GiNaC;

namespace {

// "array[i]", the target of an output element.
std::string element(const std::string &array, size_t i) { return array + "[" + std::to_string(i) + "]"; }

std::vector<std::string> names_of(const std::vector<symbol> &s)
{
    std::vector<std::string> n;
    for (auto &x : s) n.push_back(x.get_name());
    return n;
}

}  // namespace

std::string symbol_list(const std::vector<symbol> &s) { return join(names_of(s), ", "); }

bool parameters_only(const matrix &a, const Model &m)
{
    exset params;
    for (auto &p : m.params) params.insert(p.sym);
    for (size_t i = 0; i < a.nops(); ++i)
        for (const_preorder_iterator e = a.op(i).preorder_begin(); e != a.op(i).preorder_end(); ++e)
            if (is_a<symbol>(*e) && !params.count(*e)) return false;
    return true;
}

const FunctionSpec &find_function(const std::vector<FunctionSpec> &fs, const std::string &name)
{
    for (auto &f : fs)
        if (f.name == name) return f;
    throw std::logic_error("no generated function " + name);
}

FunctionSpec matrix_function(const std::string &name, const std::string &doc, std::vector<InputArray> inputs,
                             const std::string &output, const std::string &layout, const matrix &m,
                             const std::vector<symbol> &nest)
{
    FunctionSpec f{name, doc, std::move(inputs), output, m.rows(), m.cols(), layout, {}, {}, {}, {}};
    for (unsigned i = 0; i < m.rows(); ++i)
        for (unsigned j = 0; j < m.cols(); ++j)
            f.values.push_back({element(output, i * m.cols() + j), nest.empty() ? m(i, j) : horner(m(i, j), nest)});
    return f;
}

namespace {

matrix nested(const matrix &a, const std::vector<symbol> &vars)
{
    matrix out(a.rows(), a.cols());
    for (unsigned i = 0; i < a.rows(); ++i)
        for (unsigned j = 0; j < a.cols(); ++j) out(i, j) = horner(a(i, j), vars);
    return out;
}

// " (paper eq. 11)" when the model file says where an equation is printed;
// the header names the paper once.
std::string cite(const References &r, const std::string &eq)
{
    if (r.source.empty() || eq.empty()) return "";
    return " (paper " + eq + ")";
}

}  // namespace

ApiInputs api_inputs(const Mechanics &k)
{
    std::vector<symbol> qd(k.qdot.begin(), k.qdot.end()), state(k.q.begin(), k.q.end()), nudot;
    state.insert(state.end(), k.nu.begin(), k.nu.end());
    for (auto &n : k.nu) nudot.push_back(symbol(rate_name(n.get_name())));
    ApiInputs in{{arg::q, k.q, "q[NQ] = [" + symbol_list(k.q) + "]"},
                 {arg::qdot, qd, "qdot[NQ] = [" + symbol_list(qd) + "]"},
                 {arg::nu, k.nu, "nu[NNU] = [" + symbol_list(k.nu) + "]"},
                 {arg::state, state, "state[NX] = [q; nu] = [" + symbol_list(state) + "]"},
                 {arg::tau, k.tau, "tau[NTAU] = [" + symbol_list(k.tau) + "]"},
                 {arg::nudot, nudot, "nudot[NNU] = [" + symbol_list(nudot) + "]"},
                 {}, qd, k.nu};
    for (auto &a : k.angles) {
        in.trig.push_back(a.s);
        if (!a.is_radical()) in.trig.push_back(a.c);
    }
    in.rates.insert(in.rates.end(), in.trig.begin(), in.trig.end());
    in.nus.insert(in.nus.end(), in.trig.begin(), in.trig.end());
    return in;
}

const std::vector<std::string> &function_names()
{
    static const std::vector<std::string> names = {
        "constraint_matrix", "null_space", "velocity_map", "mass_matrix", "bias_forces", "reduced_mass",
        "reduced_bias", "input_map", "dynamics", "rhs", "kinetic_energy", "body_twist", "steering_angles",
        "constraint_forces", "contact_forces", "normal_loads", "inverse_dynamics", "rhs_jacobian",
        "rhs_param_jacobian", "wheel_speeds", "odometry"};
    return names;
}

FunctionSelection needed_for(const std::set<std::string> &wanted)
{
    // What each function's derivation reads of another (find_function): the
    // firmware functions start from the printed rhs, H and h; contact_forces
    // calls constraint_forces.
    static const std::vector<std::pair<std::string, std::vector<std::string>>> built_on = {
        {"contact_forces", {"constraint_forces"}},
        {"constraint_forces", {"rhs"}},
        {"inverse_dynamics", {"reduced_mass", "reduced_bias"}},
        {"rhs_jacobian", {"rhs"}},
        {"rhs_param_jacobian", {"rhs"}}};
    FunctionSelection s{false, wanted};
    for (auto &[name, needs] : built_on)  // each entry's needs come later in the list or need nothing
        if (s.names.count(name)) s.names.insert(needs.begin(), needs.end());
    return s;
}

std::vector<FunctionSpec> model_functions(const Model &m, const Mechanics &k, std::vector<OmittedFunction> *omitted,
                                          const std::set<std::string> *only)
{
    ApiInputs in = api_inputs(k);
    const InputArray &q = in.q, &qdot = in.qdot, &nu = in.nu, &x = in.state, &tau = in.tau;
    const std::vector<symbol> &trig = in.trig, &rates = in.rates, &nus = in.nus;
    const References &ref = m.references;
    const FunctionSelection build = only ? needed_for(*only) : FunctionSelection{};
    auto any = [&](std::initializer_list<const char *> names) {
        for (const char *n : names)
            if (build.has(n)) return true;
        return false;
    };

    // The reduced equations as printed: H and h nested, then the solve and
    // the energy built on those nested forms.
    matrix H, h;
    if (any({"reduced_mass", "dynamics", "rhs", "kinetic_energy"})) H = nested(k.H, trig);
    if (any({"reduced_bias", "dynamics", "rhs"})) h = nested(k.h, nus);
    exvector nudot;
    if (build.has("rhs")) nudot = reduced_accelerations(H, h, k.E, k.tau);
    ex energy = 0;
    if (build.has("kinetic_energy"))
        for (size_t i = 0; i < k.nnu(); ++i)
            for (size_t j = 0; j < k.nnu(); ++j) energy += numeric(1, 2) * k.nu[i] * H(i, j) * k.nu[j];

    std::vector<FunctionSpec> fs;
    auto add = [&](const char *name, const std::function<FunctionSpec()> &make) {
        if (build.has(name)) fs.push_back(make());
    };

    add("constraint_matrix", [&] {
        return matrix_function("constraint_matrix",
                               "Constraint matrix A(q) of A(q) qdot = 0" + cite(ref, ref.constraints) +
                                   ": the rolling row of every wheel, then the no-slip row of every wheel that has one.",
                               {q}, arg::A, "A[NC*NQ], row-major", k.A, trig);
    });

    add("null_space", [&] {
        return matrix_function("null_space",
                               "Null-space matrix S(q) with A S = 0 and qdot = S nu" + cite(ref, ref.null_space) + ".",
                               {q}, arg::S, "S[NQ*NNU], row-major", k.S, trig);
    });

    add("velocity_map", [&] {
        return matrix_function("velocity_map", "Velocity rows N(q) with nu = N qdot and N S = I.", {q}, arg::N,
                               "N[NNU*NQ], row-major", k.N, trig);
    });

    add("mass_matrix", [&] {
        return matrix_function("mass_matrix",
                               "Inertia matrix M(q) = d^2 T / dqdot^2 of the Lagrangian form M qdd + V = B tau - A^T lambda" +
                                   cite(ref, ref.lagrange) + ".",
                               {q}, arg::M, "M[NQ*NQ], row-major, symmetric", k.M, trig);
    });

    add("bias_forces", [&] {
        return matrix_function("bias_forces",
                               "Coriolis and centrifugal forces V(q, qdot) = d/dt(M) qdot - dT/dq of the Lagrangian form (planar: no gravity).",
                               {q, qdot}, arg::V, "V[NQ]", k.V, rates);
    });

    add("reduced_mass", [&] {
        return matrix_function("reduced_mass",
                               "Reduced inertia H(q) = S^T M S of the state-space form" + cite(ref, ref.state_space) + ".",
                               {q}, arg::H, "H[NNU*NNU], row-major, symmetric", H, {});  // nested above
    });

    add("reduced_bias", [&] {
        return matrix_function("reduced_bias", "Reduced bias h(q, nu) = S^T (M Sdot nu + V) of H nudot + h = E tau.",
                               {q, nu}, arg::h, "h[NNU]", h, {});  // nested above
    });

    add("input_map", [&] {
        return matrix_function("input_map", "Input matrix E = S^T B: the inputs' generalised force on nu.", {q}, arg::E,
                               "E[NNU*NTAU], row-major", k.E, trig);
    });

    matrix snu = k.S.mul(column(k.nu));

    // H, h, E and qdot in one function, so that a plant and a computed-torque
    // controller at the same parameters share one evaluation of the sines and
    // cosines (the CSE runs over the four outputs together).
    add("dynamics", [&] {
        FunctionSpec dyn = matrix_function("dynamics",
                                           "H, h and E of H nudot + h = E tau and qdot = S nu, from one evaluation of the state: "
                                           "what a plant and a computed-torque law at the same parameters both need.",
                                           {x}, arg::H, "H[NNU*NNU], row-major, symmetric", H, {});
        dyn.extra_outputs = {{arg::h, "h[NNU]"}, {arg::E, "E[NNU*NTAU], row-major"}, {arg::qdot, "qdot[NQ] = S nu"}};
        for (size_t i = 0; i < k.nnu(); ++i) dyn.values.push_back({element(arg::h, i), h(i, 0)});
        matrix E = nested(k.E, trig);
        for (size_t i = 0; i < E.nops(); ++i) dyn.values.push_back({element(arg::E, i), E.op(i)});
        for (size_t i = 0; i < k.nq(); ++i) dyn.values.push_back({element(arg::qdot, i), horner(snu(i, 0), nus)});
        return dyn;
    });

    add("rhs", [&] {
        FunctionSpec f{"rhs", "State-space right-hand side" + cite(ref, ref.state_space) + ", written with S^T B: state_dot = [S nu; H^-1 (E tau - h)].", {x, tau}, arg::state_dot, k.nq() + k.nnu(), 1, "state_dot[NX] = [qdot; nudot]", {}, {}, {}, {}};
        for (size_t i = 0; i < k.nq(); ++i) f.values.push_back({element(arg::state_dot, i), horner(snu(i, 0), nus)});
        for (size_t i = 0; i < k.nnu(); ++i) f.values.push_back({element(arg::state_dot, k.nq() + i), nudot[i]});
        return f;
    });

    add("kinetic_energy", [&] {
        FunctionSpec f{"kinetic_energy", "Kinetic energy T = 1/2 nu^T H nu = 1/2 qdot^T M qdot on the constraint manifold.", {x}, "", 0, 0, "", {}, {}, {}, {}};
        f.values.push_back({"return", horner(energy, nus)});
        return f;
    });

    add("body_twist", [&] {
        return matrix_function("body_twist",
                               "Body-frame twist (v_x, v_y, omega) = R(theta) [xdot, ydot] and theta dot, from nu.",
                               {q, nu}, arg::twist, "twist[3] = [v_x, v_y, omega]", k.twist_map.mul(column(k.nu)), nus);
    });

    add("steering_angles", [&] {
        FunctionSpec f{"steering_angles", "Plane angle beta of every steerable wheel, from the steering coordinates.", {q}, arg::beta,
                       k.steering_angles.size(), 1, "beta[NSTEERABLE] = [" + join(k.steerable_names, ", ") + "]", {}, {}, {}, {}};
        for (size_t i = 0; i < k.steering_angles.size(); ++i) f.values.push_back({element(arg::beta, i), k.steering_angles[i]});
        return f;
    });

    // The firmware API, each derived in its own file from the quantities above.
    std::vector<OmittedFunction> none;
    firmware_functions(m, k, in, build, fs, omitted ? *omitted : none);
    const std::vector<std::string> &known = function_names();
    for (auto &f : fs)
        if (std::find(known.begin(), known.end(), f.name) == known.end())
            throw std::logic_error("function " + f.name + " is missing from function_names()");
    if (!only) return fs;

    // Of what was built, the selected functions and those they call (a
    // callee comes before its caller).
    std::set<std::string> keep = *only;
    for (auto f = fs.rbegin(); f != fs.rend(); ++f)
        if (keep.count(f->name))
            for (auto &c : f->calls) keep.insert(c.function);
    std::vector<FunctionSpec> out;
    for (auto &f : fs)
        if (keep.count(f.name)) out.push_back(std::move(f));
    return out;
}
