// cse.cpp: reference counting on the node DAG, then temporaries in post-order.
#include "cse.h"
#include "names.h"

#include <algorithm>
#include <cstdint>
#include <set>

namespace {

bool compound(const Node *n) { return n->kind != Node::Num && n->kind != Node::Sym; }

// Worth a line of its own when shared: any compound node. A shared 1/x is
// too: one division, then multiplications.
bool worth_a_temporary(const Node *n) { return compound(n); }

// Tables by node id (ids are dense): the DAG of one large function holds
// hundreds of thousands of nodes.
struct Counter {
    std::vector<int> uses;
    std::vector<char> forced;
    explicit Counter(size_t nodes) : uses(nodes), forced(nodes) {}
    void visit(const Node *n)
    {
        if (!compound(n)) return;
        if (++uses[n->id] > 1) return;
        // The printer writes x^n as n copies of x: a compound x must be named.
        if (n->kind == Node::Pow && compound(n->kids[0]) && n->num.is_integer()) forced[n->kids[0]->id] = 1;
        for (const Node *k : n->kids) visit(k);
    }
};

void emit(const Node *n, const Counter &c, Block &block, std::vector<char> &done)
{
    if (!compound(n) || done[n->id]) return;
    done[n->id] = 1;
    for (const Node *k : n->kids) emit(k, c, block, done);
    if ((c.uses[n->id] > 1 && worth_a_temporary(n)) || c.forced[n->id]) {
        std::string name = temporary_name(Temporary::Cse, block.temps.size());
        block.temps.emplace_back(name, n);
        block.names[n] = name;
    }
}

void collect_products(const Node *n, std::vector<char> &seen, std::vector<const Node *> &muls)
{
    if (!compound(n) || seen[n->id]) return;
    seen[n->id] = 1;
    if (n->kind == Node::Mul) muls.push_back(n);
    for (const Node *k : n->kids) collect_products(k, seen, muls);
}

// A pair with its count, its factors in canonical order. Among equally
// shared pairs the one whose factors come first in that order is chosen, so
// the choice depends on neither addresses nor ids.
struct Ranked {
    int count;
    const Node *a, *b;
    bool operator<(const Ranked &o) const
    {
        if (count != o.count) return count > o.count;
        if (int c = node_compare(a, o.a)) return c < 0;
        return node_less(b, o.b);
    }
};

Ranked ranked_pair(int count, const Node *x, const Node *y)
{
    return node_less(x, y) ? Ranked{count, x, y} : Ranked{count, y, x};
}

// Counts by pair key in one flat table, linear probing: a large function has
// hundreds of thousands of pairs, which std::unordered_map would allocate
// one by one. Key 0 marks a free slot (no pair has it: its ids differ).
class PairCounts {
public:
    int &operator[](uint64_t key)
    {
        if (2 * (used_ + 1) > slots_.size()) grow();
        Slot &s = find(key);
        if (s.key == 0) {
            s.key = key;
            ++used_;
        }
        return s.count;
    }

private:
    struct Slot {
        uint64_t key = 0;
        int count = 0;
    };
    std::vector<Slot> slots_;
    size_t used_ = 0;
    Slot &find(uint64_t key)
    {
        uint64_t h = key * 0x9e3779b97f4a7c15ULL;
        size_t mask = slots_.size() - 1, i = static_cast<size_t>(h ^ (h >> 29)) & mask;
        while (slots_[i].key != 0 && slots_[i].key != key) i = (i + 1) & mask;
        return slots_[i];
    }
    void grow()
    {
        std::vector<Slot> old = std::move(slots_);
        slots_.assign(old.empty() ? 1024 : 2 * old.size(), Slot{});
        for (const Slot &s : old)
            if (s.key != 0) find(s.key) = s;
    }
};

// The products in the order collect_products meets them (outputs in order,
// operands in canonical order), each as its current factors.
struct Products {
    std::vector<const Node *> muls;
    std::vector<std::vector<const Node *>> factors;
    std::vector<std::vector<size_t>> holders;  // by factor id: products that held it (some no longer do)
    PairCounts count;                          // by (lower id, higher id): products holding the pair
    std::set<Ranked> ranked;                   // the pairs held by two or more products

