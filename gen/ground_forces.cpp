// ground_forces.cpp: what the ground must transmit. The multipliers of
// M qdd + V = B tau - A^T lambda, each wheel's horizontal force in its own
// frame, and the vertical loads of a rigid platform on its contacts.
//
// Everything is solved in the body frame: A = A_b blockdiag(R, I) with R the
// rotation by theta, so A^T lambda = r is A_b^T lambda = blockdiag(R, I) r,
// whose coefficients hold no theta.
#include "firmware_api.h"
#include "linear.h"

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

Rows identity(size_t n)
{
    Rows I(n, exvector(n, 0));
    for (size_t i = 0; i < n; ++i) I[i][i] = 1;
    return I;
}

// The `rank` equations of A_K^T lambda = r_b to solve. Any independent set
// gives lambda where its determinant does not vanish, but most sets have one
// that vanishes at some steering angle, where lambda would lose all accuracy
// nearby. So each set's determinant is sampled at the parameter defaults and
// spread angles, and the set whose |det| varies least (ideally a constant,
// nonzero at every configuration) is taken; the first such set on a tie.
std::vector<size_t> best_equations(const Model &m, const Mechanics &k, const Rows &equations, size_t rank)
{
    size_t n = equations.size();
    std::vector<exmap> points;
    for (int t = 0; t < 8; ++t) {
        exmap at = m.defaults();
        for (size_t a = 0; a < k.angles.size(); ++a) {
            double angle = -3.0 + 0.77 * t + 1.3 * a;
            at[k.angles[a].s] = std::sin(angle);
            at[k.angles[a].c] = std::cos(angle);
        }
        points.push_back(at);
    }
    std::vector<size_t> best, pick(rank);
    double best_score = 0;
    std::vector<bool> chosen(n, false);
    std::fill(chosen.begin(), chosen.begin() + static_cast<long>(rank), true);
    std::sort(chosen.begin(), chosen.end(), std::greater<bool>());
    do {
        size_t r = 0;
        for (size_t e = 0; e < n; ++e)
            if (chosen[e]) pick[r++] = e;
        double lo = INFINITY, hi = 0;
        for (auto &at : points) {
            matrix G(rank, rank);
            for (size_t i = 0; i < rank; ++i)
                for (size_t j = 0; j < rank; ++j) G(i, j) = evalf(equations[pick[i]][j].subs(at));
            ex det = G.determinant();
            double v = is_a<numeric>(det) ? std::fabs(ex_to<numeric>(det).to_double()) : 0;
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        double score = hi > 0 ? lo / hi : 0;
        if (score > best_score * (1 + 1e-9)) {
            best_score = score;
            best = pick;
        }
    } while (std::prev_permutation(chosen.begin(), chosen.end()));
    return best;
}

// P with lambda = P r_b, the minimum-norm solution of A_b^T lambda = r_b for
// any r_b in the range of A_b^T. With K the rows of A kept by the rank
// analysis (full row rank) and D the others, A_D = C A_K. The minimum-norm
// lambda lies in the range of A_b, {[mu; C mu]}, so A_K^T (I + C^T C) mu =
// A_K^T lambda_K, where lambda_K solves A_K^T lambda_K = r_b: mu = (I + C^T C)^-1
// lambda_K, and by Woodbury (I + C^T C)^-1 = I - C^T (I + C C^T)^-1 C, whose
// inverse is only |D| x |D|. A_K^T lambda_K = r_b is solved on `rank` of its
// equations (best_equations); the others hold for any consistent r_b.
bool minimum_norm_map(const Model &m, const Mechanics &k, matrix &P)
{
    Rows a = body_rows(k);
    const std::vector<size_t> &K = k.independent_rows;
    size_t rank = K.size(), nq = k.nq();
    std::vector<size_t> D;
    for (size_t i = 0; i < k.nc(); ++i)
        if (std::find(K.begin(), K.end(), i) == K.end()) D.push_back(i);

    Rows equations(nq, exvector(rank));  // A_K^T
    for (size_t e = 0; e < nq; ++e)
        for (size_t j = 0; j < rank; ++j) equations[e][j] = a[K[j]][e];
    std::vector<size_t> J = best_equations(m, k, equations, rank);
    if (J.size() != rank) return false;
    Rows G, Ginv;
    for (size_t e : J) G.push_back(equations[e]);
    if (!symbolic_solve(G, identity(rank), k.angles, Ginv)) return false;

    matrix W(rank, nq);  // lambda_K = W r_b
    for (size_t i = 0; i < rank; ++i)
        for (size_t e = 0; e < rank; ++e) W(i, J[e]) = Ginv[i][e];
    matrix C(D.size(), rank);  // C^T = G^-1 a_D[J]
    for (size_t d = 0; d < D.size(); ++d)
        for (size_t i = 0; i < rank; ++i) {
            ex c = 0;
            for (size_t e = 0; e < rank; ++e) c += Ginv[i][e] * a[D[d]][J[e]];
            C(d, i) = trig_reduce(c, k.angles);
        }
    matrix mu_map = W;  // mu = mu_map r_b
    if (!D.empty()) {
        size_t nd = D.size();
        Rows small(nd, exvector(nd)), rhs(nd, exvector(rank)), Y;
        for (size_t i = 0; i < nd; ++i) {
            for (size_t j = 0; j < nd; ++j) {
                ex s = i == j ? 1 : 0;
                for (size_t l = 0; l < rank; ++l) s += C(i, l) * C(j, l);
                small[i][j] = trig_reduce(s, k.angles);
            }
            for (size_t l = 0; l < rank; ++l) rhs[i][l] = C(i, l);
        }
        if (!symbolic_solve(small, rhs, k.angles, Y)) return false;
        matrix Minv(rank, rank);
        for (size_t i = 0; i < rank; ++i)
            for (size_t j = 0; j < rank; ++j) {
                ex s = i == j ? 1 : 0;
                for (size_t d = 0; d < nd; ++d) s -= C(d, i) * Y[d][j];
                Minv(i, j) = trig_reduce(s, k.angles);
            }
        mu_map = Minv.mul(W);
    }
    P = matrix(k.nc(), nq);
    for (size_t i = 0; i < rank; ++i)
        for (size_t e = 0; e < nq; ++e) P(K[i], e) = trig_reduce(mu_map(i, e), k.angles);
    for (size_t d = 0; d < D.size(); ++d)
        for (size_t e = 0; e < nq; ++e) {
            ex s = 0;
            for (size_t i = 0; i < rank; ++i) s += C(d, i) * mu_map(i, e);
            P(D[d], e) = trig_reduce(s, k.angles);
        }
    return true;
}

// r_b = blockdiag(R, I) (B tau - M qdd - V) at qdot = S nu, qdd from rhs.
exvector body_residual(const Mechanics &k)
{
    matrix qdd = generalised_acceleration(k, k.nudot);
    exmap on_nu;
    for (size_t i = 0; i < k.nq(); ++i) {
        ex v = 0;
        for (size_t j = 0; j < k.nnu(); ++j) v += k.S(i, j) * k.nu[j];
        on_nu[k.qdot[i]] = v;
    }
    matrix V = ex_to<matrix>(k.V.subs(on_nu));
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

}  // namespace

void ground_force_functions(const Model &m, const Mechanics &k, const ApiInputs &in, std::vector<FunctionSpec> &fs,
                            std::vector<OmittedFunction> &omitted)
{
    size_t nw = m.wheels.size();
    matrix P;
    if (minimum_norm_map(m, k, P)) {
        exvector r = body_residual(k);
        matrix lambda(k.nc(), 1);
        for (size_t i = 0; i < k.nc(); ++i) {
            ex l = 0;
            for (size_t e = 0; e < k.nq(); ++e)
                if (!P(i, e).is_zero()) l += P(i, e) * r[e];
            lambda(i, 0) = l;
        }
        fs.push_back(matrix_function(
            "constraint_forces",
            "Lagrange multipliers lambda of M qdd + V = B tau - A^T lambda (paper eq. 2), with qdd = Sdot nu + S nudot "
            "and nudot from rhs at this state and input. Where A has dependent rows lambda is not unique: this is the "
            "minimum-norm lambda, which shares a load that only dependent rows carry equally between them (two fixed "
            "wheels on one axle split their lateral load); only the sum over such rows is physical.",
            {in.state, in.tau}, "lambda", "lambda[NC], one per row of A", lambda, {}));

        // The force of the ground on wheel w: -lambda of each of its rows, since
        // a row is the contact point's velocity along a unit direction.
        matrix F(nw, 2);
        for (size_t i = 0; i < k.nc(); ++i)
            F(k.rows[i].wheel, k.rows[i].kind == ConstraintRow::Rolling ? 0 : 1) = -lambda(i, 0);
        fs.push_back(matrix_function(
            "contact_forces",
            "Horizontal force of the ground on each wheel at its contact point, in N, in the wheel's own frame: "
            "F[2w] along the rolling direction (-sin(alpha+beta), cos(alpha+beta)) of the body frame, F[2w+1] across "
            "it, along (cos(alpha+beta), sin(alpha+beta)); F = -lambda of the wheel's rolling and no-slip rows. "
            "A Swedish wheel has only its rolling row, along (-sin(alpha+beta+gamma), cos(alpha+beta+gamma)): F[2w] is "
            "along that direction, the only one its free rollers transmit, and F[2w+1] is 0. The same minimum-norm choice as "
            "constraint_forces.",
            {in.state, in.tau}, "F", "F[2*NWHEEL] = [longitudinal, lateral] per wheel", F, {}));
    } else {
        omitted.push_back({"constraint_forces", "no square, invertible subsystem of A^T lambda = r was found"});
    }

    // Normal loads: sum N = m g and, about the ground point below the mass
    // centre G at height h, sum N_i (p_i - p_G) = -h m a_G (D'Alembert; the
    // horizontal ground forces act at height 0; no roll or pitch motion).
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
    ex ax = trig_reduce(th.c * acc[0] + th.s * acc[1], k.angles);
    ex ay = trig_reduce(-th.s * acc[0] + th.c * acc[1], k.angles);
    ex weight = mass * m.gravity, h = m.com_height;
    exvector b = {weight, weight * gx - h * mass * ax, weight * gy - h * mass * ay};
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
        fs.push_back(matrix_function(
            "normal_loads",
            "Vertical load of the ground on each wheel, in N: the static weight of the whole robot (gravity from "
            "[platform] gravity, default 9.80665 m/s^2) plus the load transfer of its mass centre's acceleration at "
            "the height [platform] com_height (default 0). A rigid platform without roll or pitch; three contacts "
            "are statically determinate, more share the load as equal vertical springs would (the minimum-norm "
            "loads). The loads may come out negative: a wheel would lift.",
            {in.state, in.nudot}, "N", "N[NWHEEL], one per wheel", N, {}));
    } else {
        omitted.push_back({"normal_loads", "the contacts do not support the platform: fewer than three, or all on one line"});
    }
}
