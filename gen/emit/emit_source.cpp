// emit_source.cpp: the .c file of the generated C. Bodies are straight-line
// code: named const loads of the inputs the function uses, const
// temporaries from the CSE pass, then every output element.
#include "c_text.h"
#include "emit_parts.h"
#include "error.h"

#include <set>
#include <sstream>

using namespace GiNaC;

std::string signature(const Model &m, const FunctionSpec &f, const Variant &v)
{
    std::string real = m.name + "_real";
    std::vector<std::string> args;
    for (auto &in : f.inputs) args.push_back("const " + real + " " + in.name + "[]");
    if (v.params) args.push_back("const " + m.name + "_params *p");
    if (!f.output.empty()) args.push_back(real + " " + f.output + "[]");
    for (auto &o : f.extra_outputs) args.push_back(real + " " + o.name + "[]");
    return (f.output.empty() ? real : std::string("void")) + " " + m.name + "_" + f.name + "(" + join(args, ", ") + ")";
}

namespace {

// One function's body as it is printed: the text and its operations.
class BodyPrinter {
public:
    BodyPrinter(const Model &m, const Mechanics &k, const std::vector<FunctionSpec> &fs, const FunctionSpec &f,
                const CPrinter &pr, const Variant &v)
        : m_(m), k_(k), fs_(fs), f_(f), pr_(pr), v_(v), real_(m.name + "_real")
    {
    }
    std::string print(OpCount &ops);

private:
    const Model &m_;
    const Mechanics &k_;
    const std::vector<FunctionSpec> &fs_;
    const FunctionSpec &f_;
    const CPrinter &pr_;
    const Variant &v_;
    std::string real_;
    std::ostringstream os_;
    OpCount ops_;

