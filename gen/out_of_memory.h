// out_of_memory.h: an allocation failure anywhere in wheelgen, GiNaC, CLN or
// GMP becomes std::bad_alloc, which main() reports in one line naming the
// model file (exit 1). By default CLN and GMP print their own message and
// abort the process instead (SIGABRT, no file named).
#ifndef GEN_OUT_OF_MEMORY_H
#define GEN_OUT_OF_MEMORY_H

// Installs CLN's and GMP's allocation functions; once, before any number is made.
void install_allocators();

#endif
