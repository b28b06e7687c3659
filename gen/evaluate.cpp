// evaluate.cpp: substitution of exact inputs, then evalf at the asked precision.
#include "evaluate.h"

#include <algorithm>
#include <stdexcept>

using namespace GiNaC;

EvalResult evaluate_reference(const Model &m, const Mechanics &k, const EvalPoint &x, int digits)
{
    if (x.q.size() != k.nq() || x.nu.size() != k.nnu() || x.tau.size() != k.ntau() || x.params.size() != m.params.size())
        throw std::runtime_error("evaluate_reference: input sizes do not match the model");
    long saved = Digits;
    Digits = digits;
    exmap at;
    for (size_t i = 0; i < k.nq(); ++i) at[k.q[i]] = x.q[i];
    for (const Angle &a : k.angles) {
        if (a.is_radical()) continue;
        at[a.s] = evalf(sin(ex(x.q[a.index])));
        at[a.c] = evalf(cos(ex(x.q[a.index])));
    }
    for (size_t i = 0; i < m.params.size(); ++i) at[m.params[i].sym] = x.params[i];
    for (const Angle &a : k.angles)
        if (a.is_radical()) at[a.s] = evalf(sqrt(a.square.subs(at)));
    for (size_t i = 0; i < k.nnu(); ++i) at[k.nu[i]] = x.nu[i];
    for (size_t i = 0; i < k.ntau(); ++i) at[k.tau[i]] = x.tau[i];
    for (size_t i = 0; i < m.params.size(); ++i) at[m.params[i].sym] = x.params[i];
    auto value = [&](const ex &e) { return ex_to<numeric>(evalf(e.subs(at))); };

    EvalResult r;
    for (size_t i = 0; i < k.nq(); ++i) {
        ex qdot = 0;
        for (size_t j = 0; j < k.nnu(); ++j) qdot += k.S(i, j) * k.nu[j];
        r.rhs.push_back(value(qdot));
    }
    for (auto &e : k.nudot) r.rhs.push_back(value(e));
    auto terms = [&](const ex &e) {
        ex x = e.expand();
        numeric sum = 0;
        if (is_a<add>(x))
            for (size_t i = 0; i < x.nops(); ++i) sum += abs(value(x.op(i)));
        else
            sum = abs(value(x));
        return sum.to_double();
    };
    for (unsigned i = 0; i < k.H.rows(); ++i)
        for (unsigned j = 0; j < k.H.cols(); ++j) {
            r.H.push_back(value(k.H(i, j)));
            r.H_terms = std::max(r.H_terms, terms(k.H(i, j)));
        }
    for (unsigned i = 0; i < k.h.rows(); ++i) {
        r.h.push_back(value(k.h(i, 0)));
        r.h_terms = std::max(r.h_terms, terms(k.h(i, 0)));
    }
    Digits = saved;
    return r;
}