    std::set<std::string> passed_inputs() const;
    std::set<std::string> used_symbols(const std::vector<Assignment> &all) const;
    void loads(const std::set<std::string> &used, const std::set<std::string> &passed);
    void calls();
    void sines_and_cosines(const std::set<std::string> &used);
    void outputs(const Block &block);
};

// The inputs handed on to a called function; each must be one of ours.
std::set<std::string> BodyPrinter::passed_inputs() const
{
    std::set<std::string> passed;
    for (auto &c : f_.calls)
        for (auto &in : find_function(fs_, c.function).inputs) {
            bool ours = false;
            for (auto &mine : f_.inputs) ours = ours || mine.name == in.name;
            if (!ours) throw std::logic_error(f_.name + " calls " + c.function + " without its input " + in.name);
            passed.insert(in.name);
        }
    return passed;
}

// A radical needs what its square reads; a sine or cosine needs its angle loaded.
std::set<std::string> BodyPrinter::used_symbols(const std::vector<Assignment> &all) const
{
    std::set<std::string> used;
    SymbolNames collect(used);
    for (auto &v : all) collect(v.value);
    for (auto &a : k_.angles)
        if (a.is_radical() && used.count(a.s.get_name())) collect(a.square);
    for (auto &a : k_.angles)
        if (!a.is_radical() && (used.count(a.s.get_name()) || used.count(a.c.get_name()))) used.insert(k_.q_names[a.index]);
    return used;
}

void BodyPrinter::loads(const std::set<std::string> &used, const std::set<std::string> &passed)
{
    for (auto &in : f_.inputs) {
        bool any = false;
        for (size_t i = 0; i < in.symbols.size(); ++i)
            if (used.count(in.symbols[i].get_name())) {
                os_ << "    const " << real_ << " " << in.symbols[i].get_name() << " = " << in.name << "[" << i << "];\n";
                any = true;
            }
        if (!any && !passed.count(in.name)) os_ << "    (void)" << in.name << ";\n";
    }
    bool any_param = false;
    for (auto &p : m_.params)
        if (used.count(p.name)) {
            os_ << "    const " << real_ << " " << p.name << " = p->" << p.name << ";\n";
            any_param = true;
        }
    if (v_.params && !any_param && f_.calls.empty()) os_ << "    (void)p;\n";
    if (!f_.output.empty() && f_.values.empty()) os_ << "    (void)" << f_.output << ";\n";
}

void BodyPrinter::calls()
{
    for (auto &c : f_.calls) {
        const FunctionSpec &callee = find_function(fs_, c.function);
        std::vector<std::string> args;
        for (auto &in : callee.inputs) args.push_back(in.name);
        if (v_.params) args.push_back("p");
        args.push_back(callee.output);
        os_ << "    " << real_ << " " << callee.output << "[" << prefixed_sizes(c.size, pr_.prefix) << "];\n";
        os_ << "    " << m_.name << "_" << callee.name << "(" << join(args, ", ") << ");\n";
        ops_.call++;
    }
}

void BodyPrinter::sines_and_cosines(const std::set<std::string> &used)
{
    for (auto &a : k_.angles) {
        if (a.is_radical()) continue;
        const std::string &angle = k_.q_names[a.index];
        if (used.count(a.s.get_name())) {
            os_ << "    const " << real_ << " " << a.s.get_name() << " = " << pr_.prefix << "_SIN(" << angle << ");\n";
            ops_.call++;
        }
        if (used.count(a.c.get_name())) {
            os_ << "    const " << real_ << " " << a.c.get_name() << " = " << pr_.prefix << "_COS(" << angle << ");\n";
            ops_.call++;
        }
    }
    for (auto &a : k_.angles)
        if (a.is_radical() && used.count(a.s.get_name())) {
            os_ << "    const " << real_ << " " << a.s.get_name() << " = " << pr_.prefix << "_SQRT(" << pr_.print(a.square, ops_)
                << ");\n";
            ops_.call++;
        }
}

// Without locals every temporary comes first; with them each comes just
// before the first output or local that reads it, since it may read a local
// defined earlier.
void BodyPrinter::outputs(const Block &block)
{
    DefinedPowers defined;
    CPrinter named{pr_.prefix, &block.names, &defined};
    size_t next = 0;
    auto temps_until = [&](size_t end) {
        for (; next < end; ++next) {
            const auto &t = block.temps[next];
            os_ << "    const " << real_ << " " << t.first << " = " << named.define(t.second, ops_) << ";\n";
            defined.add(t.second, t.first);
        }
    };
    if (f_.locals.empty()) temps_until(block.temps.size());
    for (size_t i = 0; i < block.outputs.size(); ++i) {
        const auto &[target, value] = block.outputs[i];
        temps_until(block.temps_end[i]);
        if (i < f_.locals.size())
            os_ << "    const " << real_ << " " << target << " = " << named.print(value, ops_) << ";\n";
        else if (target == "return")
            os_ << "    return " << named.print(value, ops_) << ";\n";
        else
            os_ << "    " << target << " = " << named.print(value, ops_) << ";\n";
    }
}

std::string BodyPrinter::print(OpCount &ops)
{
    std::set<std::string> passed = passed_inputs();
    // Locals first: each is an output of the CSE block like the others.
    std::vector<Assignment> all = f_.locals;
    all.insert(all.end(), f_.values.begin(), f_.values.end());
    Block block;
    eliminate_common(all, block);
    std::set<std::string> used = used_symbols(all);
    loads(used, passed);
    calls();
    sines_and_cosines(used);
    outputs(block);
    ops = ops_;
    return os_.str();
}

// The derived fields from the base ones: every parameter read into a local,
// the derived ones computed in dependency order, then stored.
void derive_params(std::ostringstream &s, const Model &m, const CPrinter &pr)
{
    const std::string real = m.name + "_real";
    s << "\nvoid " << m.name << "_derive_params(" << m.name << "_params *p)\n{\n";
    std::set<std::string> used;
    SymbolNames collect(used);
    for (size_t k : m.derive_order) collect(m.params[k].definition);
    for (auto &p : m.params)
        if (used.count(p.name) && !p.derived()) s << "    const " << real << " " << p.name << " = p->" << p.name << ";\n";
    for (size_t k : m.derive_order) {
        OpCount ignored;
        const Parameter &p = m.params[k];
        s << "    const " << real << " " << p.name << " = " << pr.print(p.definition, ignored) << ";  /* "
          << c_comment_text(p.text) << " */\n";
    }
    for (size_t k : m.derive_order) s << "    p->" << m.params[k].name << " = " << m.params[k].name << ";\n";
    s << "}\n";
}

}  // namespace

std::string source(const Model &m, const Mechanics &k, const std::vector<FunctionSpec> &fs, const Variant &v,
                   std::vector<std::pair<std::string, OpCount>> &ops)
{
    CPrinter pr{upper(m.name)};
    std::ostringstream s;
    s << provenance(m);
    s << "/* " << m.name << ".c: see " << m.name << ".h for what each function computes and its array layouts. */\n";
    s << "#include <math.h>\n\n#include \"" << m.name << ".h\"\n";
    if (v.params) {
        s << "\nvoid " << m.name << "_params_default(" << m.name << "_params *p)\n{\n";
        for (auto &p : m.params) {
            s << "    p->" << p.name << " = " << pr.literal(p.value) << ";";
            if (!is_a<numeric>(p.definition)) s << "  /* " << c_comment_text(p.text) << " */";
            s << "\n";
        }
        s << "}\n";
        if (!m.derive_order.empty()) derive_params(s, m, pr);
    }
    try {
        for (auto &f : fs) {
            OpCount count;
            std::string body = BodyPrinter(m, k, fs, f, pr, v).print(count);
            s << "\n" << signature(m, f, v) << "\n{\n" << body << "}\n";
            ops.emplace_back(f.name, count);
        }
    } catch (const std::runtime_error &err) {
        throw gen_error(m.source, err.what());
    }
    return s.str();
}
