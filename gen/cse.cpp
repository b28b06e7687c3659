// cse.cpp: reference counting on the node DAG, then temporaries in post-order.
#include "cse.h"

#include <algorithm>
#include <functional>
#include <set>

namespace {

bool compound(const Node *n) { return n->kind != Node::Num && n->kind != Node::Sym; }

// Worth a line of its own when shared: any compound node. A shared 1/x is
// too: one division, then multiplications.
bool worth_a_temporary(const Node *n) { return compound(n); }

struct Counter {
    std::map<const Node *, int> uses;
    std::set<const Node *> forced;
    void visit(const Node *n)
    {
        if (!compound(n)) return;
        if (++uses[n] > 1) return;
        // The printer writes x^n as n copies of x: a compound x must be named.
        if (n->kind == Node::Pow && compound(n->kids[0]) && n->num.is_integer()) forced.insert(n->kids[0]);
        for (const Node *k : n->kids) visit(k);
    }
};

void emit(const Node *n, const Counter &c, Block &block, std::set<const Node *> &done)
{
    if (!compound(n) || done.count(n)) return;
    done.insert(n);
    for (const Node *k : n->kids) emit(k, c, block, done);
    auto u = c.uses.find(n);
    if ((u != c.uses.end() && u->second > 1 && worth_a_temporary(n)) || c.forced.count(n)) {
        std::string name = "tmp" + std::to_string(block.temps.size());
        block.temps.emplace_back(name, n);
        block.names[n] = name;
    }
}

using Pair = std::pair<const Node *, const Node *>;

void collect_products(const Node *n, std::set<const Node *> &seen, std::vector<const Node *> &muls)
{
    if (!compound(n) || !seen.insert(n).second) return;
    if (n->kind == Node::Mul) muls.push_back(n);
    for (const Node *k : n->kids) collect_products(k, seen, muls);
}

// Products that share two factors: the pair shared by most products becomes
// one product node of its own, greedily, until no pair is shared by two
// products. Whole-node CSE alone misses a*b*c beside a*b*d; this is the
// pairwise step that SymPy's cse also takes for n-ary products.
std::vector<Value> share_products(Arena &arena, const std::vector<Value> &values)
{
    std::set<const Node *> seen;
    std::vector<const Node *> muls;
    for (auto &v : values)
        if (v.node) collect_products(v.node, seen, muls);
    std::sort(muls.begin(), muls.end(), [](const Node *a, const Node *b) { return a->key < b->key; });
    std::map<const Node *, std::vector<const Node *>> factors;
    for (const Node *m : muls) factors[m] = m->kids;
    for (;;) {
        // Counted by node identity (nodes are hash-consed); the choice among
        // equally shared pairs goes by key, so that it does not depend on
        // addresses: the pair whose (smaller key, larger key) comes first.
        std::map<Pair, int> count;
        for (const Node *m : muls) {
            const auto &f = factors[m];
            for (size_t i = 0; i < f.size(); ++i)
                for (size_t j = i + 1; j < f.size(); ++j) count[std::minmax(f[i], f[j])]++;
        }
        auto by_key = [](const Pair &p) {
            return p.first->key < p.second->key ? std::make_pair(&p.first->key, &p.second->key)
                                                : std::make_pair(&p.second->key, &p.first->key);
        };
        auto key_less = [&](const Pair &x, const Pair &y) {
            auto a = by_key(x), b = by_key(y);
            int c = a.first->compare(*b.first);
            return c != 0 ? c < 0 : *a.second < *b.second;
        };
        const Pair *best = nullptr;
        int most = 1;
        for (auto &kv : count)
            if (kv.second > most || (kv.second == most && best && key_less(kv.first, *best))) {
                most = kv.second;
                best = &kv.first;
            }
        if (!best) break;
        Pair pair = by_key(*best).first == &best->first->key ? *best : Pair{best->second, best->first};
        const Node *p = arena.product_of({pair.first, pair.second});
        for (const Node *m : muls) {
            auto &f = factors[m];
            auto a = std::find(f.begin(), f.end(), pair.first), b = std::find(f.begin(), f.end(), pair.second);
            if (a == f.end() || b == f.end() || f.size() == 2) continue;  // a product that is the pair stays p
            std::vector<const Node *> rest;
            for (const Node *x : f)
                if (x != pair.first && x != pair.second) rest.push_back(x);
            rest.push_back(p);
            f = rest;
        }
    }
    std::map<const Node *, const Node *> memo;
    std::function<const Node *(const Node *)> rebuild = [&](const Node *n) -> const Node * {
        if (!compound(n)) return n;
        auto hit = memo.find(n);
        if (hit != memo.end()) return hit->second;
        auto f = factors.find(n);
        std::vector<const Node *> kids;
        for (const Node *k : f != factors.end() ? f->second : n->kids) kids.push_back(rebuild(k));
        const Node *out = f != factors.end() ? arena.product_of(kids) : arena.with_kids(n, kids);
        memo[n] = out;
        return out;
    };
    std::vector<Value> out;
    for (auto &v : values) out.push_back({v.coeff, v.node ? rebuild(v.node) : nullptr});
    return out;
}

}  // namespace

void eliminate_common(const std::vector<Assignment> &outputs, Block &block)
{
    std::vector<Value> values;
    for (auto &o : outputs) values.push_back(block.arena.convert(o.value));
    values = share_products(block.arena, values);
    Counter counter;
    for (auto &v : values)
        if (v.node) counter.visit(v.node);
    std::set<const Node *> done;
    for (size_t i = 0; i < outputs.size(); ++i) {
        if (values[i].node) emit(values[i].node, counter, block, done);
        block.outputs.emplace_back(outputs[i].target, values[i]);
        block.temps_end.push_back(block.temps.size());
    }
}
