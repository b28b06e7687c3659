// expr_ir.h: a canonical form of expressions for the printers and the CSE
// pass. GiNaC orders the operands of sums and products by hash values that
// include type-info addresses, which change between runs (ASLR) and builds,
// and with that order it also decides where a sign sits (c (b - a) or
// -c (a - b)) and whether two factors are one power. Generated files must be
// byte-stable, so everything printed goes through this form first:
//  - a value is c * node, c a number and node canonical (or absent);
//  - a sum holds (coefficient, term) pairs, like terms combined, ordered by
//    key, oriented so its leading coefficient is positive;
//  - a product holds its factors ordered by key, equal bases combined into
//    one power, and no coefficient (that lives in the value or sum term);
//  - nodes are hash-consed: equal keys, one node.
#ifndef GEN_EXPR_IR_H
#define GEN_EXPR_IR_H

#include <ginac/ginac.h>
#include <map>
#include <memory>
#include <string>
#include <vector>

struct Node {
    enum Kind { Num, Sym, Add, Mul, Pow, Call } kind;
    explicit Node(Kind k) : kind(k) {}
    GiNaC::numeric num = 0;               // Num: value; Pow: exponent
    std::string name;                     // Sym: name; Call: function
    std::vector<const Node *> kids;       // Add: terms; Mul: factors; Pow: {base}; Call: arguments
    std::vector<GiNaC::numeric> coeffs;   // Add: coefficient of each term
    std::string key;                      // determines the node
};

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

private:
    std::map<std::string, std::unique_ptr<Node>> nodes_;
    std::map<GiNaC::ex, Value, GiNaC::ex_is_less> memo_;
    const Node *intern(Node n);
    const Node *number(const GiNaC::numeric &v);
    Value sum(const GiNaC::ex &e);
    Value product(const GiNaC::exvector &factors);
};

#endif
