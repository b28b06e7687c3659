// functions.cpp: the registry of the generated API, one entry per function of
// generated/<name>.h in its order, and the derivation of a model's functions
// from it.
#include "functions.h"
#include "firmware_api.h"
#include "horner.h"
#include "join.h"
#include "names.h"
#include "mechanics_functions.h"

#include <stdexcept>

using namespace GiNaC;

namespace {

// "array[i]", the target of an output element.
std::string element(const std::string &array, size_t i) { return array + "[" + std::to_string(i) + "]"; }

// needed_for and model_functions take each function after its bases.
bool in_order(const std::vector<FunctionEntry> &r)
{
    for (size_t i = 0; i < r.size(); ++i)
        for (const char *b : r[i].built_on) {
            size_t j = 0;
            while (j < i && std::string(r[j].name) != b) ++j;
            if (j == i) return false;
        }
    return true;
}

}  // namespace

const std::vector<FunctionEntry> &function_registry()
{
    static const std::vector<FunctionEntry> registry = {
        {"constraint_matrix", {}, make_constraint_matrix,
         "Constraint matrix A(q) of A(q) qdot = 0{}: the rolling row of every wheel, then the no-slip row of every "
         "wheel that has one."},
        {"null_space", {}, make_null_space, "Null-space matrix S(q) with A S = 0 and qdot = S nu{}."},
        {"velocity_map", {}, make_velocity_map, "Velocity rows N(q) with nu = N qdot and N S = I."},
        {"mass_matrix", {}, make_mass_matrix,
         "Inertia matrix M(q) = d^2 T / dqdot^2 of the Lagrangian form M qdd + V = B tau - A^T lambda{}."},
        {"bias_forces", {}, make_bias_forces,
         "Coriolis and centrifugal forces V(q, qdot) = d/dt(M) qdot - dT/dq of the Lagrangian form (planar: no gravity)."},
        {"joint_forces", {}, make_joint_forces,
         "Generalised joint forces Q(qdot, tau) = B tau - D of M qdd + V + D = B tau - A^T lambda: the inputs (a "
         "motor's voltage u through n k_t / R) less each joint's friction and back-EMF D, b qdot + c qdot / "
         "sqrt(qdot^2 + s^2) + n^2 k_t k_e qdot / R. qdot . Q is the power they deliver."},
        {"reduced_mass", {}, make_reduced_mass, "Reduced inertia H(q) = S^T M S of the state-space form{}."},
        {"reduced_bias", {}, make_reduced_bias, "Reduced bias h(q, nu) = S^T (M Sdot nu + V) of H nudot + h = E tau."},
        {"input_map", {}, make_input_map, "Input matrix E = S^T B: the inputs' generalised force on nu."},
        {"dynamics", {}, make_dynamics,
         "H, h and E of H nudot + h = E tau and qdot = S nu, from one evaluation of the state: what a plant and a "
         "computed-torque law at the same parameters both need."},
        {"rhs", {}, make_rhs,
         "State-space right-hand side{}, written with S^T B: state_dot = [S nu; H^-1 (E tau - h)]."},
        {"kinetic_energy", {}, make_kinetic_energy,
         "Kinetic energy T = 1/2 nu^T H nu = 1/2 qdot^T M qdot on the constraint manifold."},
        {"body_twist", {}, make_body_twist,
         "Body-frame twist (v_x, v_y, omega) = R(theta) [xdot, ydot] and theta dot, from nu."},
        {"steering_angles", {}, make_steering_angles,
         "Plane angle beta of every steerable wheel, from the steering coordinates."},
        {"steering_jacobian", {}, make_steering_jacobian,
         "Jacobian of steering_angles: dbeta = d beta / d sigma, one row per steerable wheel, one column per "
         "steering coordinate, from the model's own beta(sigma).",
         nullptr, true},
        {"constraint_forces", {"rhs"}, make_constraint_forces,
         "Lagrange multipliers lambda of M qdd + V = B tau - A^T lambda (paper eq. 2), with qdd = Sdot nu + S nudot "
         "and nudot from rhs at this state and input. Where A has dependent rows lambda is not unique: this is the "
         "minimum-norm lambda, which shares a load that only dependent rows carry equally between them (two fixed "
         "wheels on one axle split their lateral load); only the sum over such rows is physical. Computed by an "
         "LDL^T solve of the normal equations of A's independent rows, which lose rank only where those rows do."},
        {"contact_forces", {"constraint_forces"}, make_contact_forces,
         "Horizontal force of the ground on each wheel at its contact point, in N, in the wheel's own frame: "
         "F[2w] along the rolling direction (-sin(alpha+beta), cos(alpha+beta)) of the body frame, F[2w+1] across "
         "it, along (cos(alpha+beta), sin(alpha+beta)); F = -lambda of the wheel's rolling and no-slip rows. "
         "A Swedish wheel has only its rolling row, along (-sin(alpha+beta+gamma), cos(alpha+beta+gamma)): F[2w] is "
         "along that direction, the only one its free rollers transmit, and F[2w+1] is 0. The same minimum-norm "
         "choice as constraint_forces, which it calls."},
        {"normal_loads", {}, make_normal_loads,
         "Vertical load of the ground on each wheel, in N: the static weight of the whole robot (gravity from "
         "[platform] gravity, default 9.80665 m/s^2) plus the load transfer of its mass centre's acceleration at "
         "the height [platform] com_height (default 0). A rigid platform without roll or pitch; three contacts "
         "are statically determinate, more share the load as equal vertical springs would (the minimum-norm "
         "loads). The loads may come out negative: a wheel would lift."},
        {"inverse_dynamics", {"reduced_mass", "reduced_bias"}, make_inverse_dynamics,
         "Torques for a desired motion: tau from H nudot + h = E tau (paper eq. 3); {}, computed as "
         "E^T (E E^T)^-1 (H nudot + h) by an LDL^T solve."},
        {"rhs_jacobian", {"rhs"}, make_rhs_jacobian,
         "Jacobians of rhs: Jx = d state_dot / d state and Jtau = d state_dot / d tau, row-major, for "
         "linearisation: delta state_dot = Jx delta state + Jtau delta tau.",
         nullptr, true},
        {"rhs_param_jacobian", {"rhs"}, make_rhs_param_jacobian,
         "Sensitivity of rhs to the parameters: Jp = d state_dot / d p, row-major, one column per field of the "
         "params struct in its order, each field varied alone (a default that is an expression of other parameters "
         "is not followed).",
         "whose parameters are what it differentiates by", true},
        {"wheel_speeds", {}, make_wheel_speeds,
         "Wheel rates phidot = S_phi nu: the rows of qdot = S nu for the wheel angles."},
        {"odometry", {}, make_odometry,
         "Dead reckoning: nu from measured rates. The steering rates zeta are taken as measured; the platform "
         "velocities eta are the least-squares fit (S_e^T S_e)^-1 S_e^T (dphi - S_z zeta) to the wheel rates of {}, "
         "S_e and S_z the eta and zeta columns of their rows of S at q. Rates of the other wheels are read but not "
         "used. Exact on the constraint manifold."},
    };
    static const bool ordered = in_order(registry);
    if (!ordered) throw std::logic_error("the function registry lists a function before one it is built on");
    return registry;
}


