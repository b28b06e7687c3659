// mechanics.cpp: derivation of the constrained and reduced dynamics.
//
// Kinematics are written on the body twist eta = R(theta) xidot, where theta
// drops out; theta enters A, S, M and V only through the final change of
// variables, as the symbols s_theta, c_theta.
#include "mechanics.h"
#include "error.h"
#include "horner.h"
#include "linear.h"

#include <algorithm>
#include <cmath>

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

// cos and sin of alpha + beta, expanded so that beta's symbols stay polynomial.
struct PlaneAngle {
    ex c, s;
};

PlaneAngle plane_angle(const Wheel &w, const ex &cb, const ex &sb)
{
    ex ca = cos(w.alpha), sa = sin(w.alpha);
    return {(ca * cb - sa * sb).expand(), (sa * cb + ca * sb).expand()};
}

void set_coordinates(const Model &m, Mechanics &k)
{
    auto add = [&](const std::string &name) {
        k.q.push_back(symbol(name));
        k.qdot.push_back(symbol("d" + name));
        k.q_names.push_back(name);
        return k.q.size() - 1;
    };
    add("x");
    add("y");
    add("theta");
    k.angles.push_back({2, symbol("s_theta"), symbol("c_theta")});
    for (auto &w : m.wheels)
        if (w.type == WheelType::Castor) {
            size_t i = add("beta_" + w.name);
            k.castor_q.push_back(i);
            k.angles.push_back({i, symbol("s_beta_" + w.name), symbol("c_beta_" + w.name)});
        }
    for (auto &w : m.wheels) {
        size_t i = add("phi_" + w.name);
        if (w.driven) {
            k.driven_q.push_back(i);
            k.tau.push_back(symbol("tau_" + w.name));
        }
    }
    for (auto &v : m.velocities) k.nu.push_back(symbol(v.name));
}

const Angle &castor_angle(const Mechanics &k, size_t castor)
{
    return k.angles[castor + 1];
}

// Campion's rows in the body frame, on (eta, betadot, phidot): all rolling
// rows first, then all no-slip rows (eq. 11's order).
Rows body_constraints(const Model &m, const Mechanics &k)
{
    size_t nq = k.nq(), castor = 0, nw = m.wheels.size();
    Rows rolling, noslip;
    size_t first_phi = 3 + k.castor_q.size();
    for (size_t i = 0; i < nw; ++i) {
        const Wheel &w = m.wheels[i];
        exvector roll(nq, 0), slip(nq, 0);
        ex cb, sb;
        if (w.type == WheelType::Castor) {
            cb = castor_angle(k, castor).c;
            sb = castor_angle(k, castor).s;
        } else {
            cb = cos(w.beta);
            sb = sin(w.beta);
        }
        PlaneAngle ab = plane_angle(w, cb, sb);
        roll[0] = -ab.s;
        roll[1] = ab.c;
        roll[2] = (w.l * cb).expand();
        roll[first_phi + i] = w.radius;
        slip[0] = ab.c;
        slip[1] = ab.s;
        if (w.type == WheelType::Castor) {
            slip[2] = (w.offset + w.l * sb).expand();
            slip[k.castor_q[castor]] = w.offset;
            ++castor;
        } else {
            slip[2] = (w.l * sb).expand();
        }
        rolling.push_back(roll);
        noslip.push_back(slip);
    }
    rolling.insert(rolling.end(), noslip.begin(), noslip.end());
    return rolling;
}

// The wheel and kind of each row of body_constraints, in its order.
std::vector<ConstraintRow> constraint_rows(const Model &m)
{
    std::vector<ConstraintRow> rows;
    for (size_t i = 0; i < m.wheels.size(); ++i) rows.push_back({i, ConstraintRow::Rolling});
    for (size_t i = 0; i < m.wheels.size(); ++i) rows.push_back({i, ConstraintRow::NoSlip});
    return rows;
}

// The velocity rows N_body: nu_k = body_k . eta.
Rows body_velocity_rows(const Model &m, const Mechanics &k)
{
    Rows n;
    for (auto &v : m.velocities) {
        exvector row(k.nq(), 0);
        for (int j = 0; j < 3; ++j) row[j] = v.body[j];
        n.push_back(row);
    }
    return n;
}

