// expr_ir.cpp: GiNaC expression -> canonical nodes.
#include "expr_ir.h"

#include <sstream>
#include <stdexcept>

using namespace GiNaC;

namespace {

std::string text(const numeric &n)
{
    std::ostringstream os;
    os << n;
    return os.str();
}

// Products are flattened into base^exponent entries, merged by key.
struct Factors {
    std::map<std::string, std::pair<const Node *, numeric>> by_key;
    void add(const Node *base, const numeric &e)
    {
        auto it = by_key.find(base->key);
        if (it == by_key.end())
            by_key.emplace(base->key, std::make_pair(base, e));
        else
            it->second.second += e;
    }
};

// The key determines the node: kind, then its data, then its operands' keys.
std::string make_key(const Node &n)
{
    std::string key;
    switch (n.kind) {
    case Node::Num:
        return "n:" + text(n.num);
    case Node::Sym:
        return "s:" + n.name;
    case Node::Add:
        key = "+(";
        for (size_t i = 0; i < n.kids.size(); ++i) key += text(n.coeffs[i]) + "*" + n.kids[i]->key + ",";
        return key + ")";
    case Node::Mul:
        key = "*(";
        for (const Node *k : n.kids) key += k->key + ",";
        return key + ")";
    case Node::Pow:
        return "^(" + n.kids[0]->key + "," + text(n.num) + ")";
    case Node::Call:
        key = "f:" + n.name + "(";
        for (const Node *k : n.kids) key += k->key + ",";
        return key + ")";
    }
    return key;
}

}  // namespace

const Node *Arena::intern(Node n)
{
    if (n.kind == Node::Mul)
        std::sort(n.kids.begin(), n.kids.end(), [](const Node *a, const Node *b) { return a->key < b->key; });
    n.key = make_key(n);
    auto it = nodes_.find(n.key);
    if (it != nodes_.end()) return it->second.get();
    auto p = std::make_unique<Node>(std::move(n));
    const Node *raw = p.get();
    nodes_.emplace(raw->key, std::move(p));
    return raw;
}

const Node *Arena::number(const numeric &v)
{
    Node n(Node::Num);
    n.num = v;
    return intern(n);
}

const Node *Arena::as_node(const Value &v)
{
    if (!v.node) return number(v.coeff);
    if (v.coeff == 1) return v.node;
    Node n(Node::Add);
    n.kids = {v.node};
    n.coeffs = {v.coeff};
    return intern(n);
}

Value Arena::sum(const ex &e)
{
    numeric constant = 0;
    std::map<std::string, std::pair<const Node *, numeric>> terms;
    for (size_t i = 0; i < e.nops(); ++i) {
        Value t = convert(e.op(i));
        if (!t.node) {
            constant += t.coeff;
            continue;
        }
        auto it = terms.find(t.node->key);
        if (it == terms.end())
            terms.emplace(t.node->key, std::make_pair(t.node, t.coeff));
        else
            it->second.second += t.coeff;
    }
    std::vector<std::pair<const Node *, numeric>> kept;
    for (auto &kv : terms)
        if (!kv.second.second.is_zero()) kept.push_back(kv.second);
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
    return {sign, intern(n)};
}

Value Arena::product(const exvector &ops)
{
    numeric coeff = 1;
    Factors f;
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
    std::vector<const Node *> kids;
    for (auto &[key, be] : f.by_key) {
        if (be.second.is_zero()) continue;
        if (be.second == 1) {
            kids.push_back(be.first);
            continue;
        }
        Node p(Node::Pow);
        p.num = be.second;
        p.kids = {be.first};
        kids.push_back(intern(p));
    }
    if (kids.empty()) return {coeff, nullptr};
    if (kids.size() == 1) return {coeff, kids[0]};
    Node n(Node::Mul);
    n.kids = kids;
    return {coeff, intern(n)};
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
        v = {1, intern(n)};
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
        v = {1, intern(n)};
    } else {
        throw std::runtime_error("cannot print this kind of expression");
    }
    memo_.emplace(e, v);
    return v;
}

const Node *Arena::with_kids(const Node *n, std::vector<const Node *> kids)
{
    if (kids == n->kids) return n;
    Node m = *n;
    m.kids = std::move(kids);
    if (m.kind == Node::Mul && m.kids.size() == 1) return m.kids[0];
    return intern(m);
}

const Node *Arena::product_of(std::vector<const Node *> factors)
{
    if (factors.size() == 1) return factors[0];
    Node m(Node::Mul);
    m.kids = std::move(factors);
    return intern(m);
}
