/* startup.c: the bare-metal start of the Cortex-M4 test program (QEMU's
 * mps2-an386): the vector table, and a reset handler that enables the FPU
 * before any float code runs, copies .data, clears .bss, opens the
 * semihosting streams and runs main. */
#include <stdlib.h>

extern unsigned long _sidata, _sdata, _edata, _sbss, _ebss, _estack;
extern void initialise_monitor_handles(void);
extern int main(void);

void reset_handler(void);
void fault_handler(void);

/* Word 0 is the initial stack pointer, word 1 the reset handler; the faults
 * (NMI, hard, memory, bus, usage) stop the program, and the test times out. */
__attribute__((section(".isr_vector"), used)) static void (*const vectors[8])(void) = {
    (void (*)(void))&_estack, reset_handler, fault_handler, fault_handler,
    fault_handler,            fault_handler, fault_handler, 0,
};

void fault_handler(void)
{
    for (;;) {
    }
}

void reset_handler(void)
{
    /* CPACR: full access to coprocessors 10 and 11, the FPU. */
    *(volatile unsigned long *)0xE000ED88UL |= 0xFUL << 20;
    __asm volatile("dsb\n\tisb" ::: "memory");
    unsigned long *src = &_sidata, *dst = &_sdata;
    while (dst < &_edata) *dst++ = *src++;
    for (dst = &_sbss; dst < &_ebss;) *dst++ = 0;
    initialise_monitor_handles();
    exit(main());
}

/* newlib's __libc_init_array and __libc_fini_array call these. */
void _init(void) {}
void _fini(void) {}
