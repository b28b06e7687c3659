// cse.cpp: occurrence counting on the expression DAG, then a bottom-up rewrite.
#include "cse.h"

#include <map>

using namespace GiNaC;

namespace {

bool leaf(const ex &e) { return is_a<symbol>(e) || is_a<numeric>(e) || is_a<constant>(e); }

// A product c*x of a number and a leaf, or x^-1 of a leaf: cheap enough that a
// temporary buys nothing worth its line.
bool trivial(const ex &e)
{
    if (is_a<mul>(e) && e.nops() == 2) return (is_a<numeric>(e.op(1)) && leaf(e.op(0))) || (is_a<numeric>(e.op(0)) && leaf(e.op(1)));
    return false;
}

// The printer writes x^n as a product of n copies of x: a compound base must be
// a temporary or it would be evaluated n times.
bool compound_power_base(const ex &e) { return is_a<power>(e) && !leaf(e.op(0)) && is_a<numeric>(e.op(1)); }

struct Counter {
    std::map<ex, size_t, ex_is_less> count;
    std::map<ex, bool, ex_is_less> forced;
    void visit(const ex &e)
    {
        if (leaf(e)) return;
        if (++count[e] > 1) return;
        if (compound_power_base(e)) forced[e.op(0)] = true;
        for (size_t i = 0; i < e.nops(); ++i) visit(e.op(i));
    }
};

struct Rewriter : map_function {
    const Counter &counter;
    std::map<ex, ex, ex_is_less> memo;
    Block &block;
    Rewriter(const Counter &c, Block &b) : counter(c), block(b) {}

    ex operator()(const ex &e) override
    {
        if (leaf(e)) return e;
        auto hit = memo.find(e);
        if (hit != memo.end()) return hit->second;
        ex rebuilt = e.map(*this);
        auto c = counter.count.find(e);
        bool shared = c != counter.count.end() && c->second > 1 && !trivial(e);
        if (shared || counter.forced.count(e)) {
            symbol t("tmp" + std::to_string(block.temps.size()));
            block.temps.emplace_back(t, rebuilt);
            rebuilt = t;
        }
        memo[e] = rebuilt;
        return rebuilt;
    }
};

}  // namespace

Block eliminate_common(const std::vector<Assignment> &outputs)
{
    Counter counter;
    for (auto &o : outputs) counter.visit(o.value);
    Block block;
    Rewriter rewrite(counter, block);
    for (auto &o : outputs) block.outputs.push_back({o.target, rewrite(o.value)});
    return block;
}
