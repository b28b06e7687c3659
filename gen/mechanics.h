// mechanics.h: the symbolic stage. From a Model alone it builds q, the
// constraint matrix A (Campion's rows, the paper's signs and row order), its
// rank and dependent rows, the null space S, the Lagrangian quantities M, V, B
// and the reduced equations H, h, E of the state-space form (eq. 3).
#ifndef GEN_MECHANICS_H
#define GEN_MECHANICS_H

#include "model.h"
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

struct Mechanics {
    // q = [x, y, theta, beta of each castor, phi of each wheel]
    std::vector<GiNaC::symbol> q, qdot;
    std::vector<std::string> q_names;
    std::vector<Angle> angles;          // theta first, then each castor's beta
    std::vector<GiNaC::symbol> nu, tau;  // independent velocities, inputs
    std::vector<size_t> driven_q, castor_q;

    GiNaC::matrix A;  // nc x nq, in q (theta through s_theta, c_theta)
    std::vector<ConstraintRow> rows;  // nc: what each row of A constrains
    GiNaC::matrix S;  // nq x nnu
    GiNaC::matrix N;  // nnu x nq: N qdot = nu
    GiNaC::matrix M;  // nq x nq
    GiNaC::matrix V;  // nq x 1, in q and qdot
    GiNaC::matrix B;  // nq x ntau
    GiNaC::matrix H;  // nnu x nnu, S^T M S
    GiNaC::matrix h;  // nnu x 1, S^T (M Sdot nu + V), in q and nu
    GiNaC::matrix E;  // nnu x ntau, S^T B
    GiNaC::exvector nudot;   // H^-1 (E tau - h)
    GiNaC::ex energy;        // 1/2 nu^T H nu
    // Steering angle of each castor trailing behind its axis, in the
    // parameters and the body twist below; the symbols print as the glue's
    // argument entries.
    GiNaC::exvector castor_trail;
    GiNaC::symbol twist[3] = {GiNaC::symbol("twist[0]"), GiNaC::symbol("twist[1]"), GiNaC::symbol("twist[2]")};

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
// velocities that are too many, too few or do not span the mobility.
Mechanics derive(const Model &m);

#endif
