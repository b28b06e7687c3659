// cse.cpp: reference counting on the node DAG, then temporaries in post-order.
#include "cse.h"

#include <algorithm>
#include <functional>
#include <set>
#include <unordered_map>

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
// pairwise step that SymPy's cse also takes for n-ary products. The pair
// counts are kept up to date as products are rewritten, in a set ranked by
// count: a rewrite touches only the products holding the pair, so the cost
// follows the rewrites, not their number times all products.
std::vector<Value> share_products(Arena &arena, const std::vector<Value> &values)
{
    std::set<const Node *> seen;
    std::vector<const Node *> muls;
    for (auto &v : values)
        if (v.node) collect_products(v.node, seen, muls);
    std::sort(muls.begin(), muls.end(), [](const Node *a, const Node *b) { return a->key < b->key; });
    std::vector<std::vector<const Node *>> factors;
    std::map<const Node *, std::vector<size_t>> holders;  // factor -> the products that held it
    for (size_t m = 0; m < muls.size(); ++m) {
        factors.push_back(muls[m]->kids);
        for (const Node *f : muls[m]->kids) holders[f].push_back(m);
    }
    // Counted by node identity (nodes are hash-consed); the choice among
    // equally shared pairs goes by key, so that it does not depend on
    // addresses: the pair whose (smaller key, larger key) comes first.
    auto by_key = [](const Pair &p) {
        return p.first->key < p.second->key ? std::make_pair(&p.first->key, &p.second->key)
                                            : std::make_pair(&p.second->key, &p.first->key);
    };
    auto key_less = [&](const Pair &x, const Pair &y) {
        auto a = by_key(x), b = by_key(y);
        int c = a.first->compare(*b.first);
        return c != 0 ? c < 0 : *a.second < *b.second;
    };
    using Ranked = std::pair<int, Pair>;
    auto rank_less = [&](const Ranked &x, const Ranked &y) {
        return x.first != y.first ? x.first > y.first : key_less(x.second, y.second);
    };
    std::map<Pair, int> count;
    std::set<Ranked, decltype(rank_less)> ranked(rank_less);  // the pairs shared by two or more products
    auto add_pairs = [&](const std::vector<const Node *> &f, int delta) {
        for (size_t i = 0; i < f.size(); ++i)
            for (size_t j = i + 1; j < f.size(); ++j) {
                Pair p = std::minmax(f[i], f[j]);
                int &c = count[p];
                if (c >= 2) ranked.erase({c, p});
                c += delta;
                if (c >= 2) ranked.insert({c, p});
            }
    };
    for (auto &f : factors) add_pairs(f, 1);
    while (!ranked.empty()) {
        const Pair best = ranked.begin()->second;
        Pair pair = by_key(best).first == &best.first->key ? best : Pair{best.second, best.first};
        const Node *p = arena.product_of({pair.first, pair.second});
        const std::vector<size_t> held = holders[pair.first];
        for (size_t m : held) {
            auto &f = factors[m];
            auto a = std::find(f.begin(), f.end(), pair.first), b = std::find(f.begin(), f.end(), pair.second);
            if (a == f.end() || b == f.end() || f.size() == 2) continue;  // a product that is the pair stays p
            std::vector<const Node *> rest;
            for (const Node *x : f)
                if (x != pair.first && x != pair.second) rest.push_back(x);
            rest.push_back(p);
            add_pairs(f, -1);
            add_pairs(rest, 1);
            f = rest;
            holders[p].push_back(m);
        }
    }
    std::unordered_map<const Node *, size_t> index;  // product -> its entry in factors
    for (size_t m = 0; m < muls.size(); ++m) index[muls[m]] = m;
    std::map<const Node *, const Node *> memo;
    std::function<const Node *(const Node *)> rebuild = [&](const Node *n) -> const Node * {
        if (!compound(n)) return n;
        auto hit = memo.find(n);
        if (hit != memo.end()) return hit->second;
        auto f = index.find(n);
        bool product = f != index.end();
        std::vector<const Node *> kids;
        for (const Node *k : product ? factors[f->second] : n->kids) kids.push_back(rebuild(k));
        const Node *out = product ? arena.product_of(kids) : arena.with_kids(n, kids);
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
