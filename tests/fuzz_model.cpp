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
#include <cstdlib>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    // The derivation's cost grows with the number of wheels; a larger file
    // adds nothing the loader's own tests do not cover and only slows the run.
    if (size > 8192) return 0;
    // The input's file has no name from the start: made, unlinked at once and
    // read through /proc/self/fd, so that nothing is left in TMPDIR even when
    // libFuzzer's timeout, crash or OOM handler ends the process without
    // unwinding (a name removed on return would survive those).
    static int fd = -1;
    static std::string path;
    if (fd < 0) {
        const char *dir = std::getenv("TMPDIR");
        std::string name = std::string(dir && *dir ? dir : "/tmp") + "/wheelgen-fuzz-XXXXXX";
        fd = mkstemp(&name[0]);
        if (fd < 0) return 0;
        unlink(name.c_str());
        path = "/proc/self/fd/" + std::to_string(fd);
    }
    if (ftruncate(fd, 0) != 0 || pwrite(fd, data, size, 0) != static_cast<ssize_t>(size)) return 0;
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