const FunctionEntry &function_entry(const std::string &name)
{
    for (auto &e : function_registry())
        if (name == e.name) return e;
    throw std::logic_error("no registered function " + name);
}

std::vector<std::string> function_names()
{
    std::vector<std::string> names;
    for (auto &e : function_registry()) names.push_back(e.name);
    return names;
}

std::string symbol_list(const std::vector<symbol> &s)
{
    std::string out;
    for (size_t i = 0; i < s.size(); ++i) out += (i ? ", " : "") + s[i].get_name();
    return out;
}

const FunctionSpec &find_function(const std::vector<FunctionSpec> &fs, const std::string &name)
{
    for (auto &f : fs)
        if (f.name == name) return f;
    throw std::logic_error("no generated function " + name);
}

FunctionSpec matrix_function(std::vector<InputArray> inputs, const std::string &output, const std::string &layout,
                             const matrix &m, const std::vector<symbol> &nest)
{
    FunctionSpec f;
    f.inputs = std::move(inputs);
    f.output = output;
    f.rows = m.rows();
    f.cols = m.cols();
    f.layout = layout;
    for (unsigned i = 0; i < m.rows(); ++i)
        for (unsigned j = 0; j < m.cols(); ++j)
            f.values.push_back({element(output, i * m.cols() + j), nest.empty() ? m(i, j) : horner(m(i, j), nest)});
    return f;
}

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

FunctionSelection needed_for(const std::set<std::string> &wanted)
{
    // Every function is built on earlier ones: from the last back, each
    // selected function selects its bases.
    FunctionSelection s{false, wanted};
    const std::vector<FunctionEntry> &r = function_registry();
    for (auto e = r.rbegin(); e != r.rend(); ++e)
        if (s.names.count(e->name)) s.names.insert(e->built_on.begin(), e->built_on.end());
    return s;
}

namespace {

bool derived(const std::vector<FunctionSpec> &fs, const std::string &name)
{
    for (auto &f : fs)
        if (f.name == name) return true;
    return false;
}

// The entry's doc with its slot filled.
std::string doc_of(const FunctionEntry &e, const std::string &slot)
{
    std::string doc = e.doc;
    size_t at = doc.find("{}");
    if (at != std::string::npos) doc.replace(at, 2, slot);
    return doc;
}

}  // namespace

std::vector<FunctionSpec> model_functions(const Model &m, const Mechanics &k, std::vector<OmittedFunction> *omitted,
                                          const std::set<std::string> *only)
{
    const FunctionSelection build = only ? needed_for(*only) : FunctionSelection{};
    Derivation d(m, k);
    for (const FunctionEntry &e : function_registry()) {
        if (!build.has(e.name)) continue;
        bool based = true;  // else a base the model lacks has given the reason
        for (const char *b : e.built_on) based = based && derived(d.fs, b);
        if (!based) continue;
        Made made = e.make(d);
        if (!made.f) {
            if (omitted && !made.reason.empty()) omitted->push_back({e.name, made.reason});
            continue;
        }
        made.f->name = e.name;
        made.f->doc = doc_of(e, made.slot);
        d.fs.push_back(std::move(*made.f));
    }
    if (!only) return d.fs;

    // Of what was built, the selected functions and those they call (a
    // callee comes before its caller).
    std::set<std::string> keep = *only;
    for (auto f = d.fs.rbegin(); f != d.fs.rend(); ++f)
        if (keep.count(f->name))
            for (auto &c : f->calls) keep.insert(c.function);
    std::vector<FunctionSpec> out;
    for (auto &f : d.fs)
        if (keep.count(f.name)) out.push_back(std::move(f));
    return out;
}
