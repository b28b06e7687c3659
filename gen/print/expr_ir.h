// expr_ir.h: a canonical form of expressions for the printers and the CSE
// pass. GiNaC orders the operands of sums and products by hash values that
// include type-info addresses, which change between runs (ASLR) and builds,
// and with that order it also decides where a sign sits (c (b - a) or
// -c (a - b)) and whether two factors are one power. Generated files must be
// byte-stable, so everything printed goes through this form first:
//  - a value is c * node, c a number and node canonical (or absent);
//  - a sum holds (coefficient, term) pairs, like terms combined, ordered by
//    node_less, oriented so its leading coefficient is positive;
//  - a product holds its factors ordered by node_less, equal bases combined
//    into one power, and no coefficient (that lives in the value or sum term);
//  - nodes are hash-consed: equal kind, data and operands, one node.
// A node's id is its intern order within its Arena. Conversion meets GiNaC's
// operands in that run-dependent order, so ids serve identity and lookup
// only; node_less, which depends on content alone, serves every order.
#ifndef GEN_EXPR_IR_H
#define GEN_EXPR_IR_H

#include <ginac/ginac.h>
#include <deque>
#include <map>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

struct Node {
    enum Kind { Num, Sym, Add, Mul, Pow, Call } kind;
    explicit Node(Kind k) : kind(k) {}
    GiNaC::numeric num = 0;               // Num: value; Pow: exponent
    std::string name;                     // Sym: name; Call: function
    std::vector<const Node *> kids;       // Add: terms; Mul: factors; Pow: {base}; Call: arguments
    std::vector<GiNaC::numeric> coeffs;   // Add: coefficient of each term
    size_t id = 0;                        // dense, 0.. in intern order; not deterministic across runs
};

// The canonical order: by content, so the same in every run. Distinct nodes
// of one Arena differ in content, so it is a strict total order on them.
int node_compare(const Node *a, const Node *b);
inline bool node_less(const Node *a, const Node *b) { return node_compare(a, b) < 0; }

// value = coeff * node; node == nullptr means the plain number coeff.
struct Value {
    GiNaC::numeric coeff = 0;
    const Node *node = nullptr;
};

class Arena {
public:
    Value convert(const GiNaC::ex &e);
    // A node standing for the whole value (a one-term sum when coeff != 1).
    const Node *as_node(const Value &v);
    // n with other operands (for rewriting passes); a product of one factor is that factor.
    const Node *with_kids(const Node *n, std::vector<const Node *> kids);
    // The product of the given factors, as they are (no flattening).
    const Node *product_of(std::vector<const Node *> factors);
    // Nodes interned so far: every id is below this.
    size_t size() const { return nodes_.size(); }

private:
    struct Hash {
        size_t operator()(const Node *n) const;
    };
    struct Same {
        bool operator()(const Node *a, const Node *b) const;
    };
    std::deque<Node> nodes_;  // by id; a deque, so that nodes stay where they are
    std::unordered_set<const Node *, Hash, Same> table_;
    // Hashed: GiNaC caches each expression's hash, while ex_is_less walks
    // operands whenever two hashes tie.
    std::unordered_map<GiNaC::ex, Value, std::hash<GiNaC::ex>, GiNaC::ex_is_equal> memo_;
    const Node *intern(Node n);
    const Node *number(const GiNaC::numeric &v);
    Value sum(const GiNaC::ex &e);
    Value product(const GiNaC::exvector &factors);
};

#endif
