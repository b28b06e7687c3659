// ground_forces.cpp: what the ground must transmit. The multipliers of
// M qdd + V = B tau - A^T lambda, each wheel's horizontal force in its own
// frame, and the vertical loads of a rigid platform on its contacts.
//
// Everything is solved in the body frame: A = A_b blockdiag(R, I) with R the
// rotation by theta, so A^T lambda = r is A_b^T lambda = blockdiag(R, I) r,
// whose coefficients hold no theta.
#include "firmware_api.h"
#include "names.h"
#include "linear.h"
#include "straight_line.h"

#include <algorithm>
#include <cmath>
#include <functional>

using namespace GiNaC;

namespace {

Rows body_rows(const Mechanics &k)
{
    const Angle &th = k.angles[0];
    Rows a(k.nc(), exvector(k.nq()));
    for (size_t i = 0; i < k.nc(); ++i) {
        a[i][0] = trig_reduce(k.A(i, 0) * th.c + k.A(i, 1) * th.s, k.angles);
        a[i][1] = trig_reduce(-k.A(i, 0) * th.s + k.A(i, 1) * th.c, k.angles);
        for (size_t j = 2; j < k.nq(); ++j) a[i][j] = k.A(i, j);
    }
    return a;
}

// The minimum-norm lambda of A_b^T lambda = r_b, on locals. With K the rows
// of A kept by the rank analysis (full row rank) and D the others, A_D =
// C A_K. The minimum-norm lambda lies in the range of A_b, {[mu; C mu]}, so
// A_K^T (I + C^T C) mu = r_b, whence (I + C^T C) mu = G^-1 A_K r_b with G =
// A_K A_K^T, and C^T = G^-1 A_K A_D^T. Both G and I + C^T C are symmetric
// positive definite wherever A_K has full rank.
exvector minimum_norm_lambda(const Mechanics &k, const exvector &r, Locals &L)
{
    Rows a = body_rows(k);
    const std::vector<size_t> &K = k.independent_rows;
    size_t rank = K.size(), nq = k.nq();
    std::vector<size_t> D;
    for (size_t i = 0; i < k.nc(); ++i)
        if (std::find(K.begin(), K.end(), i) == K.end()) D.push_back(i);
    auto dot = [&](const exvector &u, const exvector &v) {
        ex s = 0;
        for (size_t e = 0; e < nq; ++e) s += u[e] * v[e];
        return L.define(s);
    };
    Rows G(rank, exvector(rank)), R(rank, exvector(1 + D.size()));
    for (size_t i = 0; i < rank; ++i) {
        for (size_t j = 0; j <= i; ++j) G[i][j] = G[j][i] = dot(a[K[i]], a[K[j]]);
        R[i][0] = dot(a[K[i]], r);
        for (size_t d = 0; d < D.size(); ++d) R[i][1 + d] = dot(a[K[i]], a[D[d]]);
    }
    Rows X = spd_solve(G, R, L);  // [G^-1 A_K r_b, C^T]
    exvector lambda(k.nc());
    if (D.empty()) {
        for (size_t i = 0; i < rank; ++i) lambda[K[i]] = X[i][0];
        return lambda;
    }
    Rows G2(rank, exvector(rank)), y(rank, exvector(1));
    for (size_t i = 0; i < rank; ++i) {
        y[i][0] = X[i][0];
        for (size_t j = 0; j <= i; ++j) {
            ex s = i == j ? 1 : 0;
            for (size_t d = 0; d < D.size(); ++d) s += X[i][1 + d] * X[j][1 + d];
            G2[i][j] = G2[j][i] = L.define(s);
        }
    }
    Rows mu = spd_solve(G2, y, L);
    for (size_t i = 0; i < rank; ++i) lambda[K[i]] = mu[i][0];
    for (size_t d = 0; d < D.size(); ++d) {
        ex s = 0;
        for (size_t i = 0; i < rank; ++i) s += X[i][1 + d] * mu[i][0];
        lambda[D[d]] = L.define(s);
    }
    return lambda;
}

// r_b = blockdiag(R, I) (B tau - M qdd - V - D) at qdot = S nu, for the given nudot.
exvector body_residual(const Mechanics &k, const exvector &nudot)
{
    matrix qdd = generalised_acceleration(k, nudot);
    exmap on_nu;
    for (size_t i = 0; i < k.nq(); ++i) {
        ex v = 0;
        for (size_t j = 0; j < k.nnu(); ++j) v += k.S(i, j) * k.nu[j];
        on_nu[k.qdot[i]] = v;
    }
    matrix V = ex_to<matrix>(k.V.add(k.D).subs(on_nu));
    exvector r(k.nq());
    for (size_t i = 0; i < k.nq(); ++i) {
        ex e = -V(i, 0);
        for (size_t j = 0; j < k.ntau(); ++j) e += k.B(i, j) * k.tau[j];
        for (size_t j = 0; j < k.nq(); ++j) e -= k.M(i, j) * qdd(j, 0);
        r[i] = e;
    }
    const Angle &th = k.angles[0];
    ex x = r[0], y = r[1];
    r[0] = th.c * x + th.s * y;
    r[1] = -th.s * x + th.c * y;
    return r;
}

// Contact point of each wheel in the body frame: below the wheel centre.
void contact_point(const Model &m, const Mechanics &k, size_t w, ex &px, ex &py)
{
    const Wheel &wh = m.wheels[w];
    px = wh.l * cos(wh.alpha);
    py = wh.l * sin(wh.alpha);
    if (wh.type == WheelType::Castor) {
        size_t c = 0;  // castor angles follow theta in k.angles, in wheel order
        for (size_t i = 0; i < w; ++i) c += m.wheels[i].type == WheelType::Castor;
        const Angle &a = k.angles[1 + c];
        ex ca = cos(wh.alpha), sa = sin(wh.alpha);
        px += wh.offset * (sa * a.c + ca * a.s);   // d sin(alpha + beta)
        py -= wh.offset * (ca * a.c - sa * a.s);   // d cos(alpha + beta)
    }
    px = px.expand();
    py = py.expand();
}

// The vertical balance's data: each contact's position and the right-hand
// side b = [m g, m g x_G - h m a_Gx, m g y_G - h m a_Gy] in the body frame.
struct LoadBalance {
    std::vector<ex> px, py;
    exvector b;
};

LoadBalance load_balance(const Model &m, const Mechanics &k, const ApiInputs &in)
{
    size_t nw = m.wheels.size();
    ex mass = m.platform_mass, gx = m.platform_mass * m.com_x, gy = m.platform_mass * m.com_y;
    std::vector<ex> px(nw), py(nw);
    for (size_t w = 0; w < nw; ++w) {
        contact_point(m, k, w, px[w], py[w]);
        mass += m.wheels[w].mass;
        gx += m.wheels[w].mass * px[w];
        gy += m.wheels[w].mass * py[w];
    }
    gx = (gx / mass).expand();
    gy = (gy / mass).expand();
    // a_G in the body frame, from its world position (x, y) + R^T p_G.
    const Angle &th = k.angles[0];
    exvector qd(k.nq());
    for (size_t i = 0; i < k.nq(); ++i) {
        ex v = 0;
        for (size_t j = 0; j < k.nnu(); ++j) v += k.S(i, j) * k.nu[j];
        qd[i] = v;
    }
    ex pos[2] = {k.q[0] + th.c * gx - th.s * gy, k.q[1] + th.s * gx + th.c * gy}, acc[2];
    for (int i = 0; i < 2; ++i) {
        ex vel = along(pos[i], k.q, k.angles, qd);
        acc[i] = along(vel, k.q, k.angles, qd);
        for (size_t j = 0; j < k.nnu(); ++j) acc[i] += vel.diff(k.nu[j]) * in.nudot.symbols[j];
    }
    // Expanded first: trig_reduce expands to test for a Laurent polynomial,
    // but a sum over 1/mass is not one, and then normal() runs on what it was
    // handed; on the nested products of along() that costs about 3 times the
    // expanded sum's, for the same result.
    ex ax = trig_reduce((th.c * acc[0] + th.s * acc[1]).expand(), k.angles);
    ex ay = trig_reduce((-th.s * acc[0] + th.c * acc[1]).expand(), k.angles);
    ex weight = mass * m.gravity, h = m.com_height;
    return {px, py, {weight, weight * gx - h * mass * ax, weight * gy - h * mass * ay}};
}

}  // namespace