void rank_and_dependencies(const Model &m, const Rows &a, Mechanics &k)
{
    RowStructure rs = row_structure(a, k.angles);
    k.rank = rs.kept.size();
    k.independent_rows = rs.kept;
    k.dependent_rows = rs.dependent;
    k.mobility = k.nq() - k.rank;
    if (k.mobility == 0)
        throw gen_error(m.source, "the wheels admit no motion (mobility 0): check the fixed wheels' directions");
    if (m.velocities.size() > k.mobility)
        throw gen_error(at_line(m.source, m.velocities[k.mobility].line),
                        "too many velocities: the mobility is " + std::to_string(k.mobility) + ", " +
                            std::to_string(m.velocities.size()) + " are given");
    if (m.velocities.size() < k.mobility)
        throw gen_error(at_line(m.source, m.velocities.back().line),
                        "too few velocities: the mobility is " + std::to_string(k.mobility) + ", only " +
                            std::to_string(m.velocities.size()) + " are given");
}

ex kinetic_energy_body(const Model &m, const Mechanics &k, const exvector &eta)
{
    const ex half = numeric(1, 2);
    ex w = eta[2];
    ex T = half * m.platform_mass * (pow(eta[0] - w * m.com_y, 2) + pow(eta[1] + w * m.com_x, 2)) +
           half * m.platform_inertia * w * w;
    size_t castor = 0, first_phi = 3 + k.castor_q.size();
    for (size_t i = 0; i < m.wheels.size(); ++i) {
        const Wheel &wh = m.wheels[i];
        ex px = wh.l * cos(wh.alpha), py = wh.l * sin(wh.alpha);
        ex vx = 0, vy = 0, yaw = w;
        if (wh.type == WheelType::Castor) {
            const Angle &a = castor_angle(k, castor);
            ex betadot = k.qdot[k.castor_q[castor]];
            PlaneAngle ab = plane_angle(wh, a.c, a.s);
            // wheel centre = axis + d (sin(a+b), -cos(a+b)); it turns with beta
            px += wh.offset * ab.s;
            py -= wh.offset * ab.c;
            vx = wh.offset * ab.c * betadot;
            vy = wh.offset * ab.s * betadot;
            yaw += betadot;
            ++castor;
        }
        vx += eta[0] - w * py;
        vy += eta[1] + w * px;
        ex phidot = k.qdot[first_phi + i];
        T += half * wh.mass * (vx * vx + vy * vy) + half * wh.spin_inertia * phidot * phidot +
             half * wh.yaw_inertia * yaw * yaw;
    }
    return T.expand();
}

matrix reduced(const matrix &a, const std::vector<Angle> &angles)
{
    matrix out(a.rows(), a.cols());
    for (unsigned i = 0; i < a.rows(); ++i)
        for (unsigned j = 0; j < a.cols(); ++j) out(i, j) = trig_reduce(a(i, j), angles);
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

// nudot = adj(H) (E tau - h) / det H, unexpanded so that the printer's CSE
// evaluates every entry of H and h once. The mobility is at most 3, so the
// adjugate is cheap.
void solve_reduced(Mechanics &k)
{
    size_t n = k.nnu();
    exvector rhs(n);
    for (size_t i = 0; i < n; ++i) {
        ex f = -k.h(i, 0);
        for (size_t j = 0; j < k.ntau(); ++j) f += k.E(i, j) * k.tau[j];
        rhs[i] = f;
    }
    ex det = cofactor_det(k.H);
    k.nudot.assign(n, 0);
    for (size_t i = 0; i < n; ++i) {
        ex sum = 0;
        for (size_t j = 0; j < n; ++j) {
            ex cof = n == 1 ? ex(1) : (((i + j) % 2) ? -1 : 1) * cofactor_det(minor_of(k.H, j, i));
            sum += cof * rhs[j];
        }
        k.nudot[i] = sum / det;
    }
}

matrix nested(const matrix &a, const std::vector<symbol> &vars)
{
    matrix out(a.rows(), a.cols());
    for (unsigned i = 0; i < a.rows(); ++i)
        for (unsigned j = 0; j < a.cols(); ++j) out(i, j) = horner(a(i, j), vars);
    return out;
}

}  // namespace

