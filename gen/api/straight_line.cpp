// straight_line.cpp: CSE temporaries as locals, forward-mode derivatives on
// them, and an LDL^T solve written as locals.
#include "straight_line.h"
#include "names.h"
#include "trig.h"

#include <algorithm>
#include <set>
#include <stdexcept>

using namespace GiNaC;

ex Locals::define(const ex &e)
{
    if (is_a<numeric>(e) || is_a<symbol>(e)) return e;
    symbol s(temporary_name(Temporary::Local, defs_.size()));
    index_[s.get_name()] = defs_.size();
    defs_.push_back({s.get_name(), e});
    syms_.push_back(s);
    return s;
}

size_t Locals::index_of(const ex &e) const
{
    if (!is_a<symbol>(e)) return npos;
    auto it = index_.find(ex_to<symbol>(e).get_name());
    return it == index_.end() || !e.is_equal(syms_[it->second]) ? npos : it->second;
}

namespace {

void locals_in(const ex &e, const Locals &locals, size_t first, std::set<size_t> &found);

}  // namespace

std::vector<Assignment> Locals::needed_by(const std::vector<Assignment> &values) const
{
    std::set<size_t> need;
    for (auto &v : values) locals_in(v.value, *this, 0, need);
    for (size_t i = defs_.size(); i-- > 0;)
        if (need.count(i)) locals_in(defs_[i].value, *this, 0, need);
    std::vector<Assignment> out;
    for (size_t i : need) out.push_back(defs_[i]);
    return out;
}

namespace {

void collect(const ex &e, std::map<std::string, ex> &symbols)
{
    if (is_a<symbol>(e)) symbols.emplace(ex_to<symbol>(e).get_name(), e);
    for (size_t i = 0; i < e.nops(); ++i) collect(e.op(i), symbols);
}

struct Rebuild {
    const Block &block;
    const std::map<std::string, ex> &symbols;
    std::map<const Node *, ex> done;  // named nodes already defined as locals

    ex node(const Node *n)
    {
        auto hit = done.find(n);
        if (hit != done.end()) return hit->second;
        switch (n->kind) {
        case Node::Num: return n->num;
        case Node::Sym: return symbols.at(n->name);
        case Node::Add: {
            ex s = 0;
            for (size_t i = 0; i < n->kids.size(); ++i) s += n->coeffs[i] * node(n->kids[i]);
            return s;
        }
        case Node::Mul: {
            ex p = 1;
            for (const Node *k : n->kids) p *= node(k);
            return p;
        }
        case Node::Pow: return pow(node(n->kids[0]), n->num);
        case Node::Call: {
            exvector args;
            for (const Node *k : n->kids) args.push_back(node(k));
            return function(function::find_function(n->name, static_cast<unsigned>(args.size())), args);
        }
        }
        throw std::logic_error("straight_line: unknown node kind");
    }
};

}  // namespace

exvector straight_line(const std::vector<Assignment> &values, Locals &locals)
{
    Block block;
    eliminate_common(values, block);
    std::map<std::string, ex> symbols;
    for (auto &v : values) collect(v.value, symbols);
    Rebuild r{block, symbols, {}};
    for (auto &[name, n] : block.temps) r.done[n] = locals.define(r.node(n));
    exvector out;
    for (auto &[target, v] : block.outputs) out.push_back(v.node ? v.coeff * r.node(v.node) : ex(v.coeff));
    return out;
}

namespace {

// The locals (from `first` on) that e reads directly.
void locals_in(const ex &e, const Locals &locals, size_t first, std::set<size_t> &found)
{
    size_t i = locals.index_of(e);
    if (i != Locals::npos) {
        if (i >= first) found.insert(i);
        return;
    }
    for (size_t k = 0; k < e.nops(); ++k) locals_in(e.op(k), locals, first, found);
}

}  // namespace

matrix forward_derivatives(const exvector &outputs, size_t first_local, size_t nvar,
                           const std::function<ex(const ex &, size_t)> &direct, Locals &locals)
{
    size_t end = locals.all().size();
    std::map<size_t, exvector> D;  // local -> its derivative by each variable
    auto derivative = [&](const ex &e) {
        std::set<size_t> reads;
        locals_in(e, locals, first_local, reads);
        // d e / d local once per local that varies, not once per variable:
        // a local can be a sum of thousands of terms.
        std::vector<size_t> varying;
        Symbols xs;
        for (size_t m : reads)
            if (std::any_of(D[m].begin(), D[m].end(), [](const ex &x) { return !x.is_zero(); })) {
                varying.push_back(m);
                xs.insert(locals.symbol_of(m));
            }
        Gradient g = derivatives(e, xs);
        std::vector<std::pair<ex, const exvector *>> chain;
        for (size_t m : varying) {
            auto it = g.find(locals.symbol_of(m));
            chain.emplace_back(it == g.end() ? ex(0) : it->second, &D[m]);
        }
        exvector d(nvar);
        for (size_t j = 0; j < nvar; ++j) {
            ex s = direct(e, j);
            for (auto &[de, dm] : chain)
                if (!(*dm)[j].is_zero()) s += de * (*dm)[j];
            d[j] = s;
        }
        return d;
    };
    for (size_t k = first_local; k < end; ++k) {
        exvector d = derivative(locals.all()[k].value);
        for (auto &x : d) x = locals.define(x);
        D[k] = d;
    }
    matrix J(outputs.size(), nvar);
    for (size_t i = 0; i < outputs.size(); ++i) {
        exvector d = derivative(outputs[i]);
        for (size_t j = 0; j < nvar; ++j) J(i, j) = d[j];
    }
    return J;
}

Ldl ldl_factor(const Rows &G, Locals &locals)
{
    size_t n = G.size();
    Ldl f{Rows(n, exvector(n, 0)), exvector(n)};
    exvector d(n);
    for (size_t j = 0; j < n; ++j) {
        ex s = G[j][j];
        for (size_t k = 0; k < j; ++k) s -= f.L[j][k] * f.L[j][k] * d[k];
        d[j] = locals.define(s);
        f.inv_d[j] = locals.define(1 / d[j]);
        for (size_t i = j + 1; i < n; ++i) {
            ex t = G[i][j];
            for (size_t k = 0; k < j; ++k) t -= f.L[i][k] * f.L[j][k] * d[k];
            f.L[i][j] = locals.define(t * f.inv_d[j]);
        }
    }
    return f;
}

Rows ldl_solve(const Ldl &f, const Rows &R, Locals &locals)
{
    size_t n = f.L.size(), m = n ? R[0].size() : 0;
    Rows X(n, exvector(m));
    for (size_t c = 0; c < m; ++c) {
        exvector z(n);
        for (size_t i = 0; i < n; ++i) {
            ex s = R[i][c];
            for (size_t k = 0; k < i; ++k) s -= f.L[i][k] * z[k];
            z[i] = locals.define(s);
        }
        for (size_t i = n; i-- > 0;) {
            ex s = z[i] * f.inv_d[i];
            for (size_t k = i + 1; k < n; ++k) s -= f.L[k][i] * X[k][c];
            X[i][c] = locals.define(s);
        }
    }
    return X;
}
