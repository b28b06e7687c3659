// test_allocators: an allocation that fails inside CLN or GMP throws
// std::bad_alloc once install_allocators() has run, for main() to report with
// the model file, instead of their default: a message and abort(). Each
// failure is real: the address space is limited to what the process has
// plus 64 MB, and the allocation asks for 1 GB.
#include "out_of_memory.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
extern "C" {  // cmocka 1.1's header declares C linkage only for MSVC
#include <cmocka.h>
}

#include <cln/malloc.h>
#include <cstdio>
#include <cstdlib>
#include <gmp.h>
#include <new>
#include <sys/resource.h>

namespace {

const size_t huge = size_t(1) << 30;

// Calls f under an address-space limit 64 MB above the current size; true if
// it threw std::bad_alloc.
template <class F>
bool throws_bad_alloc_when_limited(F f)
{
    long pages = 0;
    FILE *statm = std::fopen("/proc/self/statm", "r");
    assert_non_null(statm);
    assert_int_equal(std::fscanf(statm, "%ld", &pages), 1);
    std::fclose(statm);
    struct rlimit old, tight;
    assert_int_equal(getrlimit(RLIMIT_AS, &old), 0);
    tight = old;
    tight.rlim_cur = static_cast<rlim_t>(pages) * 4096 + (64 << 20);
    assert_int_equal(setrlimit(RLIMIT_AS, &tight), 0);
    bool threw = false;
    try {
        f();
    } catch (const std::bad_alloc &) {
        threw = true;
    }
    assert_int_equal(setrlimit(RLIMIT_AS, &old), 0);
    return threw;
}

void test_gmp_allocation_failure_throws(void **)
{
    mpz_t z;
    bool threw = throws_bad_alloc_when_limited([&] { mpz_init2(z, huge * 8); });
    assert_true(threw);
}

void test_cln_allocation_failure_throws(void **)
{
    bool threw = throws_bad_alloc_when_limited([] { std::free(cln::malloc_hook(huge)); });
    assert_true(threw);
}

}  // namespace

int main(void)
{
    // The sanitizers' allocator reserves terabytes of address space: no limit
    // on it leaves their runtime room to work.
    if (std::getenv("WS_SANITIZED")) {
        std::puts("skipped under the sanitizers");
        return 0;
    }
    install_allocators();
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_gmp_allocation_failure_throws),
        cmocka_unit_test(test_cln_allocation_failure_throws),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
