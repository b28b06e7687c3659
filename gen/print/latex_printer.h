// latex_printer.h: expressions and matrices as LaTeX for the derivation
// report, through the canonical form of expr_ir.h (GiNaC's own latex printer
// follows its run-dependent internal order).
#ifndef GEN_LATEX_PRINTER_H
#define GEN_LATEX_PRINTER_H

#include <ginac/ginac.h>
#include <map>
#include <string>

struct LatexPrinter {
    std::map<std::string, std::string> names;  // symbol name -> LaTeX ("s_theta" -> "\sin\theta")
    std::string print(const GiNaC::ex &e) const;
    std::string print(const GiNaC::matrix &m) const;  // a pmatrix
};

#endif
