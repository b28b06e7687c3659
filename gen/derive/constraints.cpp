// constraints.cpp: see constraints.h.
#include "constraints.h"
#include "error.h"

using namespace GiNaC;

namespace {

std::string quoted_names(const Model &m, const std::vector<size_t> &wheels)
{
    std::string out;
    for (size_t i = 0; i < wheels.size(); ++i) out += (i ? ", '" : "'") + m.wheels[wheels[i]].name + "'";
    return out;
}

// The rows of a on the platform twist only (the first three columns).
Rows twist_columns(const Rows &a, const std::vector<size_t> &which)
{
    Rows out;
    for (size_t i : which) out.push_back(exvector(a[i].begin(), a[i].begin() + 3));
    return out;
}

}  // namespace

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
            auto bg = constant_angle(m, k, w, w.beta + w.gamma, "beta + gamma", w.gamma_line);
            PlaneAngle abg = plane_angle(m, k, w, bg.first, bg.second);
            roll[0] = -abg.s;
            roll[1] = abg.c;
            roll[2] = (length(m, k, w) * bg.first).expand();
            roll[first_phi + i] = (w.radius * constant_angle(m, k, w, w.gamma, "gamma", w.gamma_line).first).expand();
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

std::vector<ConstraintRow> constraint_rows(const Model &m)
{
    std::vector<ConstraintRow> rows;
    for (size_t i = 0; i < m.wheels.size(); ++i) rows.push_back({i, ConstraintRow::Rolling});
    for (size_t i = 0; i < m.wheels.size(); ++i)
        if (m.wheels[i].type != WheelType::Swedish) rows.push_back({i, ConstraintRow::NoSlip});
    return rows;
}

void mobility_class(const Model &m, const Constraints &c, Mechanics &k)
{
    Rows c1 = twist_columns(c.rows, c.c1);
    size_t rank = row_structure(c1, k.angles).kept.size();
    k.delta_m = 3 - rank;
    std::vector<size_t> fixed_rows;
    for (size_t j = 0; j < c.c1.size(); ++j)
        if (m.wheels[c.c1_wheel[j]].type == WheelType::Fixed) fixed_rows.push_back(c.c1[j]);
    Rows fixed = twist_columns(c.rows, fixed_rows);
    RowStructure fs = row_structure(fixed, k.angles);
    if (fs.kept.size() == 3)
        throw gen_error(m.source, "the fixed wheels " + quoted_names(m, c.fixed_wheel) +
                                      " cannot all roll (mobility 0): their axles neither share one line, nor meet in one point, nor are "
                                      "parallel, so the robot cannot move");
    if (k.delta_m == 0)
        throw gen_error(m.source, "the wheels admit no motion (mobility 0): the no-slip rows of wheels " +
                                      quoted_names(m, c.c1_wheel) + " leave no platform velocity");
    if (fs.kept.size() == 2) {
        // The one twist both rows allow, their cross product: a turn about a
        // point, or (no yaw) a translation across parallel axles.
        const exvector &a = fixed[fs.kept[0]], &b = fixed[fs.kept[1]];
        bool parallel = trig_is_zero(a[0] * b[1] - a[1] * b[0], k.angles);
        throw gen_error(m.source, "fixed wheels " + quoted_names(m, c.fixed_wheel) + " do not share one axle line: " +
                                      (parallel ? "on parallel axles they can all roll only while the platform moves straight "
                                                  "across them, and it could never turn"
                                                : "the platform could only turn about the point where their axles meet"));
    }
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
