// wheelgen: robot model files -> equations of motion as standalone C.
//
//   wheelgen [-o DIR] [--bake] [--only FUNCS] MODEL.toml...
//
// The pipeline, one file per stage: model_file (TOML -> Model), mechanics
// (symbolic derivation), checks (symbolic proofs), functions (the API as
// data), cse + c_printer + emit_c (C text), emit_report (markdown), and
// output_files (all files or none). Errors are gen_error exceptions carrying
// FILE:LINE, caught here only.
#include "bake.h"
#include "checks.h"
#include "emit_c.h"
#include "emit_report.h"
#include "error.h"
#include "functions.h"
#include "glue_spec.h"
#include "inertia.h"
#include "join.h"
#include "mechanics.h"
#include "model_file.h"
#include "names.h"
#include "out_of_memory.h"
#include "output_files.h"
#include "sha256.h"
#include "singular_set.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <set>
#include <sys/stat.h>

namespace {

const char *usage =
    "usage: wheelgen [-o DIR] [--bake] [--only FUNCS] MODEL.toml...\n"
    "  Derives each model's constrained and reduced dynamics and writes DIR/<name>.h,\n"
    "  <name>.c, <name>_model.c and <name>.md (default DIR: generated). All files or none.\n"
    "  -o DIR            output folder (must exist)\n"
    "  --bake            also write <name>_baked.h and <name>_baked.c: the functions with the\n"
    "                    default parameter values folded in, without a params argument\n"
    "  --only FUNCS      derive and write only these functions (comma-separated names without\n"
    "                    the model prefix, e.g. rhs,reduced_mass,reduced_bias,input_map), the\n"
    "                    ones they call and params_default: <name>.h and <name>.c, standalone\n"
    "                    C99 as always, but no <name>_model.c and no <name>.md. With --bake,\n"
    "                    the baked files hold the same functions. The names:\n"
    "                    %FUNCTIONS%\n"
    "  --fail-after N    testing hook: fail as if writing output file N (0-based) failed\n";

// Errors are one line, whatever a library put in its message.
std::string one_line(std::string s)
{
    for (auto &c : s)
        if (c == '\n' || c == '\r') c = ' ';
    return s;
}

struct Options {
    std::string dir = "generated";
    std::vector<std::string> models;
    long fail_after = -1;
    bool bake = false;
    bool only = false;
    std::vector<std::string> only_names;  // as given, in order, each once
};

// Names, ", "-separated, on lines of at most 88 columns after the help's
// 20-column indent.
std::string name_lines(const std::vector<std::string> &names)
{
    std::string out, line;
    for (size_t i = 0; i < names.size(); ++i) {
        std::string item = names[i] + (i + 1 < names.size() ? "," : "");
        if (!line.empty() && line.size() + 1 + item.size() > 68) {
            out += line + "\n" + std::string(20, ' ');
            line.clear();
        }
        line += (line.empty() ? "" : " ") + item;
    }
    return out + line;
}

// --only's list: known names, none twice, none empty.
std::vector<std::string> only_list(const std::string &list)
{
    const std::vector<std::string> &known = function_names();
    std::vector<std::string> names;
    size_t start = 0;
    while (true) {
        size_t comma = list.find(',', start);
        std::string n = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        if (n.empty()) throw gen_error("wheelgen", "--only: empty function name in '" + list + "'");
        if (std::find(known.begin(), known.end(), n) == known.end())
            throw gen_error("wheelgen", "--only: unknown function '" + n + "' (the functions: " + join(known, ", ") + ")");
        if (std::find(names.begin(), names.end(), n) != names.end())
            throw gen_error("wheelgen", "--only: function '" + n + "' listed twice");
        names.push_back(n);
        if (comma == std::string::npos) return names;
        start = comma + 1;
    }
}

Options parse_options(int argc, char **argv)
{
    Options o;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "-h" || a == "--help") {
            std::string text = usage;
            text.replace(text.find("%FUNCTIONS%"), 11, name_lines(function_names()));
            std::cout << text;
            std::exit(0);
        } else if (a == "--bake") {
            if (o.bake) throw gen_error("wheelgen", "--bake given twice");
            o.bake = true;
        } else if (a == "--only") {
            if (o.only) throw gen_error("wheelgen", "--only given twice");
            if (i + 1 >= argc) throw gen_error("wheelgen", "option --only needs a value");
            o.only = true;
            o.only_names = only_list(argv[++i]);
        } else if (a == "-o" || a == "--fail-after") {
            if (i + 1 >= argc) throw gen_error("wheelgen", "option " + a + " needs a value");
            std::string v = argv[++i];
            if (a == "-o") {
                o.dir = v;
            } else {
                char *end;
                o.fail_after = std::strtol(v.c_str(), &end, 10);
                if (*end || v.empty() || o.fail_after < 0) throw gen_error("wheelgen", "--fail-after needs a count, not '" + v + "'");
            }
        } else if (!a.empty() && a[0] == '-') {
            throw gen_error("wheelgen", "unknown option '" + a + "' (see --help)");
        } else {
            o.models.push_back(a);
        }
    }
    if (o.models.empty()) throw gen_error("wheelgen", "no model file given (see --help)");
    struct stat st;
    if (stat(o.dir.c_str(), &st) != 0) throw gen_error(o.dir, "output folder does not exist");
    if (!S_ISDIR(st.st_mode)) throw gen_error(o.dir, "-o takes a folder, and this is not one");
    return o;
}

