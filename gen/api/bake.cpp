// bake.cpp: folding the default parameter values into the functions.
//
// Each default is the double that <name>_params_default stores, taken as the
// exact rational it is. Every subexpression of parameters alone, and every
// local that holds one, is evaluated exactly, so that what cancels in exact
// arithmetic cancels exactly; only the numbers are rounded, to CLN floats of
// FOLD_DIGITS digits, and the printer rounds each once more to a literal. The
// regular code evaluates the same subexpressions at run time, in several
// roundings and another order.
#include "bake.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

using namespace GiNaC;

namespace {

// Far beyond a double's 17 digits, so that the one rounding that counts is
// the printer's.
const int FOLD_DIGITS = 40;

// The exact value of a double: its 53-bit mantissa times a power of two.
numeric exact(double v)
{
    int e = 0;
    double f = std::frexp(v, &e);  // v = f 2^e, 0.5 <= |f| < 1
    numeric mant(static_cast<long>(std::ldexp(f, 53)));
    return mant * pow(numeric(2), numeric(e - 53));
}

// Every symbol of e, by name: the locals' own symbols are known only by the
// names their assignments carry.
void collect(const ex &e, std::map<std::string, ex> &syms)
{
    if (is_a<symbol>(e)) syms.emplace(ex_to<symbol>(e).get_name(), e);
    for (size_t i = 0; i < e.nops(); ++i) collect(e.op(i), syms);
}

// True when e holds no symbol outside `at`.
bool is_constant(const ex &e, const exmap &at)
{
    if (is_a<symbol>(e)) return at.count(e) > 0;
    for (size_t i = 0; i < e.nops(); ++i)
        if (!is_constant(e.op(i), at)) return false;
    return true;
}

// Each largest subexpression of parameters alone becomes its exact value,
// rounded to a FOLD_DIGITS-digit float unless it is an integer; the
// expression is rebuilt around these numbers, which merges the numbers of
// one product or of like terms.
struct Folder : map_function {
    const exmap &at;
    explicit Folder(const exmap &a) : at(a) {}
    ex operator()(const ex &e) override
    {
        if (is_a<numeric>(e)) return e;
        if (!is_constant(e, at)) return e.map(*this);
        ex v = e.subs(at);
        if (is_a<numeric>(v) && ex_to<numeric>(v).is_integer()) return v;
        return v.evalf();
    }
};

// The numeric coefficient of a term of a sum.
numeric coefficient(const ex &term)
{
    if (is_a<numeric>(term)) return ex_to<numeric>(term);
    if (is_a<mul>(term) && is_a<numeric>(term.op(term.nops() - 1))) return ex_to<numeric>(term.op(term.nops() - 1));
    return 1;
}

// Merging like terms whose exact coefficients cancel leaves a residue of the
// folding's rounding, some 10^-FOLD_DIGITS of the merged numbers: a term whose
// coefficient is below 10^(RESIDUE - FOLD_DIGITS) of the largest in its sum is
// such a residue (a real coefficient that small would not move a double sum
// of its siblings either), and is dropped rather than printed as a literal
// that a float build would flush to zero.
const int RESIDUE = 10;

struct Residues : map_function {
    ex operator()(const ex &e) override
    {
        ex r = e.map(*this);
        if (!is_a<add>(r)) return r;
        numeric largest = 0;
        for (size_t i = 0; i < r.nops(); ++i) largest = std::max(largest, abs(coefficient(r.op(i))));
        numeric floor = largest * pow(numeric(10), numeric(RESIDUE - FOLD_DIGITS));
        ex kept = 0;
        for (size_t i = 0; i < r.nops(); ++i)
            if (abs(coefficient(r.op(i))) >= floor) kept += r.op(i);
        return kept;
    }
};

ex fold(const ex &e, const exmap &at)
{
    Folder f(at);
    Residues g;
    return g(f(e));
}

}  // namespace

Baked bake(const Model &m, const Mechanics &k, const std::vector<FunctionSpec> &fs)
{
    long saved = Digits;
    Digits = FOLD_DIGITS;
    Baked out{k, {}};
    try {
        exmap at;
        for (auto &p : m.params) at[p.sym] = exact(p.value);
        for (auto &a : out.k.angles) {
            if (!a.is_radical()) continue;
            // A radical of parameters alone is a parameter like the others.
            if (is_constant(a.square, at)) at[a.s] = sqrt(a.square.subs(at));
            else a.square = fold(a.square, at);
        }
        for (const FunctionSpec &f : fs) {
            if (function_entry(f.name).no_bake) continue;
            FunctionSpec b = f;
            std::map<std::string, ex> syms;
            for (auto &l : f.locals) collect(l.value, syms);
            for (auto &v : f.values) collect(v.value, syms);
            // Grows by the locals of parameters alone, with their exact values,
            // so that what cancels between such locals still cancels exactly.
            exmap known = at;
            b.locals.clear();
            for (auto &l : f.locals) {
                if (is_constant(l.value, known)) {
                    auto it = syms.find(l.target);
                    if (it != syms.end()) known[it->second] = l.value.subs(known);  // else nothing reads it
                    continue;
                }
                b.locals.push_back({l.target, fold(l.value, known)});
            }
            for (auto &v : b.values) v.value = fold(v.value, known);
            out.fs.push_back(b);
        }
    } catch (...) {
        Digits = saved;
        throw;
    }
    Digits = saved;
    return out;
}
