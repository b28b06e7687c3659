// mechanics_functions.cpp: the functions printed from Mechanics itself.
#include "mechanics_functions.h"
#include "drivetrain.h"
#include "join.h"
#include "names.h"
#include "horner.h"

using namespace GiNaC;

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

std::string element(const std::string &array, size_t i) { return array + "[" + std::to_string(i) + "]"; }

// qdot = S nu, each entry nested on nu, then the sines and cosines.
exvector coordinate_rates(const Derivation &d)
{
    matrix snu = d.k.S.mul(column(d.k.nu));
    exvector out;
    for (size_t i = 0; i < d.k.nq(); ++i) out.push_back(horner(snu(i, 0), d.in.nus));
    return out;
}

}  // namespace

Derivation::Derivation(const Model &model, const Mechanics &mech) : m(model), k(mech), in(api_inputs(mech)) {}

const matrix &Derivation::H()
{
    if (!have_H_) H_ = nested(k.H, in.trig);
    have_H_ = true;
    return H_;
}

const matrix &Derivation::h()
{
    if (!have_h_) h_ = nested(k.h, in.nus);
    have_h_ = true;
    return h_;
}

Made make_constraint_matrix(Derivation &d)
{
    return made(matrix_function({d.in.q}, arg::A, "A[NC*NQ], row-major", d.k.A, d.in.trig),
                cite(d.m.references, d.m.references.constraints));
}

Made make_null_space(Derivation &d)
{
    return made(matrix_function({d.in.q}, arg::S, "S[NQ*NNU], row-major", d.k.S, d.in.trig),
                cite(d.m.references, d.m.references.null_space));
}

Made make_velocity_map(Derivation &d)
{
    return made(matrix_function({d.in.q}, arg::N, "N[NNU*NQ], row-major", d.k.N, d.in.trig));
}

Made make_mass_matrix(Derivation &d)
{
    return made(matrix_function({d.in.q}, arg::M, "M[NQ*NQ], row-major, symmetric", d.k.M, d.in.trig),
                cite(d.m.references, d.m.references.lagrange));
}

Made make_bias_forces(Derivation &d)
{
    return made(matrix_function({d.in.q, d.in.qdot}, arg::V, "V[NQ]", d.k.V, d.in.rates));
}

// Only a model with a motor or friction gets it, silently: the others' Q is B tau.
Made make_joint_forces(Derivation &d)
{
    if (!has_drivetrain(d.m)) return lacked("");
    matrix Q = d.k.B.mul(column(d.k.tau)).sub(d.k.D);
    return made(matrix_function({d.in.qdot, d.in.tau}, arg::Q, "Q[NQ]", Q, d.in.rates));
}

Made make_reduced_mass(Derivation &d)
{
    return made(matrix_function({d.in.q}, arg::H, "H[NNU*NNU], row-major, symmetric", d.H(), {}),  // nested already
                cite(d.m.references, d.m.references.state_space));
}

Made make_reduced_bias(Derivation &d)
{
    return made(matrix_function({d.in.q, d.in.nu}, arg::h, "h[NNU]", d.h(), {}));  // nested already
}

Made make_input_map(Derivation &d)
{
    return made(matrix_function({d.in.q}, arg::E, "E[NNU*NTAU], row-major", d.k.E, d.in.trig));
}

// H, h, E and qdot in one function, so that a plant and a computed-torque
// controller at the same parameters share one evaluation of the sines and
// cosines (the CSE runs over the four outputs together).
Made make_dynamics(Derivation &d)
{
    FunctionSpec dyn = matrix_function({d.in.state}, arg::H, "H[NNU*NNU], row-major, symmetric", d.H(), {});
    dyn.extra_outputs = {{"h", "h[NNU]"}, {"E", "E[NNU*NTAU], row-major"}, {"qdot", "qdot[NQ] = S nu"}};
    for (size_t i = 0; i < d.k.nnu(); ++i) dyn.values.push_back({element(arg::h, i), d.h()(i, 0)});
    matrix E = nested(d.k.E, d.in.trig);
    for (size_t i = 0; i < E.nops(); ++i) dyn.values.push_back({element(arg::E, i), E.op(i)});
    exvector qdot = coordinate_rates(d);
    for (size_t i = 0; i < d.k.nq(); ++i) dyn.values.push_back({element("qdot", i), qdot[i]});
    return made(dyn);
}

// The solve is built on the nested H and h, as printed.
Made make_rhs(Derivation &d)
{
    exvector nudot = reduced_accelerations(d.H(), d.h(), d.k.E, d.k.tau), qdot = coordinate_rates(d);
    FunctionSpec f;
    f.inputs = {d.in.state, d.in.tau};
    f.output = arg::state_dot;
    f.rows = d.k.nq() + d.k.nnu();
    f.cols = 1;
    f.layout = "state_dot[NX] = [qdot; nudot]";
    for (size_t i = 0; i < d.k.nq(); ++i) f.values.push_back({element(arg::state_dot, i), qdot[i]});
    for (size_t i = 0; i < d.k.nnu(); ++i) f.values.push_back({element(arg::state_dot, d.k.nq() + i), nudot[i]});
    return made(f, cite(d.m.references, d.m.references.state_space));
}

Made make_kinetic_energy(Derivation &d)
{
    ex energy = 0;
    for (size_t i = 0; i < d.k.nnu(); ++i)
        for (size_t j = 0; j < d.k.nnu(); ++j) energy += numeric(1, 2) * d.k.nu[i] * d.H()(i, j) * d.k.nu[j];
    FunctionSpec f;
    f.inputs = {d.in.state};
    f.values.push_back({"return", horner(energy, d.in.nus)});
    return made(f);
}

Made make_body_twist(Derivation &d)
{
    return made(matrix_function({d.in.q, d.in.nu}, arg::twist, "twist[3] = [v_x, v_y, omega]",
                                d.k.twist_map.mul(column(d.k.nu)), d.in.nus));
}

Made make_steering_angles(Derivation &d)
{
    const Mechanics &k = d.k;
    FunctionSpec f;
    f.inputs = {d.in.q};
    f.output = arg::beta;
    f.rows = k.steering_angles.size();
    f.cols = 1;
    f.layout = "beta[NSTEERABLE] = [" + join(k.steerable_names, ", ") + "]";
    for (size_t i = 0; i < k.steering_angles.size(); ++i) f.values.push_back({element(arg::beta, i), k.steering_angles[i]});
    return made(f);
}

// d beta_k / d sigma_j of the model's own beta(sigma), through each steering
// coordinate's sine and cosine (trig.h: partial). Built by hand, not as a
// matrix: a model without steering has a 0 x 0 Jacobian.
Made make_steering_jacobian(Derivation &d)
{
    const Mechanics &k = d.k;
    FunctionSpec f;
    f.inputs = {d.in.q};
    f.output = arg::dbeta;
    f.rows = k.steering_angles.size();
    f.cols = k.steer_q.size();
    f.layout = "dbeta[NSTEERABLE*NSTEER], row-major: d beta_k / d sigma_j at k*NSTEER + j";
    for (size_t i = 0; i < f.rows; ++i)
        for (size_t j = 0; j < f.cols; ++j)
            f.values.push_back({element(arg::dbeta, i * f.cols + j), partial(k.steering_angles[i], k.steer_q[j], k.q, k.angles)});
    return made(f);
}
