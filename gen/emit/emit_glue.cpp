// emit_glue.cpp: generated/<name>_model.c, the runtime glue. It prints the
// glue spec (glue_spec.h) and one adapter per generated function; it
// computes nothing of its own.
#include "c_text.h"
#include "drivetrain.h"
#include "emit_parts.h"
#include "expression.h"
#include "glue_spec.h"

#include <sstream>

using namespace GiNaC;

namespace {

void unpack_and_defaults(std::ostringstream &g, const Model &m)
{
    const std::string &n = m.name;
    g << "static void unpack(const double v[], " << n << "_params *p)\n{\n";
    for (size_t i = 0; i < m.params.size(); ++i) g << "    p->" << m.params[i].name << " = v[" << i << "];\n";
    g << "}\n\n";
    g << "static void params_default(double v[])\n{\n    " << n << "_params p;\n    " << n << "_params_default(&p);\n";
    for (size_t i = 0; i < m.params.size(); ++i) g << "    v[" << i << "] = p." << m.params[i].name << ";\n";
    g << "}\n\n";
    if (m.derive_order.empty()) return;
    g << "static void derive_params(double v[])\n{\n    " << n << "_params p;\n    unpack(v, &p);\n    " << n
      << "_derive_params(&p);\n";
    for (size_t k : m.derive_order) g << "    v[" << k << "] = p." << m.params[k].name << ";\n";
    g << "}\n\n";
}

// A static function of the flat parameter vector v that sets out[i] to
// values[i]: it loads the parameters the values read. `unused` is what an
// empty list leaves unread.
void parameter_function(std::ostringstream &g, const Model &m, const CPrinter &pr, const std::string &head,
                        const std::string &out, const std::vector<ex> &values, const std::vector<std::string> &unused)
{
    g << head << "\n{\n";
    std::set<std::string> used;
    SymbolNames collect(used);
    for (auto &e : values) collect(e);
    bool any = false;
    for (size_t i = 0; i < m.params.size(); ++i)
        if (used.count(m.params[i].name)) {
            g << "    const double " << m.params[i].name << " = v[" << i << "];\n";
            any = true;
        }
    if (!any) g << "    (void)v;\n";
    if (values.empty())
        for (auto &u : unused) g << "    (void)" << u << ";\n";
    for (size_t i = 0; i < values.size(); ++i) {
        OpCount ignored;
        g << "    " << out << "[" << i << "] = " << pr.print(values[i], ignored) << ";\n";
    }
    g << "}\n\n";
}

// One adapter per function of the header, from the same list: a function
// that wheel_model.h lacks, or declares with another type, fails to compile.
void adapters(std::ostringstream &g, const Model &m, const std::vector<FunctionSpec> &fs)
{
    for (auto &f : fs) {
        std::vector<std::string> args, call;
        for (auto &in : f.inputs) {
            args.push_back("const double " + in.name + "[]");
            call.push_back(in.name);
        }
        args.push_back("const double v[]");
        call.push_back("&p");
        if (!f.output.empty()) {
            args.push_back("double " + f.output + "[]");
            call.push_back(f.output);
        }
        for (auto &o : f.extra_outputs) {
            args.push_back("double " + o.name + "[]");
            call.push_back(o.name);
        }
        bool returns = f.output.empty();
        g << "static " << (returns ? "double " : "void ") << f.name << "(" << join(args, ", ") << ")\n{\n"
          << "    " << m.name << "_params p;\n    unpack(v, &p);\n    " << (returns ? "return " : "") << m.name << "_"
          << f.name << "(" << join(call, ", ") << ");\n}\n\n";
    }
}

void strings(std::ostringstream &g, const std::string &var, const std::vector<std::string> &items)
{
    g << "static const char *const " << var << "[] = {";
    for (size_t i = 0; i < items.size(); ++i) g << (i ? ", " : "") << "\"" << items[i] << "\"";
    g << "};\n";
}

// C99 forbids empty initialisers: an empty list gets one unused 0.
template <typename T>
void ints(std::ostringstream &g, const std::string &var, const std::vector<T> &items)
{
    g << "static const int " << var << "[] = {";
    for (size_t i = 0; i < items.size(); ++i) g << (i ? ", " : "") << items[i];
    if (items.empty()) g << "0";
    g << "};\n";
}

bool has_limits(const Model &m)
{
    for (auto &s : m.steering)
        if (s.limit > 0) return true;
    for (auto &w : m.wheels)
        if (w.type == WheelType::Castor && w.beta_lo <= w.beta_hi) return true;
    return false;
}

void doubles(std::ostringstream &g, const std::string &var, const std::vector<double> &items)
{
    g << "static const double " << var << "[] = {";
    for (size_t i = 0; i < items.size(); ++i) g << (i ? ", " : "") << shortest_decimal(items[i]);
    if (items.empty()) g << "0";
    g << "};\n";
}

// Tables only some models have: a model without derived parameters or limits
// leaves their descriptor fields NULL, and its glue is what it was.
void optional_tables(std::ostringstream &g, const Model &m)
{
    if (!m.derive_order.empty()) {
        std::vector<std::string> expr, from;
        for (auto &p : m.params) {
            expr.push_back(p.derived() ? c_string_body(p.text) : "");
            from.push_back(p.derived() ? join(p.from, ", ") : "");
        }
        strings(g, "param_expr", expr);
        strings(g, "param_from", from);
    }
    if (!has_limits(m)) return;
    std::vector<double> limit, range;
    for (auto &s : m.steering) limit.push_back(s.limit);
    for (auto &w : m.wheels)
        if (w.type == WheelType::Castor) {
            range.push_back(w.beta_lo);
            range.push_back(w.beta_hi);
        }
    doubles(g, "steer_limit", limit);
    doubles(g, "castor_range", range);
}

void tables(std::ostringstream &g, const Model &m, const Mechanics &k, const GlueSpec &spec)
{
    std::vector<std::string> nun, taun, pn, pu, pd, cw, ct, wn;
    for (auto &s : k.nu) nun.push_back(s.get_name());
    for (auto &s : k.tau) taun.push_back(s.get_name());
    for (auto &p : m.params) {
        pn.push_back(p.name);
        pu.push_back(c_string_body(p.unit));
        pd.push_back(c_string_body(p.doc));
    }
    for (auto &c : m.checks) {
        cw.push_back(c_string_body(c.what));
        ct.push_back(c_string_body(c.text));
    }
    for (auto &w : m.wheels) wn.push_back(c_string_body(w.name));
    strings(g, "q_names", k.q_names);
    strings(g, "nu_names", nun);
    strings(g, "tau_names", taun);
    strings(g, "param_names", pn);
    strings(g, "param_units", pu);
    strings(g, "param_docs", pd);
    // C99 forbids empty initialisers: a model without checks gets one unused entry.
    strings(g, "check_what", cw.empty() ? std::vector<std::string>{""} : cw);
    strings(g, "check_text", ct.empty() ? std::vector<std::string>{""} : ct);
    if (spec.nu_body) {
        g << "static const double nu_body[] = {";
        for (size_t i = 0; i < spec.nu_body->size(); ++i) g << (i ? ", " : "") << shortest_decimal((*spec.nu_body)[i]);
        g << "};\n";
    }
    ints(g, "driven_q", k.driven_q);
    ints(g, "castor_q", k.castor_q);
    ints(g, "check_bound", spec.check_bound);
    ints(g, "steer_q", k.steer_q);
    strings(g, "wheel_names", wn);
    ints(g, "wheel_type", spec.wheel_type);
    ints(g, "wheel_steer_q1", spec.wheel_steer_q1);
    ints(g, "wheel_steerable1", spec.wheel_steerable1);
    optional_tables(g, m);
    if (!spec.singular_text.empty()) {
        std::vector<std::string> st;
        for (auto &t : spec.singular_text) st.push_back(c_string_body(t));
        strings(g, "singular_text", st);
    }
    if (has_drivetrain(m)) {
        std::vector<std::string> units;
        for (size_t j = 0; j < k.ntau(); ++j) units.push_back(input_motor(m, k, j) ? "V" : "N m");
        strings(g, "tau_units", units);
    }
}

void descriptor(std::ostringstream &g, const Model &m, const Mechanics &k, const std::vector<FunctionSpec> &fs,
                const GlueSpec &spec)
{
    const std::string &n = m.name;
    g << "\nconst ws_model " << n << "_model = {\n"
      << "    .name = \"" << n << "\",\n    .source = \"" << basename_of(m.source) << "\",\n"
      << "    .nq = " << k.nq() << ",\n    .nnu = " << k.nnu() << ",\n    .ntau = " << k.ntau() << ",\n    .nc = " << k.nc()
      << ",\n    .nparam = " << m.params.size() << ",\n    .ncastor = " << k.castor_q.size() << ",\n    .nwheel = " << m.wheels.size()
      << ",\n    .nsteer = " << k.steer_q.size() << ",\n    .nsteerable = " << k.steering_angles.size() << ",\n";
    for (const char *field : {"q_names", "nu_names", "tau_names", "param_names", "param_units", "driven_q",
                              "castor_q", "steer_q", "param_docs", "check_what", "check_text", "check_bound", "check_values",
                              "params_default", "castor_trail"})
        g << "    ." << field << " = " << field << ",\n";
    g << "    .nu_body = " << (spec.nu_body ? "nu_body" : "0") << ",\n";
    g << "    .reduced_mass_constant = " << spec.reduced_mass_constant
      << ",\n    .input_map_constant = " << spec.input_map_constant << ",\n";
    g << "    .mobility_degree = " << k.delta_m << ",\n    .steer_degree = " << k.delta_s << ",\n    .ncheck = " << m.checks.size() << ",\n";
    for (auto &f : fs) g << "    ." << f.name << " = " << f.name << ",\n";
    for (const char *field : {"wheel_names", "wheel_type", "wheel_steer_q1", "wheel_steerable1", "wheel_geometry"})
        g << "    ." << field << " = " << field << ",\n";
    if (!m.derive_order.empty())
        for (const char *field : {"param_expr", "param_from", "derive_params"}) g << "    ." << field << " = " << field << ",\n";
    if (has_limits(m))
        for (const char *field : {"steer_limit", "castor_range"}) g << "    ." << field << " = " << field << ",\n";
    // Only a model with a singular set names one: the others' glue is unchanged.
    if (!spec.singular_text.empty())
        g << "    .nsingular = " << spec.singular_text.size() << ",\n    .singular_text = singular_text,\n"
          << "    .singular_values = singular_values,\n";
    if (has_drivetrain(m)) g << "    .tau_units = tau_units,\n";
    g << "};\n";
}

}  // namespace

