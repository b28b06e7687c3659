// mechanics.cpp: derivation of the constrained and reduced dynamics.
//
// Kinematics are written on the body twist eta = R(theta) xidot, where theta
// drops out; theta enters A, S, M and V only through the final change of
// variables, as the symbols s_theta, c_theta.
#include "mechanics.h"
#include "error.h"
#include "linear.h"
#include "names.h"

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

// cos and sin of a constant wheel angle (alpha may be atan2 of a position).
std::pair<ex, ex> constant_angle(const Model &m, Mechanics &k, const Wheel &w, const ex &u, const char *what)
{
    return cos_sin(u, {}, k.angles, at_line(m.source, w.line) + ": wheel '" + w.name + "' " + what);
}

// l, square roots on radical symbols (l = sqrt(a^2 + b^2) for a wheel at (a, b)).
ex length(const Model &m, Mechanics &k, const Wheel &w)
{
    return algebraic(w.l, k.angles, at_line(m.source, w.line) + ": wheel '" + w.name + "' l");
}

PlaneAngle plane_angle(const Model &m, Mechanics &k, const Wheel &w, const ex &cb, const ex &sb)
{
    auto a = constant_angle(m, k, w, w.alpha, "alpha");
    ex ca = a.first, sa = a.second;
    return {(ca * cb - sa * sb).expand(), (sa * cb + ca * sb).expand()};
}

std::string quoted_names(const Model &m, const std::vector<size_t> &wheels)
{
    std::string out;
    for (size_t i = 0; i < wheels.size(); ++i) out += (i ? ", '" : "'") + m.wheels[wheels[i]].name + "'";
    return out;
}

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
            k.tau.push_back(symbol(torque_name(m.wheels[i].name)));
            k.tau_meaning.push_back("torque on wheel '" + m.wheels[i].name + "' about its axle");
        }
    for (size_t i = 0; i < m.steering.size(); ++i)
        if (m.steering[i].driven) {
            k.driven_q.push_back(k.steer_q[i]);
            k.tau.push_back(symbol(torque_name(m.steering[i].name)));
            k.tau_meaning.push_back("steering torque on '" + m.steering[i].name + "'");
        }
    for (size_t i = 0, c = 0; i < m.wheels.size(); ++i) {
        if (m.wheels[i].type != WheelType::Castor) continue;
        if (m.wheels[i].steer_driven) {
            k.driven_q.push_back(k.castor_q[c]);
            k.tau.push_back(symbol(castor_torque_name(m.wheels[i].name)));
            k.tau_meaning.push_back("steering torque on castor '" + m.wheels[i].name + "'");
        }
        ++c;
    }
}

// cos beta, sin beta of each wheel on the angle symbols, and for a steerable
// wheel d beta / d sigma_i (its yaw rate is theta dot + sum of those times sigma_i dot).
struct WheelAngle {
    ex cb, sb;
    exvector dbeta;
};

std::vector<WheelAngle> wheel_angles(const Model &m, Mechanics &k)
{
    std::vector<WheelAngle> out;
    size_t castor = 0;
    for (auto &w : m.wheels) {
        WheelAngle a;
        std::string where = at_line(m.source, w.line) + ": wheel '" + w.name + "' beta";
        if (w.type == WheelType::Castor) {
            const Angle b = k.angles[1 + castor++];
            a.cb = b.c;
            a.sb = b.s;
        } else if (w.type == WheelType::Steerable) {
            auto cs = cos_sin(w.beta, k.steer, k.angles, where);
            a.cb = cs.first;
            a.sb = cs.second;
            for (auto &s : k.steer) a.dbeta.push_back(on_trig_symbols(w.beta.diff(s.sigma), k.steer, k.angles, where));
        } else {
            auto cs = constant_angle(m, k, w, w.beta, "beta");
            a.cb = cs.first;
            a.sb = cs.second;
        }
        out.push_back(a);
    }
    return out;
}

// Campion's rows in the body frame, on (eta, betadot, sigmadot, phidot): all
// rolling rows first (a Swedish wheel has only that one), then all no-slip rows.
struct Constraints {
    Rows rows;
    std::vector<size_t> c1, c1_wheel;  // no-slip rows of fixed and steerable wheels, and their wheels
    std::vector<size_t> fixed_wheel;   // the fixed ones among them
};