Mechanics derive(const Model &m)
{
    Mechanics k;
    set_coordinates(m, k);
    size_t nq = k.nq(), nnu = k.nnu();
    const Angle &th = k.angles[0];
    Frame f{th.c, th.s};

    // Constraints: rank, dependent rows, then S in the body frame.
    Rows a_body = body_constraints(m, k);
    k.rows = constraint_rows(m);
    rank_and_dependencies(m, a_body, k);

    Rows system, rhs;
    for (size_t i : k.independent_rows) {
        system.push_back(a_body[i]);
        rhs.push_back(exvector(nnu, 0));
    }
    Rows n_body = body_velocity_rows(m, k);
    for (size_t i = 0; i < nnu; ++i) {
        system.push_back(n_body[i]);
        exvector e(nnu, 0);
        e[i] = 1;
        rhs.push_back(e);
    }
    Rows s_body;
    if (!symbolic_solve(system, rhs, k.angles, s_body))
        throw gen_error(at_line(m.source, m.velocities[0].line),
                        "the velocities do not span the mobility: [A; N] is singular (dependent or constrained velocity rows)");

    // Back to q: A = A_body blockdiag(R, I), S = blockdiag(R^T, I) S_body.
    size_t nc = a_body.size();
    k.A = matrix(nc, nq);
    for (size_t i = 0; i < nc; ++i) {
        ex a[3] = {a_body[i][0], a_body[i][1], a_body[i][2]}, w[3];
        f.to_world(a, w);
        for (size_t j = 0; j < nq; ++j) k.A(i, j) = j < 3 ? w[j].expand() : a_body[i][j];
    }
    k.N = matrix(nnu, nq);
    for (size_t i = 0; i < nnu; ++i) {
        ex a[3] = {n_body[i][0], n_body[i][1], n_body[i][2]}, w[3];
        f.to_world(a, w);
        for (size_t j = 0; j < 3; ++j) k.N(i, j) = w[j].expand();
    }
    k.S = matrix(nq, nnu);
    for (size_t j = 0; j < nnu; ++j) {
        k.S(0, j) = (f.c * s_body[0][j] - f.s * s_body[1][j]).expand();
        k.S(1, j) = (f.s * s_body[0][j] + f.c * s_body[1][j]).expand();
        for (size_t i = 2; i < nq; ++i) k.S(i, j) = s_body[i][j];
    }

    // Kinetic energy in qdot, M its Hessian, V = d/dt(M qdot) - dT/dq at fixed qdot.
    exvector qd(k.qdot.begin(), k.qdot.end()), eta(3);
    for (size_t j = 0; j < 3; ++j) eta[j] = f.eta(qd, j);
    ex T = kinetic_energy_body(m, k, eta);
    k.M = matrix(nq, nq);
    for (size_t i = 0; i < nq; ++i) {
        ex dT = T.diff(k.qdot[i]);  // once per row: differentiating all of T is the costly part
        for (size_t j = i; j < nq; ++j) k.M(i, j) = k.M(j, i) = trig_reduce(dT.diff(k.qdot[j]), k.angles);
    }
    k.V = matrix(nq, 1);
    for (size_t i = 0; i < nq; ++i) {
        ex p = 0;
        for (size_t j = 0; j < nq; ++j) p += k.M(i, j) * k.qdot[j];
        k.V(i, 0) = trig_reduce(along(p, k.q, k.angles, qd) - partial(T, i, k.q, k.angles), k.angles);
    }
    k.B = matrix(nq, k.ntau());
    for (size_t j = 0; j < k.ntau(); ++j) k.B(k.driven_q[j], j) = 1;

    // Reduced equations.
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
    matrix Vnu = ex_to<matrix>(k.V.subs(on_nu));
    k.h = reduced(St.mul(k.M.mul(Sdot.mul(nuvec)).add(Vnu)), k.angles);
    k.E = reduced(St.mul(k.B), k.angles);
    std::vector<symbol> trig, nu_trig(k.nu);
    for (auto &a : k.angles) {
        trig.push_back(a.s);
        trig.push_back(a.c);
    }
    nu_trig.insert(nu_trig.end(), trig.begin(), trig.end());
    k.H = nested(k.H, trig);
    k.h = nested(k.h, nu_trig);
    solve_reduced(k);
    k.energy = 0;
    for (size_t i = 0; i < nnu; ++i)
        for (size_t j = 0; j < nnu; ++j) k.energy += numeric(1, 2) * k.nu[i] * k.H(i, j) * k.nu[j];

    // Castor trailing angles for a platform moving with body twist
    // (v_x, v_y, omega): each wheel centre, axis + d (sin(a+b), -cos(a+b)),
    // trails its steering axis against that axis's own velocity u, so
    // a + b = atan2(-u_x, u_y). The twist is the runtime's to choose.
    for (auto &w : m.wheels)
        if (w.type == WheelType::Castor) {
            ex px = w.l * cos(w.alpha), py = w.l * sin(w.alpha);
            ex ux = k.twist[0] - k.twist[2] * py, uy = k.twist[1] + k.twist[2] * px;
            k.castor_trail.push_back(atan2(-ux, uy) - w.alpha);
        }
    return k;
}