// The functions without a baked form, for a message: "f has", "f and g have".
std::string unbaked()
{
    std::vector<std::string> names;
    for (auto &e : function_registry())
        if (e.no_bake) names.push_back(e.name);
    return join(names, " and ") + (names.size() == 1 ? " has" : " have");
}

// The baked variant's counts beside the regular ones, over the functions it carries.
std::string baked_summary(const Model &m, const EmittedC &regular, const EmittedC &baked)
{
    size_t total = 0, regular_total = 0, rhs = 0, regular_rhs = 0;
    for (auto &[name, ops] : baked.ops) {
        total += ops.total();
        if (name == "rhs") rhs = ops.total();
        for (auto &[rname, rops] : regular.ops)
            if (rname == name) {
                regular_total += rops.total();
                if (name == "rhs") regular_rhs = rops.total();
            }
    }
    return "  baked " + m.name + baked_suffix + ": rhs " + std::to_string(rhs) + " ops (regular " + std::to_string(regular_rhs) +
           "), its " + std::to_string(baked.ops.size()) + " functions " + std::to_string(total) + " ops (regular " +
           std::to_string(regular_total) + ")\n";
}

// Throws if model m lacks a function --only asked for, with the reason its
// report would give.
void missing_functions(const Model &m, const std::vector<FunctionSpec> &fs, const std::vector<OmittedFunction> &omitted,
                       const std::vector<std::string> &wanted)
{
    for (auto &n : wanted) {
        bool have = false;
        for (auto &f : fs) have = have || f.name == n;
        if (have) continue;
        // Its own reason, or that of a function it is built on.
        std::string why = "the model does not get it";
        std::set<std::string> base = needed_for({n}).names;
        for (auto &o : omitted)
            if (o.name == n) why = o.reason;
            else if (base.count(o.name) && why.rfind("it is built on", 0) != 0)
                why = "it is built on " + o.name + ", which the model lacks: " + o.reason;
        throw gen_error(m.source, "--only: model '" + m.name + "' has no " + n + ": " + why);
    }
}

}  // namespace

int main(int argc, char **argv)
{
    install_allocators();
    Options opt;
    try {
        opt = parse_options(argc, argv);
    } catch (const gen_error &e) {
        std::cerr << e.what() << "\n";
        return 2;
    }
    std::string working_on = opt.dir;  // the model file, then the output folder: what an allocation failure names
    try {
        std::vector<OutputFile> files;
        std::set<std::string> names;
        std::string summary, warnings;
        for (auto &path : opt.models) {
            auto start = std::chrono::steady_clock::now();
            working_on = path;
            Model m = load_model(path);
            m.source_sha256 = file_sha256(path);
            if (!names.insert(m.name).second) throw gen_error(path, "a second model named '" + m.name + "'");
            Mechanics k = derive(m);
            check_mechanics(k, path);
            check_inertia(m, k);
            // Last, so that a misnamed copy gets its real errors first. The build
            // finds generated/<name>.* from models/<name>.toml.
            std::string file = path.substr(path.find_last_of('/') + 1);
            if (file != m.name + ".toml")
                throw gen_error(at_line(path, m.name_line), "name '" + m.name + "' differs from the file name '" + file +
                                                                "': the file must be " + m.name + ".toml");
            std::vector<OmittedFunction> omitted;
            std::set<std::string> only(opt.only_names.begin(), opt.only_names.end());
            std::vector<FunctionSpec> fs = model_functions(m, k, &omitted, opt.only ? &only : nullptr);
            if (opt.only) missing_functions(m, fs, omitted, opt.only_names);
            EmittedC c = emit_c(m, k, fs, opt.only ? &opt.only_names : nullptr);
            std::string md = opt.only ? "" : report_markdown(m, k, c, omitted);
            double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            std::string base = opt.dir + "/" + m.name;
            files.push_back({base + ".h", c.header});
            files.push_back({base + ".c", c.source});
            if (!opt.only) {
                files.push_back({base + "_model.c", c.glue});
                files.push_back({base + ".md", md});
            }
            summary += report_summary(m, k, c, seconds);
            for (const GiNaC::ex &condition : singular_conditions(k))
                warnings += "wheelgen: warning: " + path + ": the velocities stop spanning the admissible motions (S is singular) where " +
                            condition_text(condition) + " = 0\n";
            if (opt.bake) {
                Baked baked = bake(m, k, fs);
                if (baked.fs.empty())
                    throw gen_error("wheelgen", "--bake with --only " + join(opt.only_names, ",") +
                                                    ": no function to bake (" + unbaked() + " no baked form)");
                EmittedC b = emit_baked_c(m, baked.k, baked.fs, c.ops);
                files.push_back({base + baked_suffix + ".h", b.header});
                files.push_back({base + baked_suffix + ".c", b.source});
                summary += baked_summary(m, c, b);
            }
        }
        working_on = opt.dir;
        write_all(files, opt.fail_after);
        std::cout << summary;
        std::cerr << warnings;
    } catch (const gen_error &e) {
        std::cerr << one_line(e.what()) << "\n";
        return 1;
    } catch (const std::bad_alloc &) {
        std::cerr << "wheelgen: " << working_on << ": out of memory (an allocation failed: the process's memory limit is too low for this model)\n";
        return 1;
    } catch (const std::exception &e) {
        // GiNaC and CLN report faults as standard exceptions: still one line, still 1.
        std::cerr << "wheelgen: " << one_line(e.what()) << "\n";
        return 1;
    }
    return 0;
}
