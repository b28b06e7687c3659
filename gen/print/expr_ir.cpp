// expr_ir.cpp: GiNaC expression -> canonical nodes.
#include "expr_ir.h"

#include <algorithm>
#include <functional>
#include <stdexcept>

using namespace GiNaC;

namespace {

// Operands of a sum or product: equal nodes merged (coefficients or
// exponents added) and the rest in node_less order.
struct Merged {
    std::vector<std::pair<const Node *, numeric>> items;
    void add(const Node *n, const numeric &x) { items.emplace_back(n, x); }
    void merge()
    {
        std::sort(items.begin(), items.end(), [](auto &x, auto &y) { return node_less(x.first, y.first); });
        size_t out = 0;
        for (size_t i = 0; i < items.size(); ++i) {
            if (out && items[out - 1].first == items[i].first) items[out - 1].second += items[i].second;
            else items[out++] = items[i];
        }
        items.resize(out);
    }
};

// Numbers as the nodes hold them: an exact 3 and a floating 3.0 are
// different data (they print differently in the report).
bool same_number(const numeric &a, const numeric &b) { return a.is_rational() == b.is_rational() && a.is_equal(b); }

int compare_numbers(const numeric &a, const numeric &b)
{
    if (int c = a.compare(b)) return c;
    return a.is_rational() == b.is_rational() ? 0 : a.is_rational() ? -1 : 1;
}

// Products, then sums, powers, calls, numbers, symbols: the order in which
// the former string keys sorted, so that files changed little.
int rank(Node::Kind k)
{
    switch (k) {
    case Node::Mul: return 0;
    case Node::Add: return 1;
    case Node::Pow: return 2;
    case Node::Call: return 3;
    case Node::Num: return 4;
    case Node::Sym: return 5;
    }
    return 6;
}

int sign(int c) { return (c > 0) - (c < 0); }

void mix(size_t &h, size_t v) { h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2); }

}  // namespace

// Equal content is one node, so at the first operands that differ the
// recursion meets two distinct nodes and stops there with an answer: the
// cost follows one path down, not the size of the trees.
int node_compare(const Node *a, const Node *b)
{
    if (a == b) return 0;
    if (a->kind != b->kind) return rank(a->kind) < rank(b->kind) ? -1 : 1;
    switch (a->kind) {
    case Node::Num:
        return compare_numbers(a->num, b->num);
    case Node::Sym:
        return sign(a->name.compare(b->name));
    case Node::Pow:
        if (int c = node_compare(a->kids[0], b->kids[0])) return c;
        return compare_numbers(a->num, b->num);
    case Node::Call:
        if (int c = sign(a->name.compare(b->name))) return c;
        break;
    case Node::Add:
        for (size_t i = 0; i < a->kids.size() && i < b->kids.size(); ++i) {
            if (int c = compare_numbers(a->coeffs[i], b->coeffs[i])) return c;
            if (int c = node_compare(a->kids[i], b->kids[i])) return c;
        }
        return a->kids.size() < b->kids.size() ? -1 : a->kids.size() > b->kids.size() ? 1 : 0;
    case Node::Mul:
        break;
    }
    for (size_t i = 0; i < a->kids.size() && i < b->kids.size(); ++i)
        if (int c = node_compare(a->kids[i], b->kids[i])) return c;
    return a->kids.size() < b->kids.size() ? -1 : a->kids.size() > b->kids.size() ? 1 : 0;
}

size_t Arena::Hash::operator()(const Node *n) const
{
    size_t h = static_cast<size_t>(n->kind);
    if (n->kind == Node::Num || n->kind == Node::Pow) mix(h, n->num.gethash());
    if (n->kind == Node::Sym || n->kind == Node::Call) mix(h, std::hash<std::string>()(n->name));
    for (const numeric &c : n->coeffs) mix(h, c.gethash());
    for (const Node *k : n->kids) mix(h, k->id);
    return h;
}

bool Arena::Same::operator()(const Node *a, const Node *b) const
{
    if (a->kind != b->kind || a->kids != b->kids || a->name != b->name || !same_number(a->num, b->num) ||
        a->coeffs.size() != b->coeffs.size())
        return false;
    for (size_t i = 0; i < a->coeffs.size(); ++i)
        if (!same_number(a->coeffs[i], b->coeffs[i])) return false;
    return true;
}

const Node *Arena::intern(Node n)
{
    if (n.kind == Node::Mul) std::sort(n.kids.begin(), n.kids.end(), node_less);
    auto it = table_.find(&n);
    if (it != table_.end()) return *it;
    n.id = nodes_.size();
    nodes_.push_back(std::move(n));
    const Node *raw = &nodes_.back();
    table_.insert(raw);
    return raw;
}

const Node *Arena::number(const numeric &v)
{
    Node n(Node::Num);
    n.num = v;
    return intern(std::move(n));
}

const Node *Arena::as_node(const Value &v)
{
    if (!v.node) return number(v.coeff);
    if (v.coeff == 1) return v.node;
    Node n(Node::Add);
    n.kids = {v.node};
    n.coeffs = {v.coeff};
    return intern(std::move(n));
}