Constraints body_constraints(const Model &m, Mechanics &k, const std::vector<WheelAngle> &ang)
{
    size_t nq = k.nq(), castor = 0, nw = m.wheels.size();
    size_t first_phi = 3 + k.castor_q.size() + k.steer_q.size();
    Rows noslip;
    Constraints out;
    std::vector<size_t> noslip_wheel;
    for (size_t i = 0; i < nw; ++i) {
        const Wheel &w = m.wheels[i];
        exvector roll(nq, 0), slip(nq, 0);
        if (w.type == WheelType::Swedish) {
            auto bg = constant_angle(m, k, w, w.beta + w.gamma, "beta + gamma");
            PlaneAngle abg = plane_angle(m, k, w, bg.first, bg.second);
            roll[0] = -abg.s;
            roll[1] = abg.c;
            roll[2] = (length(m, k, w) * bg.first).expand();
            roll[first_phi + i] = (w.radius * constant_angle(m, k, w, w.gamma, "gamma").first).expand();
            out.rows.push_back(roll);
            continue;
        }
        const ex &cb = ang[i].cb, &sb = ang[i].sb;
        PlaneAngle ab = plane_angle(m, k, w, cb, sb);
        roll[0] = -ab.s;
        roll[1] = ab.c;
        ex l = length(m, k, w);
        roll[2] = (l * cb).expand();
        roll[first_phi + i] = w.radius;
        slip[0] = ab.c;
        slip[1] = ab.s;
        if (w.type == WheelType::Castor) {
            slip[2] = (w.offset + l * sb).expand();
            slip[k.castor_q[castor]] = w.offset;
            ++castor;
        } else {
            slip[2] = (l * sb).expand();
        }
        out.rows.push_back(roll);
        noslip.push_back(slip);
        noslip_wheel.push_back(i);
    }
    for (size_t j = 0; j < noslip.size(); ++j) {
        size_t wheel = noslip_wheel[j];
        if (m.wheels[wheel].type != WheelType::Castor) {
            out.c1.push_back(out.rows.size());
            out.c1_wheel.push_back(wheel);
            if (m.wheels[wheel].type == WheelType::Fixed) out.fixed_wheel.push_back(wheel);
        }
        out.rows.push_back(noslip[j]);
    }
    return out;
}

// The wheel and kind of each row of body_constraints, in its order: every
// wheel's rolling row, then the no-slip row of each wheel that has one (a
// Swedish wheel has none).
std::vector<ConstraintRow> constraint_rows(const Model &m)
{
    std::vector<ConstraintRow> rows;
    for (size_t i = 0; i < m.wheels.size(); ++i) rows.push_back({i, ConstraintRow::Rolling});
    for (size_t i = 0; i < m.wheels.size(); ++i)
        if (m.wheels[i].type != WheelType::Swedish) rows.push_back({i, ConstraintRow::NoSlip});
    return rows;
}

// The rows of a on the platform twist only (the first three columns).
Rows twist_columns(const Rows &a, const std::vector<size_t> &which)
{
    Rows out;
    for (size_t i : which) out.push_back(exvector(a[i].begin(), a[i].begin() + 3));
    return out;
}

// Campion's degree of mobility: 3 - rank C1*, C1* the no-slip rows of the
// fixed and steerable wheels; and the refusals that need only those rows.
void mobility_class(const Model &m, const Constraints &c, Mechanics &k)
{
    Rows c1 = twist_columns(c.rows, c.c1);
    size_t rank = row_structure(c1, k.angles).kept.size();
    k.delta_m = 3 - rank;
    if (k.delta_m == 0)
        throw gen_error(m.source, "the wheels admit no motion (mobility 0): the no-slip rows of wheels " +
                                      quoted_names(m, c.c1_wheel) + " leave no platform velocity");
    std::vector<size_t> fixed_rows;
    for (size_t j = 0; j < c.c1.size(); ++j)
        if (m.wheels[c.c1_wheel[j]].type == WheelType::Fixed) fixed_rows.push_back(c.c1[j]);
    if (row_structure(twist_columns(c.rows, fixed_rows), k.angles).kept.size() > 1)
        throw gen_error(m.source, "fixed wheels " + quoted_names(m, c.fixed_wheel) +
                                      " do not share one axle line: the platform could only turn about a fixed point");
    if (m.velocities.size() > k.delta_m)
        throw gen_error(at_line(m.source, m.velocities[k.delta_m].line),
                        "too many velocities: the degree of mobility is " + std::to_string(k.delta_m) + ", " +
                            std::to_string(m.velocities.size()) + " are given");
    if (!m.velocities.empty() && m.velocities.size() < k.delta_m)
        throw gen_error(at_line(m.source, m.velocities.back().line),
                        "too few velocities: the degree of mobility is " + std::to_string(k.delta_m) + ", only " +
                            std::to_string(m.velocities.size()) + " are given");
}

