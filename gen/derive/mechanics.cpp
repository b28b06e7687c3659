// mechanics.cpp: derivation of the constrained and reduced dynamics.
//
// Kinematics are written on the body twist eta = R(theta) xidot, where theta
// drops out; theta enters A, S, M and V only through the final change of
// variables, as the symbols s_theta, c_theta.
#include "mechanics.h"
#include "constraints.h"
#include "error.h"
#include "lagrangian.h"
#include "linear.h"
#include "names.h"
#include "row_choice.h"
#include "singular_set.h"
#include "wheel_angles.h"

#include <algorithm>
#include <cmath>
#include <functional>

using namespace GiNaC;

namespace {

struct Frame {
    ex c, s;  // cos, sin of theta, as symbols
    // body twist from xidot
    ex eta(const exvector &qd, size_t k) const
    {
        if (k == 0) return c * qd[0] + s * qd[1];
        if (k == 1) return -s * qd[0] + c * qd[1];
        return qd[2];
    }
    // a row on eta, as a row on xidot: a . R
    void to_world(const ex a[3], ex out[3]) const
    {
        out[0] = a[0] * c - a[1] * s;
        out[1] = a[0] * s + a[1] * c;
        out[2] = a[2];
    }
};

void set_coordinates(const Model &m, Mechanics &k)
{
    auto add = [&](const symbol &q) {
        k.q.push_back(q);
        k.qdot.push_back(symbol(rate_name(q.get_name())));
        k.q_names.push_back(q.get_name());
        return k.q.size() - 1;
    };
    for (const char *name : pose_names) add(symbol(name));
    k.angles.push_back({2, symbol(sine_name(pose_names[2])), symbol(cosine_name(pose_names[2]))});
    for (auto &w : m.wheels)
        if (w.type == WheelType::Castor) {
            std::string beta = castor_angle_name(w.name);
            size_t i = add(symbol(beta));
            k.castor_q.push_back(i);
            k.angles.push_back({i, symbol(sine_name(beta)), symbol(cosine_name(beta))});
        }
    for (auto &s : m.steering) {
        size_t i = add(s.sym);
        k.steer_q.push_back(i);
        Angle a{i, symbol(sine_name(s.name)), symbol(cosine_name(s.name))};
        k.angles.push_back(a);
        k.steer.push_back({s.sym, a});
    }
    size_t first_phi = k.q.size();
    for (auto &w : m.wheels) add(symbol(wheel_angle_name(w.name)));
    // tau = [wheel torques; steering torques; castor steering torques]
    for (size_t i = 0; i < m.wheels.size(); ++i)
        if (m.wheels[i].driven) {
            k.driven_q.push_back(first_phi + i);
            bool motor = m.wheels[i].spin.motor.present;
            k.tau.push_back(symbol(motor ? voltage_name(m.wheels[i].name) : torque_name(m.wheels[i].name)));
            k.tau_meaning.push_back((motor ? "voltage on the motor of wheel '" : "torque on wheel '") + m.wheels[i].name +
                                    (motor ? "'" : "' about its axle"));
        }
    for (size_t i = 0; i < m.steering.size(); ++i)
        if (m.steering[i].driven) {
            k.driven_q.push_back(k.steer_q[i]);
            bool motor = m.steering[i].drive.motor.present;
            k.tau.push_back(symbol(motor ? voltage_name(m.steering[i].name) : torque_name(m.steering[i].name)));
            k.tau_meaning.push_back((motor ? "voltage on the steering motor of '" : "steering torque on '") + m.steering[i].name + "'");
        }
    for (size_t i = 0, c = 0; i < m.wheels.size(); ++i) {
        if (m.wheels[i].type != WheelType::Castor) continue;
        if (m.wheels[i].steer_driven) {
            k.driven_q.push_back(k.castor_q[c]);
            bool motor = m.wheels[i].pivot.motor.present;
            k.tau.push_back(symbol(motor ? castor_voltage_name(m.wheels[i].name) : castor_torque_name(m.wheels[i].name)));
            k.tau_meaning.push_back((motor ? "voltage on the steering motor of castor '" : "steering torque on castor '") +
                                    m.wheels[i].name + "'");
        }
        ++c;
    }
}

// Candidate bases of the admissible twists when the model file gives none:
// unit rows on (v_x, v_y, omega), the first that makes [A; N] regular.
std::vector<std::vector<int>> unit_bases(size_t delta_m)
{
    if (delta_m == 3) return {{0, 1, 2}};
    if (delta_m == 2) return {{0, 2}, {1, 2}, {0, 1}};
    return {{0}, {1}, {2}};
}

std::vector<VelocityRow> given_velocities(const Model &m, Mechanics &k)
{
    std::vector<VelocityRow> out;
    for (auto &v : m.velocities) {
        VelocityRow r{v.name, v.unit, v.doc, {}};
        std::string where = at_line(m.source, v.body_line) + ": velocity '" + v.name + "' body";
        for (int j = 0; j < 3; ++j) r.body[j] = on_trig_symbols(v.body[j], k.steer, k.angles, where);
        out.push_back(r);
    }
    return out;
}

std::vector<VelocityRow> unit_velocities(const std::vector<int> &which)
{
    static const char *names[] = {"v_x", "v_y", "omega"};
    static const char *units[] = {"m/s", "m/s", "rad/s"};
    static const char *docs[] = {"velocity of the body frame's origin along body x", "velocity of the body frame's origin along body y",
                                 "yaw rate, theta dot"};
    std::vector<VelocityRow> out;
    for (int j : which) {
        VelocityRow r{names[j], units[j], docs[j], {0, 0, 0}};
        r.body[j] = 1;
        out.push_back(r);
    }
    return out;
}

// S in the body frame from the kept rows of A and the velocity rows N:
// [A_kept; N] S = [0; I]. False if that system is singular.
bool solve_null_space(const Rows &a_body, const Mechanics &k, const std::vector<VelocityRow> &eta, Rows &s_body)
{
    size_t nq = k.nq(), nnu = eta.size() + k.steer_q.size();
    Rows system, rhs;
    for (size_t i : k.independent_rows) {
        system.push_back(a_body[i]);
        rhs.push_back(exvector(nnu, 0));
    }
    for (size_t i = 0; i < nnu; ++i) {
        exvector row(nq, 0), e(nnu, 0);
        if (i < eta.size())
            for (int j = 0; j < 3; ++j) row[j] = eta[i].body[j];
        else
            row[k.steer_q[i - eta.size()]] = 1;
        e[i] = 1;
        system.push_back(row);
        rhs.push_back(e);
    }
    return symbolic_solve(system, rhs, k.angles, s_body);
}

// The factors of S's denominators that vary with the angles: where one
// vanishes, the velocities stop spanning the admissible motions.
std::vector<ex> singular_factors(const Rows &s_body, const std::vector<Angle> &angles)
{
    std::vector<ex> out;
    // A radical varies only if its square does (sqrt(a^2 + b^2) is a constant).
    std::function<bool(const ex &)> varies = [&](const ex &f) {
        for (auto &a : angles)
            if (a.is_radical() ? f.has(a.s) && varies(a.square) : f.has(a.s) || f.has(a.c)) return true;
        return false;
    };
    auto take = [&](const ex &f) {
        ex g = is_a<power>(f) && is_a<numeric>(f.op(1)) ? f.op(0) : f;
        if (is_a<numeric>(g) || !varies(g)) return;
        for (auto &o : out)
            if (trig_is_zero(o - g, angles) || trig_is_zero(o + g, angles)) return;
        out.push_back(g);
    };
    for (auto &row : s_body)
        for (auto &e : row) {
            ex d = e.denom();
            if (is_a<mul>(d))
                for (size_t i = 0; i < d.nops(); ++i) take(d.op(i));
            else
                take(d);
        }
    return out;
}

// The velocities nu (given, or the first unit basis that spans the
// admissible twists) and S in the body frame: [A_kept; N] S_body = [0; I].
Rows velocities_and_null_space(const Model &m, const Rows &a_body, Mechanics &k)
{
    Rows s_body;
    if (!m.velocities.empty()) {
        k.velocities = given_velocities(m, k);
        if (!solve_null_space(a_body, k, k.velocities, s_body))
            throw gen_error(at_line(m.source, m.velocity_line),
                            "the velocities do not span the mobility: [A; N] is singular (dependent or constrained velocity rows)");
    } else {
        k.velocities_chosen = true;
        bool found = false;
        for (auto &basis : unit_bases(k.delta_m)) {
            k.velocities = unit_velocities(basis);
            if ((found = solve_null_space(a_body, k, k.velocities, s_body))) break;
        }
        if (!found) throw gen_error(m.source, "no basis of unit rows on (v_x, v_y, omega) spans the admissible twists: give [[velocity]] rows");
        for (auto &v : k.velocities)
            for (auto &p : m.params)
                if (p.name == v.name)
                    throw gen_error(at_line(m.source, p.line), "parameter '" + p.name + "' clashes with the velocity the generator chose; give [[velocity]] rows");
    }
    for (auto &v : k.velocities) k.nu.push_back(symbol(v.name));
    for (size_t i : k.steer_q) k.nu.push_back(k.qdot[i]);  // zeta: the steering rates themselves
    return s_body;
}

// Back to q: A = A_body blockdiag(R, I), N likewise, S = blockdiag(R^T, I) S_body.
void to_coordinates(const Frame &f, const Rows &a_body, const Rows &s_body, Mechanics &k)
{
    size_t nq = k.nq(), nnu = k.nnu();
    size_t nc = a_body.size();
    k.A = matrix(nc, nq);
    for (size_t i = 0; i < nc; ++i) {
        ex a[3] = {a_body[i][0], a_body[i][1], a_body[i][2]}, w[3];
        f.to_world(a, w);
        for (size_t j = 0; j < nq; ++j) k.A(i, j) = j < 3 ? w[j].expand() : a_body[i][j];
    }
    k.N = matrix(nnu, nq);
    for (size_t i = 0; i < nnu; ++i) {
        if (i >= k.velocities.size()) {
            k.N(i, k.steer_q[i - k.velocities.size()]) = 1;
            continue;
        }
        ex w[3];
        f.to_world(k.velocities[i].body, w);
        for (size_t j = 0; j < 3; ++j) k.N(i, j) = w[j].expand();
    }
    k.S = matrix(nq, nnu);
    for (size_t j = 0; j < nnu; ++j) {
        k.S(0, j) = (f.c * s_body[0][j] - f.s * s_body[1][j]).expand();
        k.S(1, j) = (f.s * s_body[0][j] + f.c * s_body[1][j]).expand();
        for (size_t i = 2; i < nq; ++i) k.S(i, j) = s_body[i][j];
    }
}

matrix reduced(const matrix &a, const std::vector<Angle> &angles)
{
    matrix out(a.rows(), a.cols());
    for (unsigned i = 0; i < a.rows(); ++i)
        for (unsigned j = 0; j < a.cols(); ++j) out(i, j) = trig_expand(a(i, j), angles);
    return out;
}

// Determinant by cofactor expansion along the first row, never expanded:
// GiNaC's determinant() normalises, which multiplies the printed work.
matrix minor_of(const matrix &a, size_t row, size_t col)
{
    size_t n = a.rows();
    matrix m(n - 1, n - 1);
    for (size_t r = 0, rr = 0; r < n; ++r) {
        if (r == row) continue;
        for (size_t c = 0, cc = 0; c < n; ++c)
            if (c != col) m(rr, cc++) = a(r, c);
        ++rr;
    }
    return m;
}

ex cofactor_det(const matrix &a)
{
    size_t n = a.rows();
    if (n == 1) return a(0, 0);
    ex det = 0;
    for (size_t j = 0; j < n; ++j) {
        if (a(0, j).is_zero()) continue;
        det += ((j % 2) ? -1 : 1) * a(0, j) * cofactor_det(minor_of(a, 0, j));
    }
    return det;
}

// H = S^T M S, h = S^T (M Sdot nu + V + D), E = S^T B and nudot, reduced on the angles.
void reduced_equations(Mechanics &k)
{
    size_t nq = k.nq(), nnu = k.nnu();
    matrix St = k.S.transpose();
    k.H = reduced(St.mul(k.M).mul(k.S), k.angles);
    matrix Snu = k.S.mul(column(k.nu));
    exvector qd_nu(nq);
    exmap on_nu;
    for (size_t i = 0; i < nq; ++i) {
        qd_nu[i] = Snu(i, 0);
        on_nu[k.qdot[i]] = Snu(i, 0);
    }
    matrix Sdot(nq, nnu);
    for (size_t i = 0; i < nq; ++i)
        for (size_t j = 0; j < nnu; ++j) Sdot(i, j) = along(k.S(i, j), k.q, k.angles, qd_nu);
    matrix nuvec = column(k.nu);
    matrix Vnu = ex_to<matrix>(k.V.add(k.D).subs(on_nu, subs_options::no_pattern));  // symbols only: a lookup, not a match per entry of on_nu
    k.h = reduced(St.mul(k.M.mul(Sdot.mul(nuvec)).add(Vnu)), k.angles);
    k.E = reduced(St.mul(k.B), k.angles);
    k.nudot = reduced_accelerations(k.H, k.h, k.E, k.tau);
}

}  // namespace

