// report_form.cpp: angle sums, collection and factoring for the report.
#include "report_form.h"

#include "error.h"
#include "horner.h"

#include <set>

using namespace GiNaC;

namespace {

// Sizes are lengths as printed: GiNaC's trees of equal expressions differ
// from run to run, the canonical printer's text does not.
// Entries longer than this are printed expanded only: shaping them costs
// seconds and the result is no easier to read.
const size_t max_shaped = 40000;
// Coefficients longer than this are left expanded: factoring them costs
// seconds (its gcds grow with the number of terms).
const size_t max_factored = 3000;
// Entries this short read well expanded.
const size_t min_factored = 40;

bool root_of_angles(const ex &e, const std::vector<Angle> &angles)
{
    if (is_a<power>(e) && !(is_a<numeric>(e.op(1)) && ex_to<numeric>(e.op(1)).is_integer()))
        for (const Angle &a : angles)
            if (e.op(0).has(a.s) || (!a.is_radical() && e.op(0).has(a.c))) return true;
    for (const ex &o : e)
        if (root_of_angles(o, angles)) return true;
    return false;
}

}  // namespace

size_t ReportForm::size(const ex &e) const
{
    return tex_.print(e).size();
}

// factor() returns its factors in a form, and with signs, that follow GiNaC's
// run-dependent internal order: each factor is expanded, and signed so that
// its first term as printed is positive, which makes the report the same in
// every run.
ex ReportForm::canonical_factors(const ex &f) const
{
    ex sign = 1, out = 1;
    for (const ex &x : is_a<mul>(f) ? f : ex(lst{f})) {
        if (is_a<numeric>(x)) {
            sign *= x;
            continue;
        }
        const bool pw = is_a<power>(x);
        ex base = expand(pw ? x.op(0) : x), expo = pw ? x.op(1) : ex(1);
        if (tex_.print(base)[0] == '-') {
            base = -base;
            sign *= pow(-1, expo);
        }
        out *= pow(base, expo);
    }
    return sign * out;
}

ReportForm::ReportForm(const Mechanics &k, LatexPrinter &tex) : angles_(k.angles), tex_(tex)
{
    for (size_t i = 0; i < k.angles.size(); ++i) {
        trig_id_[k.angles[i].s] = 2 * i;
        if (!k.angles[i].is_radical()) trig_id_[k.angles[i].c] = 2 * i + 1;
    }
    for (size_t i = 0; i < k.angles.size(); ++i) {
        for (size_t j = i + 1; j < k.angles.size(); ++j) {
            const Angle &a = k.angles[i], &b = k.angles[j];
            if (a.is_radical() || b.is_radical()) continue;
            const std::string na = k.q_names[a.index], nb = k.q_names[b.index];
            auto texa = tex.names.at(k.q[a.index].get_name()), texb = tex.names.at(k.q[b.index].get_name());
            auto add = [&](const char *f, const char *op, const ex &expansion, const ex &from, const ex &rest) {
                symbol s(std::string(f) + "(" + na + op + nb + ")");
                tex.names[s.get_name()] = std::string("{\\") + f + "(" + texa + " " + op + " " + texb + ")}";
                sums_.push_back({s, expansion, from, s + rest, i, j});
                back_[s] = expansion;
            };
            first_sum_[{i, j}] = sums_.size();
            add("cos", "+", a.c * b.c - a.s * b.s, a.c * b.c, a.s * b.s);
            add("cos", "-", a.c * b.c + a.s * b.s, a.c * b.c, -a.s * b.s);
            add("sin", "+", a.s * b.c + a.c * b.s, a.s * b.c, -a.c * b.s);
            add("sin", "-", a.s * b.c - a.c * b.s, a.s * b.c, a.c * b.s);
        }
    }
}