std::string glue(const Model &m, const Mechanics &k, const std::vector<FunctionSpec> &fs, const CPrinter &pr)
{
    std::string n = m.name, P = upper(n);
    GlueSpec spec = glue_spec(m, k);
    std::ostringstream g;
    g << provenance(m);
    g << "/* " << n << "_model.c: connects the generated " << n << " equations to the wheelsim runtime\n"
      << " * (runtime/model/wheel_model.h): names, sizes, defaults and adapters from the runtime's\n"
      << " * flat parameter vector to " << n << "_params. */\n";
    g << "#include <math.h>\n\n#include \"" << n << ".h\"\n#include \"wheel_model.h\"\n\n";
    g << "#ifdef " << P << "_REAL_FLOAT\n#error \"the runtime glue needs the double build of " << n << "\"\n#endif\n\n";
    unpack_and_defaults(g, m);
    parameter_function(g, m, pr, "static void castor_trail(const double v[], const double twist[], double beta[])", "beta",
                       spec.castor_trail, {"twist", "beta"});
    // The checked model quantities at a parameter vector, in m.checks' order.
    std::vector<ex> checks;
    for (auto &c : m.checks) checks.push_back(c.value);
    parameter_function(g, m, pr, "static void check_values(const double v[], double out[])", "out", checks, {"out"});
    parameter_function(g, m, pr, "static void wheel_geometry(const double v[], double out[])", "out", spec.wheel_geometry, {});
    if (!spec.singular_value.empty())
        parameter_function(g, m, pr, "static void singular_values(const double v[], const double q[], double out[])", "out",
                           spec.singular_value, {});
    adapters(g, m, fs);
    tables(g, m, k, spec);
    descriptor(g, m, k, fs, spec);
    return g.str();
}
