// emit_header.cpp: the header of the generated C: the scalar type, the
// sizes, the parameters struct, the name tables and every function's
// declaration with its doc, and each Jacobian's nonzero pattern.
#include "c_text.h"
#include "emit_parts.h"
#include "names.h"

#include <sstream>

using namespace GiNaC;

namespace {

void scalar_type(std::ostringstream &h, const std::string &P, const std::string &n)
{
    h << "/* The scalar type: double, or float when " << P << "_REAL_FLOAT is defined. */\n"
      << "#ifdef " << P << "_REAL_FLOAT\n"
      << "typedef float " << n << "_real;\n"
      << "#define " << P << "_LIT(x) x##f\n";
    for (const MathFunction &f : math_functions()) h << "#define " << P << "_" << upper(f.name) << " " << f.c_float << "\n";
    h << "#else\n"
      << "typedef double " << n << "_real;\n"
      << "#define " << P << "_LIT(x) x\n";
    for (const MathFunction &f : math_functions()) h << "#define " << P << "_" << upper(f.name) << " " << f.c_double << "\n";
    h << "#endif\n\n";
}

void sizes(std::ostringstream &h, const Model &m, const Mechanics &k, const Variant &v, const std::string &P)
{
    std::vector<std::string> nun, taun;
    for (auto &s : k.nu) nun.push_back(s.get_name());
    for (auto &s : k.tau) taun.push_back(s.get_name());
    h << "#define " << P << "_NQ " << k.nq() << "     /* q = [" << join(k.q_names, ", ") << "] */\n";
    h << "#define " << P << "_NNU " << k.nnu() << "    /* nu = [" << join(nun, ", ") << "], qdot = S nu */\n";
    h << "#define " << P << "_NTAU " << k.ntau() << "   /* tau = [" << join(taun, ", ") << "], inputs */\n";
    h << "#define " << P << "_NC " << k.nc() << "     /* rows of A: rolling rows, then no-slip rows */\n";
    h << "#define " << P << "_NX " << k.nq() + k.nnu() << "     /* state = [q; nu] */\n";
    if (v.params) h << "#define " << P << "_NPARAM " << m.params.size() << "\n";
    h << "#define " << P << "_NWHEEL " << m.wheels.size() << " /* wheels, in the model file's order */\n";
    h << "#define " << P << "_NCASTOR " << k.castor_q.size() << "  /* castor angles: q[3 .. 3 + NCASTOR) */\n";
    h << "#define " << P << "_NSTEER " << k.steer_q.size()
      << "  /* steering coordinates: q[3 + NCASTOR .. 3 + NCASTOR + NSTEER) */\n";
    h << "#define " << P << "_NSTEERABLE " << k.steering_angles.size() << "  /* steerable wheels: beta = ["
      << join(k.steerable_names, ", ") << "] */\n";
    h << "/* Campion's class (delta_m, delta_s): degrees of mobility and steerability. */\n";
    h << "#define " << P << "_DELTA_M " << k.delta_m << "\n";
    h << "#define " << P << "_DELTA_S " << k.delta_s << "\n\n";
}

// Constant data, not globals: each including file gets its own read-only copy.
void name_tables(std::ostringstream &h, const Model &m, const Mechanics &k, const Variant &v, const std::string &P)
{
    auto names = [&](const std::string &table, const std::string &size, const std::vector<std::string> &items) {
        if (items.empty()) return;  // C99 has no empty initialiser
        h << "static const char *const " << m.name << "_" << table << "[" << P << "_" << size << "] = {";
        for (size_t i = 0; i < items.size(); ++i) h << (i ? ", " : "") << "\"" << items[i] << "\"";
        h << "};\n";
    };
    std::vector<std::string> staten = k.q_names, taun, paramn;
    for (auto &s : k.nu) staten.push_back(s.get_name());
    for (auto &s : k.tau) taun.push_back(s.get_name());
    if (v.params)
        for (auto &p : m.params) paramn.push_back(p.name);
    h << "/* Names of the entries of the state" << (v.params ? ", the inputs and the parameters" : " and the inputs")
      << ", for logs and tools. */\n";
    names("state_names", "NX", staten);
    names("input_names", "NTAU", taun);
    names("param_names", "NPARAM", paramn);
}

// The entries of output `out` (cols wide) that are not literally zero: zero
// for every state and parameter vector, since the value is the derivation's
// exact expression.
std::vector<std::pair<size_t, size_t>> nonzeros(const FunctionSpec &f, const std::string &out, size_t cols)
{
    std::vector<std::pair<size_t, size_t>> nz;
    std::string lead = out + "[";
    for (auto &v : f.values)
        if (v.target.compare(0, lead.size(), lead) == 0 && !v.value.is_zero()) {
            size_t i = std::stoul(v.target.substr(lead.size()));
            nz.emplace_back(i / cols, i % cols);
        }
    return nz;
}

// A Jacobian's nonzero patterns, one per output, as macros: a count and an
// X-macro list, which a firmware expands into code or into its own table
// without the header defining any data.
void sparsity(std::ostringstream &h, const std::string &P, const FunctionSpec &f)
{
    std::vector<FunctionSpec::Output> outs = {{f.output, f.layout, f.rows, f.cols}};
    outs.insert(outs.end(), f.extra_outputs.begin(), f.extra_outputs.end());
    for (auto &o : outs) {
        std::string name = P + "_" + upper(f.name) + "_" + upper(o.name);
        std::vector<std::pair<size_t, size_t>> nz = nonzeros(f, o.name, o.cols);
        h << "/*   " << o.name << ": the (row, col) of its structural nonzeros, row-major; every other entry is 0 */\n";
        h << "#define " << name << "_NNZ " << nz.size() << "\n#define " << name << "_NZ(X)";
        for (size_t i = 0; i < nz.size(); ++i)
            h << (i % 10 ? " " : " \\\n    ") << "X(" << nz[i].first << ", " << nz[i].second << ")";
        h << "\n";
    }
}

void declarations(std::ostringstream &h, const Model &m, const std::vector<FunctionSpec> &fs, const Variant &v,
                  const std::string &P)
{
    for (auto &f : fs) {
        h << "/* " << wrapped(c_comment_text(f.doc), " * ") << "\n";
        for (auto &in : f.inputs) h << " *   in:  " << prefixed_sizes(in.layout, P) << "\n";
        std::vector<std::string> outs;
        if (!f.output.empty()) outs.push_back(prefixed_sizes(f.layout, P));
        for (auto &o : f.extra_outputs) outs.push_back(prefixed_sizes(o.layout, P));
        if (outs.empty()) outs.push_back("returns the energy in J");
        else for (auto &o : outs) o = "out: " + o;
        for (size_t i = 0; i < outs.size(); ++i) h << " *   " << outs[i] << (i + 1 == outs.size() ? " */\n" : "\n");
        if (!f.output.empty() && f.values.empty()) h << "/*   (this model has none: the function writes nothing) */\n";
        if (v.notes.count(f.name)) h << "/*   " << v.notes.at(f.name) << " */\n";
        h << signature(m, f, v) << ";\n";
        if (function_entry(f.name).jacobian) sparsity(h, P, f);
        h << "\n";
    }
}

// The derived parameters' function, with each field's definition.
void derive_doc(std::ostringstream &h, const Model &m)
{
    const std::string &n = m.name;
    h << "/* Recompute the derived fields of p from the others, in dependency order; call it\n"
      << " * after setting any field they read. " << n << "_params_default stores each default\n"
      << " * rounded once from its exact value, so this agrees with it to rounding. Derived:\n";
    for (size_t k : m.derive_order) h << " *   " << m.params[k].name << " = " << c_comment_text(m.params[k].text) << "\n";
    h << " */\nvoid " << n << "_derive_params(" << n << "_params *p);\n\n";
}

}  // namespace