    static uint64_t pair_key(const Node *x, const Node *y)
    {
        uint64_t i = x->id, j = y->id;
        return i < j ? i << 32 | j : j << 32 | i;
    }
    void add_pairs(const std::vector<const Node *> &f, int delta)
    {
        for (size_t i = 0; i < f.size(); ++i)
            for (size_t j = i + 1; j < f.size(); ++j) {
                int &c = count[pair_key(f[i], f[j])];
                if (c >= 2) ranked.erase(ranked_pair(c, f[i], f[j]));
                c += delta;
                if (c >= 2) ranked.insert(ranked_pair(c, f[i], f[j]));
            }
    }
    void room_for(const Node *factor)
    {
        if (holders.size() <= factor->id) holders.resize(factor->id + 1);
    }
    void hold(const Node *factor, size_t m)
    {
        room_for(factor);
        holders[factor->id].push_back(m);
    }
    // Every product holding both x and y is rewritten to hold p instead. The
    // shorter list of holders is scanned, and loses the products that no
    // longer hold its factor. Returns whether any product changed.
    bool replace(const Node *x, const Node *y, const Node *p)
    {
        if (holders[y->id].size() < holders[x->id].size()) std::swap(x, y);
        room_for(p);  // before taking a reference into holders
        std::vector<size_t> &list = holders[x->id];
        size_t kept = 0;
        bool changed = false;
        for (size_t m : list) {
            std::vector<const Node *> &f = factors[m];
            if (std::find(f.begin(), f.end(), x) == f.end()) continue;
            if (f.size() == 2 || std::find(f.begin(), f.end(), y) == f.end()) {  // a product that is the pair stays p
                list[kept++] = m;
                continue;
            }
            std::vector<const Node *> rest;
            for (const Node *k : f)
                if (k != x && k != y) rest.push_back(k);
            rest.push_back(p);
            add_pairs(f, -1);
            add_pairs(rest, 1);
            f = std::move(rest);
            holders[p->id].push_back(m);
            changed = true;
        }
        list.resize(kept);
        return changed;
    }
};

// Rewrites each node with the products' new factors, once per node.
struct Rebuild {
    Arena &arena;
    const Products &products;
    std::vector<size_t> index;         // by id: the product's entry, or npos
    std::vector<const Node *> memo;    // by id
    static constexpr size_t npos = SIZE_MAX;

    Rebuild(Arena &a, const Products &p) : arena(a), products(p), index(a.size(), npos), memo(a.size(), nullptr)
    {
        for (size_t m = 0; m < p.muls.size(); ++m) index[p.muls[m]->id] = m;
    }
    const Node *operator()(const Node *n)
    {
        if (!compound(n)) return n;
        if (memo[n->id]) return memo[n->id];
        size_t m = index[n->id];
        std::vector<const Node *> kids;
        for (const Node *k : m != npos ? products.factors[m] : n->kids) kids.push_back((*this)(k));
        const Node *out = m != npos ? arena.product_of(kids) : arena.with_kids(n, kids);
        memo[n->id] = out;
        return out;
    }
};

// Products that share two factors: the pair shared by most products becomes
// one product node of its own, greedily, until no pair is shared by two
// products. Whole-node CSE alone misses a*b*c beside a*b*d; this is the
// pairwise step that SymPy's cse also takes for n-ary products. The pair
// counts are kept up to date as products are rewritten, in a set ranked by
// count: a rewrite touches only the products holding the pair, so the cost
// follows the rewrites, not their number times all products.
std::vector<Value> share_products(Arena &arena, const std::vector<Value> &values)
{
    Products ps;
    std::vector<char> seen(arena.size());
    for (auto &v : values)
        if (v.node) collect_products(v.node, seen, ps.muls);
    for (size_t m = 0; m < ps.muls.size(); ++m) {
        ps.factors.push_back(ps.muls[m]->kids);
        for (const Node *f : ps.muls[m]->kids) ps.hold(f, m);
    }
    for (auto &f : ps.factors) ps.add_pairs(f, 1);
    while (!ps.ranked.empty()) {
        const Ranked best = *ps.ranked.begin();
        // Only products that are the pair itself still hold it: it is done.
        if (!ps.replace(best.a, best.b, arena.product_of({best.a, best.b}))) ps.ranked.erase(ps.ranked.begin());
    }
    Rebuild rebuild(arena, ps);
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
    Counter counter(block.arena.size());
    for (auto &v : values)
        if (v.node) counter.visit(v.node);
    std::vector<char> done(block.arena.size());
    for (size_t i = 0; i < outputs.size(); ++i) {
        if (values[i].node) emit(values[i].node, counter, block, done);
        block.outputs.emplace_back(outputs[i].target, values[i]);
        block.temps_end.push_back(block.temps.size());
    }
}
