// report_form.h: the report's matrices shaped for a reader, not for the C:
// expanded over the circles s^2 + c^2 = 1, with sines and cosines of angle
// sums kept as sin(theta + beta), and long entries collected by the rates and
// factored. Every shaped entry is proven equal to the original before it is
// used.
#ifndef GEN_REPORT_FORM_H
#define GEN_REPORT_FORM_H

#include "latex_printer.h"
#include "mechanics.h"

#include <ginac/ginac.h>
#include <map>
#include <vector>

class ReportForm {
public:
    // Registers the LaTeX names of the angle-sum symbols in tex.
    ReportForm(const Mechanics &k, LatexPrinter &tex);
    // rates: the symbols the entries are polynomial in (nu or q dot), by
    // which long entries are collected.
    GiNaC::matrix shape(const GiNaC::matrix &m, const std::vector<GiNaC::symbol> &rates) const;

private:
    struct Sum {
        GiNaC::symbol sym;         // sin or cos of a + b or a - b
        GiNaC::ex expansion;       // in the angles' s and c
        GiNaC::ex from, to;        // the rewrite from -> to that brings sym in
        size_t a, b;               // the two angles (indices into angles_)
    };
    const std::vector<Angle> &angles_;
    const LatexPrinter &tex_;
    std::vector<Sum> sums_;
    GiNaC::exmap back_;  // each sum's symbol -> its expansion, for the proof
    // An angle's sine -> 2 index, its cosine -> 2 index + 1; the first of the
    // four sums of each pair of angles.
    std::map<GiNaC::ex, size_t, GiNaC::ex_is_less> trig_id_;
    std::map<std::pair<size_t, size_t>, size_t> first_sum_;
    GiNaC::ex shape(const GiNaC::ex &e, const GiNaC::lst &rates) const;
    GiNaC::ex contract(GiNaC::ex e) const;
    std::vector<size_t> candidates(const GiNaC::ex &e, size_t from) const;
    GiNaC::ex canonical_factors(const GiNaC::ex &f) const;
    size_t size(const GiNaC::ex &e) const;
};

#endif
