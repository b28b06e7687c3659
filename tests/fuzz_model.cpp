// fuzz_model: libFuzzer harness for wheelgen's front end. Each input is a
// model file; it goes through the loader, the derivation, its symbolic checks,
// the inertia check and the C emitter. Every refusal must be a gen_error (or a library
// exception that main() would turn into one line); anything else, a crash,
// a hang or a sanitizer report, is a bug.
#include "checks.h"
#include "emit_c.h"
#include "error.h"
#include "functions.h"
#include "inertia.h"
#include "mechanics.h"
#include "model_file.h"

#include <cstdint>
#include <cstdio>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    // The derivation's cost grows with the number of wheels; a larger file
    // adds nothing the loader's own tests do not cover and only slows the run.
    if (size > 8192) return 0;
    static const std::string path = "/tmp/wheelgen-fuzz-" + std::to_string(getpid()) + ".toml";
    FILE *f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    std::fwrite(data, 1, size, f);
    std::fclose(f);
    // Each input's file goes with it, on every return: a run leaves nothing
    // in /tmp (a crash input is saved by libFuzzer itself).
    struct Remove {
        const std::string &p;
        ~Remove() { unlink(p.c_str()); }
    } remove{path};
    try {
        Model m = load_model(path);
        if (m.wheels.size() > 5) return 0;
        Mechanics k = derive(m);
        check_mechanics(k, path);
        check_inertia(m, k);
        emit_c(m, k, model_functions(m, k));
    } catch (const gen_error &) {
    } catch (const std::exception &) {
    }
    return 0;
}