// Campion's degree of steerability: the rank, over the steering rates, of the
// turning of the admissible twists ker C1*(sigma). With K a basis of that
// space (C1* K = 0), a rate zeta turns it by (dC1*/dsigma . zeta) K, so
// delta_s is the rank of the columns vec((dC1*/dsigma_i) K).
void steerability(const Model &m, const Constraints &c, const Rows &s_body, Mechanics &k)
{
    Rows c1 = twist_columns(c.rows, c.c1), turns;
    for (size_t i = 0; i < k.steer_q.size(); ++i) {
        exvector v;
        for (auto &row : c1)
            for (size_t j = 0; j < k.delta_m; ++j) {
                ex e = 0;
                for (size_t a = 0; a < 3; ++a) e += partial(row[a], k.steer_q[i], k.q, k.angles) * s_body[a][j];
                v.push_back(trig_reduce(e, k.angles));
            }
        turns.push_back(v);
    }
    k.delta_s = turns.empty() ? 0 : row_structure(turns, k.angles).kept.size();
    if (m.steering.size() > k.delta_s) {
        std::string names;
        for (size_t i = 0; i < m.steering.size(); ++i) names += (i ? ", '" : "'") + m.steering[i].name + "'";
        std::vector<size_t> steered;
        for (size_t i = 0; i < m.wheels.size(); ++i)
            if (m.wheels[i].type == WheelType::Steerable) steered.push_back(i);
        throw gen_error(at_line(m.source, m.steering[k.delta_s].line),
                        std::to_string(m.steering.size()) + " steering coordinates (" + names +
                            ") but the degree of steerability is " + std::to_string(k.delta_s) + ": wheels " +
                            quoted_names(m, steered) + " turn the admissible twists in only " +
                            std::to_string(k.delta_s) + " independent way(s)");
    }
    bool campion = (k.delta_m == 3 && k.delta_s == 0) || (k.delta_m == 2 && k.delta_s <= 1) ||
                   (k.delta_m == 1 && (k.delta_s == 1 || k.delta_s == 2));
    if (!campion)
        throw gen_error(m.source, "class (" + std::to_string(k.delta_m) + ", " + std::to_string(k.delta_s) +
                                      ") is none of Campion's five: (3,0), (2,0), (2,1), (1,1), (1,2)");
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
        std::string where = at_line(m.source, v.line) + ": velocity '" + v.name + "' body";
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
    auto varies = [&](const ex &f) {
        for (auto &a : angles)
            if (f.has(a.s) || f.has(a.c)) return true;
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

// The kinetic energy as one expanded term per body: the platform, each wheel,
// each steering mechanism. A body's term holds only its own coordinates.
std::vector<ex> kinetic_energy_bodies(const Model &m, Mechanics &k, const std::vector<WheelAngle> &ang, const exvector &eta)
{
    const ex half = numeric(1, 2);
    ex w = eta[2];
    std::vector<ex> T{(half * m.platform_mass * (pow(eta[0] - w * m.com_y, 2) + pow(eta[1] + w * m.com_x, 2)) +
                       half * m.platform_inertia * w * w)
                          .expand()};
    size_t castor = 0, first_phi = 3 + k.castor_q.size() + k.steer_q.size();
    for (size_t i = 0; i < m.wheels.size(); ++i) {
        const Wheel &wh = m.wheels[i];
        auto alpha = constant_angle(m, k, wh, wh.alpha, "alpha");
        ex l = length(m, k, wh);
        ex px = (l * alpha.first).expand(), py = (l * alpha.second).expand();
        ex vx = 0, vy = 0, yaw = w;
        if (wh.type == WheelType::Castor) {
            ex betadot = k.qdot[k.castor_q[castor]];
            PlaneAngle ab = plane_angle(m, k, wh, ang[i].cb, ang[i].sb);
            // wheel centre = axis + d (sin(a+b), -cos(a+b)); it turns with beta
            px += wh.offset * ab.s;
            py -= wh.offset * ab.c;
            vx = wh.offset * ab.c * betadot;
            vy = wh.offset * ab.s * betadot;
            yaw += betadot;
            ++castor;
        } else if (wh.type == WheelType::Steerable) {
            for (size_t j = 0; j < k.steer_q.size(); ++j) yaw += ang[i].dbeta[j] * k.qdot[k.steer_q[j]];
        }
        vx += eta[0] - w * py;
        vy += eta[1] + w * px;
        ex phidot = k.qdot[first_phi + i];
        T.push_back((half * wh.mass * (vx * vx + vy * vy) + half * wh.spin_inertia * phidot * phidot +
                     half * wh.yaw_inertia * yaw * yaw)
                        .expand());
    }
    // A steering mechanism turns about a vertical axis fixed in the platform.
    for (size_t j = 0; j < m.steering.size(); ++j) {
        ex yaw = w + k.qdot[k.steer_q[j]];
        T.push_back((half * m.steering[j].inertia * yaw * yaw).expand());
    }
    return T;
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
    size_t nq = k.nq();
    const Angle th = k.angles[0];
    Frame f{th.c, th.s};

    // Constraints: class, rank and dependent rows, then S in the body frame.
    std::vector<WheelAngle> ang = wheel_angles(m, k);
    Constraints cons = body_constraints(m, k, ang);
    const Rows &a_body = cons.rows;
    k.rows = constraint_rows(m);
    mobility_class(m, cons, k);
    RowStructure rs = row_structure(a_body, k.angles);
    k.rank = rs.kept.size();
    k.independent_rows = rs.kept;
    k.dependent_rows = rs.dependent;
    k.mobility = nq - k.rank;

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
    size_t nnu = k.nnu();
    steerability(m, cons, s_body, k);
    k.singular_where = singular_factors(s_body, k.angles);
    k.twist_map = matrix(3, nnu);
    for (size_t i = 0; i < 3; ++i)
        for (size_t j = 0; j < nnu; ++j) k.twist_map(i, j) = s_body[i][j];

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

    // Kinetic energy in qdot, M its Hessian, V = d/dt(M qdot) - dT/dq at fixed qdot.
    exvector qd(k.qdot.begin(), k.qdot.end()), eta(3);
    for (size_t j = 0; j < 3; ++j) eta[j] = f.eta(qd, j);
    std::vector<ex> bodies = kinetic_energy_bodies(m, k, ang, eta);
    ex T = 0;
    for (const ex &t : bodies) T += t;
    k.T = T.expand();
    // M and V summed over the bodies: each body's term holds few coordinates,
    // so its derivatives cost what its own terms cost, and the whole grows
    // linearly in the wheels. The sums are reduced once, entry by entry.
    matrix M(nq, nq);
    exvector V(nq, 0);
    for (const ex &t : bodies) {
        Symbols held = symbols_in(t);
        std::vector<size_t> rates, coords = varies_with(held, k.q, k.angles);
        for (size_t i = 0; i < nq; ++i)
            if (held.count(k.qdot[i])) rates.push_back(i);
        auto along_body = [&](const ex &e) {
            ex d = 0;
            for (size_t c : coords) d += partial(e, c, k.q, k.angles) * qd[c];
            return d;
        };
        for (size_t i : rates) {
            ex dT = derivative(t, k.qdot[i]), p = 0;
            for (size_t j : rates) {
                ex mij = derivative(dT, k.qdot[j]);
                if (j >= i) M(i, j) += mij;
                p += mij * k.qdot[j];
            }
            V[i] += along_body(p);
        }
        for (size_t c : coords) V[c] -= partial(t, c, k.q, k.angles);
    }
    k.M = matrix(nq, nq);
    for (size_t i = 0; i < nq; ++i)
        for (size_t j = i; j < nq; ++j) k.M(i, j) = k.M(j, i) = trig_reduce(M(i, j), k.angles);
    k.V = matrix(nq, 1);
    for (size_t i = 0; i < nq; ++i) k.V(i, 0) = trig_reduce(V[i], k.angles);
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
    matrix Vnu = ex_to<matrix>(k.V.subs(on_nu, subs_options::no_pattern));  // symbols only: a lookup, not a match per entry of on_nu
    k.h = reduced(St.mul(k.M.mul(Sdot.mul(nuvec)).add(Vnu)), k.angles);
    k.E = reduced(St.mul(k.B), k.angles);
    k.nudot = reduced_accelerations(k.H, k.h, k.E, k.tau);
    k.energy = 0;
    for (size_t i = 0; i < nnu; ++i)
        for (size_t j = 0; j < nnu; ++j) k.energy += numeric(1, 2) * k.nu[i] * k.H(i, j) * k.nu[j];

    for (auto &w : m.wheels)
        if (w.type == WheelType::Steerable) {
            k.steering_angles.push_back(w.beta);
            k.steerable_names.push_back(w.name);
        }

    // Castor trailing angles for a platform moving with body twist
    // (v_x, v_y, omega): the steering axis moves at u, the wheel centre sits
    // at axis + d (sin(a+b), -cos(a+b)), and its no-slip row reads
    // u . n + (omega + betadot) d = 0 with n = (cos(a+b), sin(a+b)). So beta
    // stands still where u . n = -omega d: a + b = psi - acos(-omega d / |u|),
    // psi the heading of u; the minus branch trails (at omega = 0 it is
    // atan2(-u_x, u_y)). Where |u| < |omega| d no castor can trail: NaN. The
    // twist is the runtime's to choose.
    for (auto &w : m.wheels)
        if (w.type == WheelType::Castor) {
            ex px = w.l * cos(w.alpha), py = w.l * sin(w.alpha);
            ex ux = k.twist[0] - k.twist[2] * py, uy = k.twist[1] + k.twist[2] * px;
            ex wd = k.twist[2] * w.offset;
            k.castor_trail.push_back(atan2(uy, ux) - atan2(sqrt(ux * ux + uy * uy - wd * wd), -wd) - w.alpha);
        }
    return k;
}
