// linear.cpp: Gauss-Jordan elimination with Markowitz pivoting. Wheel models
// are sparse (each rolling row owns one wheel-angle column), and choosing the
// pivot that creates least fill-in keeps the symbolic entries small.
#include "linear.h"
#include "row_choice.h"

#include <algorithm>
#include <cmath>

using namespace GiNaC;

namespace {

struct Pivot {
    size_t row, col;
};

// Entries that vanish on the circles become a literal 0. After this, and after
// every update (trig_reduce returns a literal 0 for a vanishing entry),
// is_zero() is an exact test and pivoting needs no further normal() calls.
void clear_zeros(Rows &a, const std::vector<Angle> &angles)
{
    for (auto &row : a)
        for (auto &e : row)
            if (!e.is_zero() && trig_is_zero(e, angles)) e = 0;
}

// Among rows not yet used, the nonzero entry with the smallest Markowitz cost
// (row count - 1)(column count - 1), numeric entries first. Returns false if
// every remaining entry vanishes.
bool choose_pivot(const Rows &a, const std::vector<bool> &row_used, const std::vector<bool> &col_used, Pivot &best)
{
    size_t n = a.size(), m = a.empty() ? 0 : a[0].size();
    std::vector<size_t> row_count(n, 0), col_count(m, 0);
    for (size_t i = 0; i < n; ++i) {
        if (row_used[i]) continue;
        for (size_t j = 0; j < m; ++j) {
            if (col_used[j] || a[i][j].is_zero()) continue;
            row_count[i]++;
            col_count[j]++;
        }
    }
    bool found = false;
    size_t best_cost = 0;
    bool best_numeric = false;
    for (size_t i = 0; i < n; ++i) {
        if (row_used[i]) continue;
        for (size_t j = 0; j < m; ++j) {
            if (col_used[j] || a[i][j].is_zero()) continue;
            size_t cost = (row_count[i] - 1) * (col_count[j] - 1);
            bool is_number = is_a<numeric>(a[i][j]);
            if (!found || (is_number && !best_numeric) || (is_number == best_numeric && cost < best_cost)) {
                found = true;
                best = {i, j};
                best_cost = cost;
                best_numeric = is_number;
            }
        }
    }
    return found;
}

// Eliminate column p.col from every other row, in the augmented rows a | r.
void eliminate(Rows &a, Rows &r, const Pivot &p, const std::vector<Angle> &angles)
{
    ex pivot = a[p.row][p.col];
    for (size_t i = 0; i < a.size(); ++i) {
        if (i == p.row || a[i][p.col].is_zero()) continue;
        ex f = a[i][p.col] / pivot;
        for (size_t j = 0; j < a[i].size(); ++j)
            if (!a[p.row][j].is_zero()) a[i][j] = trig_reduce(a[i][j] - f * a[p.row][j], angles);
        a[i][p.col] = 0;
        if (!r.empty())
            for (size_t j = 0; j < r[i].size(); ++j)
                if (!r[p.row][j].is_zero()) r[i][j] = trig_reduce(r[i][j] - f * r[p.row][j], angles);
    }
}

}  // namespace

namespace {

struct Elimination {
    struct Pivot {
        exvector row, combination;
        size_t col;
    };
    const Rows &a;
    const std::vector<Angle> &angles;
    std::vector<Pivot> pivots;
    std::vector<bool> dependent;

    // Row i reduced by the pivots so far, and the combination of rows it is.
    void reduce(size_t i, exvector &r, exvector &c) const
    {
        Rows one{a[i]};
        clear_zeros(one, angles);
        r = one[0];
        c.assign(a.size(), 0);
        c[i] = 1;
        for (const Pivot &p : pivots) {
            if (r[p.col].is_zero()) continue;
            ex f = r[p.col] / p.row[p.col];
            for (size_t j = 0; j < r.size(); ++j)
                if (!p.row[j].is_zero()) r[j] = trig_reduce(r[j] - f * p.row[j], angles);
            for (size_t j = 0; j < c.size(); ++j)
                if (!p.combination[j].is_zero()) c[j] = trig_reduce(c[j] - f * p.combination[j], angles);
        }
    }

    // The pivot column of a reduced row among the entries `usable` allows: a
    // numeric entry if there is one, the last column otherwise (wheel-angle
    // columns come last and are owned by one row each); r.size() if none.
    template <class Usable> static size_t pivot_column(const exvector &r, Usable usable)
    {
        size_t col = r.size();
        for (size_t j = r.size(); j-- > 0;) {
            if (r[j].is_zero() || !usable(r[j])) continue;
            if (col == r.size() || (is_a<numeric>(r[j]) && !is_a<numeric>(r[col]))) col = j;
        }
        return col;
    }

    void mark_dependent(const exvector &c)
    {
        for (size_t j = 0; j < c.size(); ++j)
            if (!c[j].is_zero()) dependent[j] = true;
    }
};

}  // namespace

RowStructure row_structure(const Rows &a, const std::vector<Angle> &angles, const RowPreference *prefer)
{
    Elimination el{a, angles, {}, std::vector<bool>(a.size(), false)};
    RowStructure out;
    std::vector<size_t> order, later;
    for (size_t i = 0; i < a.size(); ++i) order.push_back(i);
    if (prefer) order = prefer->order;
    auto any = [](const ex &) { return true; };
    // Row i reduced by the pivots so far: its pivot column, or r.size() for a
    // row that depends on them (marked so).
    auto reduced = [&](size_t i, exvector &r, exvector &c) {
        el.reduce(i, r, c);
        size_t col = el.pivot_column(r, any);
        if (col == r.size()) el.mark_dependent(c);
        return col;
    };
    for (size_t i : order) {
        exvector r, c;
        size_t col = reduced(i, r, c);
        if (col == r.size()) continue;
        if (prefer) {
            // Rounding of O(1) entries at the point stays far below this.
            double scale = 1;
            for (const ex &e : a[i]) scale = std::max(scale, std::fabs(value_at(e, prefer->point)));
            auto there = [&](const ex &e) { return std::fabs(value_at(e, prefer->point)) > 1e-9 * scale; };
            col = el.pivot_column(r, there);
            if (col == r.size()) {
                later.push_back(i);
                continue;
            }
        }
        el.pivots.push_back({r, c, col});
        out.kept.push_back(i);
    }
    for (size_t i : later) {
        exvector r, c;
        size_t col = reduced(i, r, c);
        if (col == r.size()) continue;
        el.pivots.push_back({r, c, col});
        out.kept.push_back(i);
    }
    std::sort(out.kept.begin(), out.kept.end());
    for (size_t i = 0; i < a.size(); ++i)
        if (el.dependent[i]) out.dependent.push_back(i);
    return out;
}

bool symbolic_solve(Rows K, Rows R, const std::vector<Angle> &angles, Rows &X)
{
    size_t n = K.size();
    std::vector<bool> row_used(n, false), col_used(n, false);
    std::vector<size_t> row_of_col(n);
    Pivot p;
    clear_zeros(K, angles);
    for (size_t step = 0; step < n; ++step) {
        if (!choose_pivot(K, row_used, col_used, p)) return false;
        eliminate(K, R, p, angles);
        row_used[p.row] = col_used[p.col] = true;
        row_of_col[p.col] = p.row;
    }
    X.assign(n, exvector(R.empty() ? 0 : R[0].size()));
    for (size_t j = 0; j < n; ++j) {
        size_t i = row_of_col[j];
        for (size_t k = 0; k < X[j].size(); ++k) X[j][k] = trig_reduce(R[i][k] / K[i][j], angles);
    }
    return true;
}