Value Arena::sum(const ex &e)
{
    numeric constant = 0;
    Merged terms;
    for (size_t i = 0; i < e.nops(); ++i) {
        Value t = convert(e.op(i));
        if (!t.node) constant += t.coeff;
        else terms.add(t.node, t.coeff);
    }
    terms.merge();
    std::vector<std::pair<const Node *, numeric>> kept;
    for (auto &t : terms.items)
        if (!t.second.is_zero()) kept.push_back(t);
    if (!constant.is_zero()) kept.push_back({number(1), constant});
    if (kept.empty()) return {0, nullptr};
    if (kept.size() == 1) {
        if (kept[0].first->kind == Node::Num) return {kept[0].second, nullptr};
        return {kept[0].second, kept[0].first};
    }
    numeric sign = kept[0].second.is_negative() ? -1 : 1;
    Node n(Node::Add);
    for (auto &[node, c] : kept) {
        n.kids.push_back(node);
        n.coeffs.push_back(c * sign);
    }
    return {sign, intern(std::move(n))};
}

Value Arena::product(const exvector &ops)
{
    numeric coeff = 1;
    Merged f;  // base -> exponent
    // Flatten x^n where x converts to c * node: c^n joins the coefficient and
    // node^n the factors; a product node inside multiplies its exponents out.
    std::function<void(const Value &, const numeric &)> take = [&](const Value &v, const numeric &n) {
        if (!n.is_integer() && v.coeff != 1) {
            f.add(as_node(v), n);  // (c x)^(1/2): keep c inside
            return;
        }
        coeff *= pow(v.coeff, n);
        if (!v.node) return;
        if (v.node->kind == Node::Mul) {
            for (const Node *k : v.node->kids) {
                if (k->kind == Node::Pow) f.add(k->kids[0], k->num * n);
                else f.add(k, n);
            }
        } else if (v.node->kind == Node::Pow && n.is_integer()) {
            f.add(v.node->kids[0], v.node->num * n);
        } else {
            f.add(v.node, n);
        }
    };
    for (const ex &op : ops) {
        if (is_a<numeric>(op)) {
            coeff *= ex_to<numeric>(op);
        } else if (is_a<power>(op) && is_a<numeric>(op.op(1))) {
            take(convert(op.op(0)), ex_to<numeric>(op.op(1)));
        } else if (is_a<power>(op)) {
            throw std::runtime_error("symbolic exponent in an expression");
        } else {
            take(convert(op), 1);
        }
    }
    f.merge();
    std::vector<const Node *> kids;
    for (auto &be : f.items) {
        if (be.second.is_zero()) continue;
        if (be.second == 1) {
            kids.push_back(be.first);
            continue;
        }
        Node p(Node::Pow);
        p.num = be.second;
        p.kids = {be.first};
        kids.push_back(intern(std::move(p)));
    }
    if (kids.empty()) return {coeff, nullptr};
    if (kids.size() == 1) return {coeff, kids[0]};
    Node n(Node::Mul);
    n.kids = kids;
    return {coeff, intern(std::move(n))};
}

Value Arena::convert(const ex &e)
{
    auto hit = memo_.find(e);
    if (hit != memo_.end()) return hit->second;
    Value v;
    if (is_a<numeric>(e)) {
        if (!e.info(info_flags::real)) throw std::runtime_error("complex number in an expression");
        v = {ex_to<numeric>(e), nullptr};
    } else if (is_a<constant>(e)) {
        v = {ex_to<numeric>(evalf(e)), nullptr};
    } else if (is_a<symbol>(e)) {
        Node n(Node::Sym);
        n.name = ex_to<symbol>(e).get_name();
        v = {1, intern(std::move(n))};
    } else if (is_a<add>(e)) {
        v = sum(e);
    } else if (is_a<mul>(e)) {
        exvector ops(e.begin(), e.end());
        v = product(ops);
    } else if (is_a<power>(e)) {
        v = product({e});
    } else if (is_a<function>(e)) {
        Node n(Node::Call);
        n.name = ex_to<function>(e).get_name();
        for (size_t i = 0; i < e.nops(); ++i) n.kids.push_back(as_node(convert(e.op(i))));
        v = {1, intern(std::move(n))};
    } else {
        throw std::runtime_error("cannot print this kind of expression");
    }
    memo_.emplace(e, v);
    return v;
}

const Node *Arena::with_kids(const Node *n, std::vector<const Node *> kids)
{
    if (kids == n->kids) return n;
    Node m(n->kind);
    m.num = n->num;
    m.name = n->name;
    m.coeffs = n->coeffs;
    m.kids = std::move(kids);
    if (m.kind == Node::Mul && m.kids.size() == 1) return m.kids[0];
    return intern(std::move(m));
}

const Node *Arena::product_of(std::vector<const Node *> factors)
{
    if (factors.size() == 1) return factors[0];
    Node m(Node::Mul);
    m.kids = std::move(factors);
    return intern(std::move(m));
}
