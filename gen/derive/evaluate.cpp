// evaluate.cpp: substitution of exact inputs, then evalf at the asked precision.
#include "evaluate.h"

#include <algorithm>
#include <stdexcept>

using namespace GiNaC;

namespace {

exvector terms_of(const ex &e)
{
    ex x = e.expand();
    exvector t;
    if (is_a<add>(x))
        for (size_t i = 0; i < x.nops(); ++i) t.push_back(x.op(i));
    else
        t.push_back(x);
    return t;
}

// Every key of the substitution is a symbol: no_pattern looks each node up in
// the map instead of matching it against every key.
numeric value(const ex &e, const exmap &at) { return ex_to<numeric>(evalf(e.subs(at, subs_options::no_pattern))); }

// Restores Digits however the evaluation ends.
struct Precision {
    long saved = Digits;
    explicit Precision(int digits) { Digits = digits; }
    ~Precision() { Digits = saved; }
};

}  // namespace

Reference::Reference(const Model &m, const Mechanics &k) : m_(m), k_(k)
{
    for (size_t i = 0; i < k.nq(); ++i) {
        ex qdot = 0;
        for (size_t j = 0; j < k.nnu(); ++j) qdot += k.S(i, j) * k.nu[j];
        rhs_.push_back(qdot);
    }
    for (auto &e : k.nudot) rhs_.push_back(e);
    for (unsigned i = 0; i < k.H.rows(); ++i)
        for (unsigned j = 0; j < k.H.cols(); ++j) H_terms_.push_back(terms_of(k.H(i, j)));
    for (unsigned i = 0; i < k.h.rows(); ++i) h_terms_.push_back(terms_of(k.h(i, 0)));
}

exmap Reference::inputs(const EvalPoint &x) const
{
    const Mechanics &k = k_;
    if (x.q.size() != k.nq() || x.nu.size() != k.nnu() || x.tau.size() != k.ntau() || x.params.size() != m_.params.size())
        throw std::runtime_error("reference: input sizes do not match the model");
    // Each input as a float of the working precision, exact for a double's
    // value: exact rationals would be multiplied out, with a gcd per step.
    exmap at;
    for (size_t i = 0; i < k.nq(); ++i) at[k.q[i]] = evalf(x.q[i]);
    for (const Angle &a : k.angles) {
        if (a.is_radical()) continue;
        at[a.s] = evalf(sin(ex(x.q[a.index])));
        at[a.c] = evalf(cos(ex(x.q[a.index])));
    }
    for (size_t i = 0; i < m_.params.size(); ++i) at[m_.params[i].sym] = evalf(x.params[i]);
    for (const Angle &a : k.angles)
        if (a.is_radical()) at[a.s] = evalf(sqrt(a.square.subs(at, subs_options::no_pattern)));
    for (size_t i = 0; i < k.nnu(); ++i) at[k.nu[i]] = evalf(x.nu[i]);
    for (size_t i = 0; i < k.ntau(); ++i) at[k.tau[i]] = evalf(x.tau[i]);
    return at;
}

std::vector<numeric> Reference::rhs_at(const exmap &at) const
{
    std::vector<numeric> r;
    for (const ex &e : rhs_) r.push_back(value(e, at));
    return r;
}

std::vector<numeric> Reference::rhs(const EvalPoint &x, int digits) const
{
    Precision p(digits);
    return rhs_at(inputs(x));
}

EvalResult Reference::evaluate(const EvalPoint &x, int digits) const
{
    Precision p(digits);
    exmap at = inputs(x);
    EvalResult r;
    r.rhs = rhs_at(at);
    // An entry's value is the sum of its terms' values.
    auto entry = [&](const exvector &terms, std::vector<numeric> &out, double &sum_bound) {
        numeric v = 0, sum = 0;
        for (const ex &t : terms) {
            numeric tv = value(t, at);
            v += tv;
            sum += abs(tv);
        }
        out.push_back(v);
        sum_bound = std::max(sum_bound, sum.to_double());
    };
    for (const exvector &t : H_terms_) entry(t, r.H, r.H_terms);
    for (const exvector &t : h_terms_) entry(t, r.h, r.h_terms);
    return r;
}
