// cse.cpp: reference counting on the node DAG, then temporaries in post-order.
#include "cse.h"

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

}  // namespace

void eliminate_common(const std::vector<Assignment> &outputs, Block &block)
{
    std::vector<Value> values;
    for (auto &o : outputs) values.push_back(block.arena.convert(o.value));
    Counter counter;
    for (auto &v : values)
        if (v.node) counter.visit(v.node);
    std::set<const Node *> done;
    for (size_t i = 0; i < outputs.size(); ++i) {
        if (values[i].node) emit(values[i].node, counter, block, done);
        block.outputs.emplace_back(outputs[i].target, values[i]);
    }
}
