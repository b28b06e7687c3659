// out_of_memory.cpp: see out_of_memory.h.
#include "out_of_memory.h"

#include <cln/malloc.h>
#include <cstdlib>
#include <gmp.h>
#include <new>

namespace {

// A throw from GMP's C frames unwinds: Debian builds them with unwind tables
// (the amd64 default), and the assembly kernels it runs through never allocate.
void *checked_malloc(size_t n)
{
    void *p = std::malloc(n);
    if (!p && n) throw std::bad_alloc();
    return p;
}

void *gmp_realloc(void *p, size_t, size_t n)
{
    void *q = std::realloc(p, n);
    if (!q && n) throw std::bad_alloc();
    return q;
}

void gmp_free(void *p, size_t) { std::free(p); }

}  // namespace

void install_allocators()
{
    cln::malloc_hook = checked_malloc;
    cln::free_hook = std::free;
    mp_set_memory_functions(checked_malloc, gmp_realloc, gmp_free);
}