// The sums from index `from` on that can rewrite e, in order: both angles'
// sines occur in e, and some product in e holds the two factors the sum
// replaces (c_a c_b, or s_a c_b); any other rewrite leaves e as it is. Only
// the pairs of angles that e's products hold are visited, not all pairs.
std::vector<size_t> ReportForm::candidates(const ex &e, size_t from) const
{
    std::vector<bool> sine(angles_.size(), false);
    std::set<std::pair<size_t, size_t>> together;  // trig ids that share a product
    std::vector<size_t> ids;
    for (const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (is_a<symbol>(*it)) {
            auto hit = trig_id_.find(*it);
            if (hit != trig_id_.end() && hit->second % 2 == 0) sine[hit->second / 2] = true;
        } else if (is_a<mul>(*it)) {
            ids.clear();
            for (const ex &f : *it) {
                auto hit = trig_id_.find(is_a<power>(f) ? f.op(0) : f);
                if (hit != trig_id_.end()) ids.push_back(hit->second);
            }
            for (size_t x : ids)
                for (size_t y : ids)
                    if (x / 2 < y / 2) together.insert({x, y});
        }
    }
    std::set<size_t> out;
    for (auto &[x, y] : together) {
        size_t a = x / 2, b = y / 2;
        if (!sine[a] || !sine[b] || y % 2 == 0) continue;  // every sum replaces the cosine of its second angle
        auto first = first_sum_.find({a, b});
        if (first == first_sum_.end()) continue;
        size_t n = first->second + (x % 2 ? 0 : 2);  // c_a c_b: the two cosines of sums; s_a c_b: the two sines
        if (n >= from) out.insert(n);
        if (n + 1 >= from) out.insert(n + 1);
    }
    return std::vector<size_t>(out.begin(), out.end());
}

// Greedy: any rewrite that shortens the expanded entry is kept, until none does.
ex ReportForm::contract(ex e) const
{
    size_t len = size(e);
    for (bool shrunk = true; shrunk;) {
        shrunk = false;
        std::vector<size_t> todo = candidates(e, 0);
        for (size_t c = 0; c < todo.size(); ++c) {
            const Sum &s = sums_[todo[c]];
            ex t = expand(e.subs(s.from == s.to, subs_options::algebraic));
            size_t tlen = size(t);
            if (tlen < len) {
                e = t;
                len = tlen;
                shrunk = true;
                // The rewrite may bring sines in or take them out.
                std::vector<size_t> rest = candidates(e, todo[c] + 1);
                todo.resize(c + 1);
                todo.insert(todo.end(), rest.begin(), rest.end());
            }
        }
    }
    return e;
}

ex ReportForm::shape(const ex &entry, const lst &rates) const
{
    ex e = trig_expand(entry, angles_);
    // A root of the angles' functions kept as written (atan of a quotient):
    // normal() and factor() rewrite inside it, past what the proof can undo.
    if (size(e) > max_shaped || root_of_angles(e, angles_)) return e;
    e = contract(e);
    bool rooted = false;  // regularized friction: no polynomial in that rate
    for (const ex &r : rates) rooted = rooted || under_root(e, ex_to<symbol>(r));
    if (size(e) >= min_factored && !rooted) {
        // Collected by the monomials of the rates, each coefficient factored
        // where that makes it smaller (numerator and denominator apart:
        // factor takes polynomials).
        ex c = rates.nops() ? collect(e, rates, true) : e, out = 0;
        for (const ex &term : rates.nops() && is_a<add>(c) ? c : ex(lst{c})) {
            ex coeff = term, mono = 1;
            for (const ex &r : rates) {
                int d = coeff.degree(r);
                if (d > 0) {
                    mono *= pow(r, d);
                    coeff = coeff.coeff(r, d);
                }
            }
            coeff = expand(coeff);  // collect's grouping follows the internal order too
            if (size(coeff) <= max_factored) {
                ex nd = normal(coeff).numer_denom();
                ex f = canonical_factors(factor(nd.op(0))) / canonical_factors(factor(nd.op(1)));
                if (size(f) < size(coeff)) coeff = f;
            }
            out += coeff * mono;
        }
        e = out;
    }
    // Proof that the shape is the entry: the sums expanded back, the
    // difference vanishes on the circles.
    if (!trig_is_zero(e.subs(back_, subs_options::no_pattern) - entry, angles_))
        throw gen_error("report", "internal: a shaped report entry differs from the derived one");
    return e;
}

matrix ReportForm::shape(const matrix &m, const std::vector<symbol> &rates) const
{
    lst r;
    for (const symbol &s : rates) r.append(s);
    // Shaping is a function of the entry: equal entries (M and H are
    // symmetric) are shaped, factored and proven once.
    std::map<ex, ex, ex_is_less> done;
    matrix out(m.rows(), m.cols());
    for (unsigned i = 0; i < m.rows(); ++i)
        for (unsigned j = 0; j < m.cols(); ++j) {
            auto hit = done.find(m(i, j));
            out(i, j) = hit != done.end() ? hit->second : done[m(i, j)] = shape(m(i, j), r);
        }
    return out;
}