exvector reduced_accelerations(const matrix &H, const matrix &h, const matrix &E, const std::vector<symbol> &tau)
{
    size_t n = H.rows();
    exvector rhs(n), nudot(n, 0);
    for (size_t i = 0; i < n; ++i) {
        ex f = -h(i, 0);
        for (size_t j = 0; j < tau.size(); ++j) f += E(i, j) * tau[j];
        rhs[i] = f;
    }
    ex det = cofactor_det(H);
    for (size_t i = 0; i < n; ++i) {
        ex sum = 0;
        for (size_t j = 0; j < n; ++j) {
            ex cof = n == 1 ? ex(1) : (((i + j) % 2) ? -1 : 1) * cofactor_det(minor_of(H, j, i));
            sum += cof * rhs[j];
        }
        nudot[i] = sum / det;
    }
    return nudot;
}

Mechanics derive(const Model &m)
{
    Mechanics k;
    set_coordinates(m, k);
    const Angle th = k.angles[0];
    Frame f{th.c, th.s};

    // Constraints: class, rank and dependent rows, then S in the body frame.
    std::vector<WheelAngle> ang = wheel_angles(m, k);
    Constraints cons = body_constraints(m, k, ang);
    const Rows &a_body = cons.rows;
    k.rows = constraint_rows(m);
    mobility_class(m, cons, k);
    RowPreference prefer{row_order(a_body, k.angles), nominal_point(m, k.q, k.angles)};
    RowStructure rs = row_structure(a_body, k.angles, &prefer);
    k.rank = rs.kept.size();
    k.independent_rows = rs.kept;
    k.dependent_rows = rs.dependent;
    k.mobility = k.nq() - k.rank;
    Rows s_body = velocities_and_null_space(m, a_body, k);
    steerability(m, cons, s_body, k);
    k.singular_where = singular_factors(s_body, k.angles);
    refuse_singular_start(m, k);
    k.twist_map = matrix(3, k.nnu());
    for (size_t i = 0; i < 3; ++i)
        for (size_t j = 0; j < k.nnu(); ++j) k.twist_map(i, j) = s_body[i][j];
    to_coordinates(f, a_body, s_body, k);

    // Kinetic energy in qdot, M its Hessian, V = d/dt(M qdot) - dT/dq at fixed qdot.
    exvector qd(k.qdot.begin(), k.qdot.end()), eta(3);
    for (size_t j = 0; j < 3; ++j) eta[j] = f.eta(qd, j);
    lagrangian(m, k, ang, eta);
    reduced_equations(k);

    for (auto &w : m.wheels)
        if (w.type == WheelType::Steerable) {
            k.steering_angles.push_back(w.beta);
            k.steerable_names.push_back(w.name);
        }

    return k;
}