std::string header(const Model &m, const Mechanics &k, const std::vector<FunctionSpec> &fs, const Variant &v)
{
    std::string P = upper(m.name), n = m.name;
    std::ostringstream h;
    h << provenance(m);
    h << v.intro;
    if (!m.references.source.empty()) h << "/* \"paper\" below: " << c_comment_text(m.references.source) << ". */\n";
    h << "#ifndef " << P << "_H\n#define " << P << "_H\n\n";
    scalar_type(h, P, n);
    sizes(h, m, k, v, P);
    h << v.extra;
    if (v.params) {
        h << "/* Model parameters, in the model file's order (SI units). */\n";
        h << "typedef struct " << n << "_params {\n";
        for (auto &p : m.params) h << "    " << n << "_real " << p.name << ";  /* [" << c_comment_text(p.unit) << "] " << c_comment_text(p.doc) << " */\n";
        h << "} " << n << "_params;\n\n";
    }
    name_tables(h, m, k, v, P);
    h << "\n#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n";
    if (v.params) {
        h << "/* Fill p with the model file's default parameter values. */\n";
        h << "void " << n << "_params_default(" << n << "_params *p);\n\n";
        if (!m.derive_order.empty()) derive_doc(h, m);
    }
    declarations(h, m, fs, v, P);
    h << "#ifdef __cplusplus\n}\n#endif\n\n#endif\n";
    return h.str();
}
