// wheelgen: robot model files -> equations of motion as standalone C.
//
//   wheelgen [-o DIR] [--bake] MODEL.toml...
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
#include "inertia.h"
#include "mechanics.h"
#include "model_file.h"
#include "output_files.h"

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <set>
#include <sys/stat.h>

namespace {

const char *usage =
    "usage: wheelgen [-o DIR] [--bake] MODEL.toml...\n"
    "  Derives each model's constrained and reduced dynamics and writes DIR/<name>.h,\n"
    "  <name>.c, <name>_model.c and <name>.md (default DIR: generated). All files or none.\n"
    "  -o DIR            output folder (must exist)\n"
    "  --bake            also write <name>_baked.h and <name>_baked.c: the functions with the\n"
    "                    default parameter values folded in, without a params argument\n"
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
};

Options parse_options(int argc, char **argv)
{
    Options o;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "-h" || a == "--help") {
            std::cout << usage;
            std::exit(0);
        } else if (a == "--bake") {
            if (o.bake) throw gen_error("wheelgen", "--bake given twice");
            o.bake = true;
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
    if (stat(o.dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) throw gen_error(o.dir, "output folder does not exist");
    return o;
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
    return "  baked " + m.name + "_baked: rhs " + std::to_string(rhs) + " ops (regular " + std::to_string(regular_rhs) +
           "), its " + std::to_string(baked.ops.size()) + " functions " + std::to_string(total) + " ops (regular " +
           std::to_string(regular_total) + ")\n";
}

}  // namespace

int main(int argc, char **argv)
{
    Options opt;
    try {
        opt = parse_options(argc, argv);
    } catch (const gen_error &e) {
        std::cerr << e.what() << "\n";
        return 2;
    }
    try {
        std::vector<OutputFile> files;
        std::set<std::string> names;
        std::string summary;
        for (auto &path : opt.models) {
            auto start = std::chrono::steady_clock::now();
            Model m = load_model(path);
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
            std::vector<FunctionSpec> fs = model_functions(m, k, &omitted);
            EmittedC c = emit_c(m, k, fs);
            std::string md = report_markdown(m, k, c, omitted);
            double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            std::string base = opt.dir + "/" + m.name;
            files.push_back({base + ".h", c.header});
            files.push_back({base + ".c", c.source});
            files.push_back({base + "_model.c", c.glue});
            files.push_back({base + ".md", md});
            summary += report_summary(m, k, c, seconds);
            if (opt.bake) {
                Baked baked = bake(m, k, fs);
                EmittedC b = emit_baked_c(m, baked.k, baked.fs, c.ops);
                files.push_back({base + "_baked.h", b.header});
                files.push_back({base + "_baked.c", b.source});
                summary += baked_summary(m, c, b);
            }
        }
        // A model named <other>_baked would be overwritten by other's baked files.
        if (opt.bake)
            for (auto &n : names)
                if (names.count(n + "_baked"))
                    throw gen_error("wheelgen", "--bake: model '" + n + "' would write " + n +
                                                    "_baked.h and .c, the files of model '" + n + "_baked'");
        write_all(files, opt.fail_after);
        std::cout << summary;
    } catch (const gen_error &e) {
        std::cerr << one_line(e.what()) << "\n";
        return 1;
    } catch (const std::exception &e) {
        // GiNaC and CLN report faults as standard exceptions: still one line, still 1.
        std::cerr << "wheelgen: " << one_line(e.what()) << "\n";
        return 1;
    }
    return 0;
}