// Normal loads: sum N = m g and, about the ground point below the mass
// centre G at height h, sum N_i (p_i - p_G) = -h m a_G (D'Alembert; the
// horizontal ground forces act at height 0; no roll or pitch motion).
Made make_normal_loads(Derivation &d)
{
    const Model &m = d.m;
    const Mechanics &k = d.k;
    size_t nw = m.wheels.size();
    LoadBalance lb = load_balance(m, k, d.in);
    const std::vector<ex> &px = lb.px, &py = lb.py;
    const exvector &b = lb.b;
    Rows G(3, exvector(nw));
    for (size_t w = 0; w < nw; ++w) {
        G[0][w] = 1;
        G[1][w] = px[w];
        G[2][w] = py[w];
    }
    // N = G^T (G G^T)^-1 b: for three contacts G^-1 b, for more the
    // minimum-norm loads, those of equal vertical stiffness under a rigid
    // platform (N linear in the contact position). The 3 x 3 inverse is the
    // adjugate over the determinant of unexpanded entries, which the CSE
    // shares; eliminating symbolically would multiply out the castor angles.
    bool square = nw == 3;
    matrix K(3, 3);
    for (size_t i = 0; i < 3; ++i)
        for (size_t j = 0; j < 3; ++j) {
            ex s = 0;
            if (square) s = G[i][j];
            else
                for (size_t w = 0; w < nw; ++w) s += G[i][w] * G[j][w];
            K(i, j) = s;
        }
    auto cof = [&](size_t i, size_t j) {  // cofactor of K(i, j)
        size_t r0 = i == 0 ? 1 : 0, r1 = i == 2 ? 1 : 2, c0 = j == 0 ? 1 : 0, c1 = j == 2 ? 1 : 2;
        return (((i + j) % 2) ? -1 : 1) * (K(r0, c0) * K(r1, c1) - K(r0, c1) * K(r1, c0));
    };
    ex det = K(0, 0) * cof(0, 0) + K(0, 1) * cof(0, 1) + K(0, 2) * cof(0, 2);
    // Supported if det does not vanish at the defaults and generic angles.
    exmap at = m.defaults();
    for (size_t a = 0; a < k.angles.size(); ++a) {
        double angle = 0.3 + 0.7 * a;
        at[k.angles[a].s] = std::sin(angle);
        at[k.angles[a].c] = std::cos(angle);
    }
    ex det_value = evalf(det.subs(at));
    bool supported = nw >= 3 && is_a<numeric>(det_value) && std::fabs(ex_to<numeric>(det_value).to_double()) > 1e-12;
    if (supported) {
        exvector y(3);  // K^-1 b
        for (size_t i = 0; i < 3; ++i) {
            ex s = 0;
            for (size_t j = 0; j < 3; ++j) s += cof(j, i) * b[j];
            y[i] = s / det;
        }
        matrix N(nw, 1);
        for (size_t w = 0; w < nw; ++w) {
            if (square) {
                N(w, 0) = y[w];
                continue;
            }
            ex n = 0;
            for (size_t i = 0; i < 3; ++i) n += G[i][w] * y[i];
            N(w, 0) = n;
        }
        return made(matrix_function({d.in.state, d.in.nudot}, arg::N, "N[NWHEEL], one per wheel", N, {}));
    }
    return lacked("the contacts do not support the platform: fewer than three, or all on one line");
}

