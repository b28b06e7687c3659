// mechanics.h: the symbolic stage. From a Model alone it builds q, the
// constraint matrix A (Campion's rows, the paper's signs and row order), its
// rank and dependent rows, the null space S, the Lagrangian quantities M, V, B
// and the reduced equations H, h, E of the state-space form (eq. 3).
#ifndef GEN_MECHANICS_H
#define GEN_MECHANICS_H

#include "angle_trig.h"
#include "model.h"
#include "names.h"
#include "trig.h"

#include <ginac/ginac.h>
#include <string>
#include <vector>

// What one row of A constrains: the wheel (index into Model::wheels) and
// whether the row forbids motion along the wheel's rolling direction (and
// carries its spin) or across it.
struct ConstraintRow {
    size_t wheel;
    enum Kind { Rolling, NoSlip } kind;
};

// One velocity of nu = [eta; zeta]: a row on the body twist (eta), or the rate
// of a steering coordinate (zeta).
struct VelocityRow {
    std::string name, unit, doc;
    GiNaC::ex body[3];  // eta rows: on (v_x, v_y, omega), on the angle symbols
};

struct Mechanics {
    // q = [x, y, theta, beta of each castor, each steering coordinate sigma, phi of each wheel]
    std::vector<GiNaC::symbol> q, qdot;
    std::vector<std::string> q_names;
    std::vector<Angle> angles;          // theta, each castor's beta, each sigma
    std::vector<SteerSymbol> steer;     // each sigma with its (s, c)
    std::vector<GiNaC::symbol> nu, tau;  // nu = [eta; zeta], zeta_i = sigma_i dot; inputs
    std::vector<VelocityRow> velocities; // the eta rows, given or chosen
    bool velocities_chosen = false;      // the model file gave none: a basis chosen here
    std::vector<size_t> driven_q;        // per input, the coordinate it acts on
    std::vector<size_t> castor_q, steer_q;
    std::vector<std::string> tau_meaning;

    size_t delta_m = 0, delta_s = 0;     // Campion's degrees of mobility and steerability
    std::vector<GiNaC::ex> singular_where;  // factors whose zeros make S singular
    GiNaC::matrix twist_map;             // 3 x nnu: (v_x, v_y, omega) = twist_map nu
    GiNaC::exvector steering_angles;     // beta of each steerable wheel, in sigma
    std::vector<std::string> steerable_names;

    GiNaC::matrix A;  // nc x nq, in q (theta through s_theta, c_theta)
    std::vector<ConstraintRow> rows;  // nc: what each row of A constrains
    GiNaC::matrix S;  // nq x nnu
    GiNaC::matrix N;  // nnu x nq: N qdot = nu
    GiNaC::matrix M;  // nq x nq
    GiNaC::matrix V;  // nq x 1, in q and qdot
    GiNaC::matrix B;  // nq x ntau
    GiNaC::matrix D;  // nq x 1, in qdot: joint friction and motor back-EMF (drivetrain.h), zero without
    GiNaC::matrix H;  // nnu x nnu, S^T M S
    GiNaC::matrix h;  // nnu x 1, S^T (M Sdot nu + V + D), in q and nu
    GiNaC::matrix E;  // nnu x ntau, S^T B
    GiNaC::exvector nudot;   // H^-1 (E tau - h)

    size_t rank = 0, mobility = 0;
    std::vector<size_t> dependent_rows;   // 0-based rows that lie in the span of the others
    std::vector<size_t> independent_rows; // the rows kept to derive S

    size_t nq() const { return q.size(); }
    size_t nnu() const { return nu.size(); }
    size_t ntau() const { return tau.size(); }
    size_t nc() const { return A.rows(); }
};

// The column vector of the given symbols.
inline GiNaC::matrix column(const std::vector<GiNaC::symbol> &s)
{
    GiNaC::matrix c(s.size(), 1);
    for (size_t i = 0; i < s.size(); ++i) c(i, 0) = s[i];
    return c;
}

// Throws gen_error (at the model file) if the model is degenerate: mobility 0,
// fixed wheels off one axle, steering coordinates more than the degree of
// steerability, velocities that are too many, too few or do not span the
// mobility. H, h and nudot are unshaped: printing shapes them.
Mechanics derive(const Model &m);

// nudot = adj(H) (E tau - h) / det H, unexpanded so that the printer's CSE
// evaluates every entry of H and h once. The mobility is at most 5
// (three platform velocities and two steering rates), so cofactors are cheap.
GiNaC::exvector reduced_accelerations(const GiNaC::matrix &H, const GiNaC::matrix &h, const GiNaC::matrix &E,
                                      const std::vector<GiNaC::symbol> &tau);

#endif
