// latex_printer.cpp: precedence-aware LaTeX of canonical nodes.
#include "latex_printer.h"
#include "expr_ir.h"
#include "join.h"
#include "names.h"

#include <sstream>
#include <vector>

using namespace GiNaC;

namespace {

enum Prec { SUM = 1, PRODUCT = 2, ATOM = 3 };

struct Tex {
    const LatexPrinter &pr;

    static std::string number(const numeric &n)
    {
        std::ostringstream os;
        if (n.is_integer()) os << n;
        else if (n.is_rational()) os << "\\frac{" << n.numer() << "}{" << n.denom() << "}";
        else os << n.to_double();
        return os.str();
    }

    std::string wrap(const Node *n, int outer)
    {
        int p;
        std::string s = node(n, p);
        return p < outer ? "\\left(" + s + "\\right)" : s;
    }

    std::string node(const Node *n, int &prec)
    {
        prec = ATOM;
        switch (n->kind) {
        case Node::Num:
            if (n->num.is_negative()) {
                prec = SUM;
                return "-" + number(-n->num);
            }
            return number(n->num);
        case Node::Sym: {
            auto it = pr.names.find(n->name);
            return it != pr.names.end() ? it->second : n->name;
        }
        case Node::Add: {
            std::string out;
            for (size_t i = 0; i < n->kids.size(); ++i) {
                int p;
                std::string t = term(n->coeffs[i], n->kids[i], p);
                if (i == 0) out = t;
                else if (t[0] == '-') out += " - " + t.substr(1);
                else out += " + " + t;
            }
            prec = n->kids.size() > 1 ? SUM : PRODUCT;
            return out;
        }
        case Node::Mul:
        case Node::Pow:
            return term(1, n, prec);
        case Node::Call: {
            std::string args;
            for (size_t i = 0; i < n->kids.size(); ++i) args += (i ? ", " : "") + wrap(n->kids[i], SUM);
            const MathFunction *f = find_math_function(n->name);
            return (f ? std::string(f->latex) : "\\operatorname{" + n->name + "}") + "\\left(" + args + "\\right)";
        }
        }
        return "?";
    }

    std::string power(const Node *base, const numeric &e)
    {
        if (e == 1) return wrap(base, PRODUCT);
        if (e == numeric(1, 2)) return find_math_function("sqrt")->latex + ("{" + wrap(base, SUM) + "}");
        std::ostringstream x;
        x << e;
        return wrap(base, ATOM) + "^{" + x.str() + "}";
    }

    std::string term(numeric c, const Node *n, int &prec)
    {
        if (n->kind == Node::Num) {
            Node k(Node::Num);
            k.num = c * n->num;
            return node(&k, prec);
        }
        std::vector<std::string> up, down;
        std::vector<const Node *> factors = n->kind == Node::Mul ? n->kids : std::vector<const Node *>{n};
        for (const Node *f : factors) {
            if (f->kind == Node::Pow && f->num.is_negative()) down.push_back(power(f->kids[0], -f->num));
            else if (f->kind == Node::Pow) up.push_back(power(f->kids[0], f->num));
            else up.push_back(wrap(f, PRODUCT));
        }
        bool neg = c.is_negative();
        if (neg) c = -c;
        std::ostringstream cn, cd;
        cn << c.numer();
        cd << c.denom();
        if (c.numer() != 1 || up.empty()) up.insert(up.begin(), cn.str());
        if (c.denom() != 1) down.insert(down.begin(), cd.str());
        std::string out = down.empty() ? join(up, " ") : "\\frac{" + join(up, " ") + "}{" + join(down, " ") + "}";
        prec = neg ? SUM : PRODUCT;
        return neg ? "-" + out : out;
    }
};

}  // namespace

std::string LatexPrinter::print(const ex &e) const
{
    Arena arena;
    Value v = arena.convert(e);
    Tex t{*this};
    int p;
    if (!v.node) return Tex::number(v.coeff);
    if (v.coeff == 1) return t.node(v.node, p);  // a sum needs no parentheses of its own
    return t.term(v.coeff, v.node, p);
}

std::string LatexPrinter::print(const matrix &m) const
{
    std::string out = "\\begin{pmatrix}\n";
    for (unsigned i = 0; i < m.rows(); ++i) {
        for (unsigned j = 0; j < m.cols(); ++j) out += (j ? " & " : "") + print(m(i, j));
        out += i + 1 < m.rows() ? " \\\\\n" : "\n";
    }
    return out + "\\end{pmatrix}";
}