Made make_constraint_forces(Derivation &d)
{
    const Mechanics &k = d.k;
    if (k.nc() == 0) return lacked("the model has no constraint rows");
    // nudot as rhs computes it, read by name from rhs's locals.
    Locals L;
    exvector f = straight_line(find_function(d.fs, "rhs").values, L), nudot;
    for (size_t i = 0; i < k.nnu(); ++i) nudot.push_back(L.define(f[k.nq() + i]));
    exvector r = body_residual(k, nudot);
    for (auto &e : r) e = L.define(e);
    exvector lambda = minimum_norm_lambda(k, r, L);
    matrix lam(k.nc(), 1);
    for (size_t i = 0; i < k.nc(); ++i) lam(i, 0) = lambda[i];
    FunctionSpec cf = matrix_function({d.in.state, d.in.tau}, arg::lambda, "lambda[NC], one per row of A", lam, {});
    cf.locals = L.needed_by(cf.values);
    return made(cf);
}

Made make_contact_forces(Derivation &d)
{
    const Mechanics &k = d.k;
    const FunctionSpec &cf = find_function(d.fs, "constraint_forces");
    // The force of the ground on wheel w: -lambda of each of its rows, since
    // a row is the contact point's velocity along a unit direction. The
    // multipliers come from a call of constraint_forces, not a second copy
    // of its solve.
    FunctionSpec::Call call{cf.name, "NC", {}};
    for (size_t i = 0; i < k.nc(); ++i) call.elements.push_back(symbol(cf.output + "[" + std::to_string(i) + "]"));
    matrix F(d.m.wheels.size(), 2);
    for (size_t i = 0; i < k.nc(); ++i)
        F(k.rows[i].wheel, k.rows[i].kind == ConstraintRow::Rolling ? 0 : 1) = -call.elements[i];
    FunctionSpec ff = matrix_function({d.in.state, d.in.tau}, arg::F, "F[2*NWHEEL] = [longitudinal, lateral] per wheel", F, {});
    ff.calls.push_back(call);
    return made(ff);
}
