/* The whole platform interface of the project's programs (tests, firmware,
 * benchmarks): set up, write text, read a counter, measure the stack, exit.
 * One implementation per platform in port/<platform>/; nothing in core/
 * includes this header. C and C++. */
#ifndef MPSO_PORT_PLATFORM_H
#define MPSO_PORT_PLATFORM_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Clocks, FPU and counters; call once before anything else. On Cortex-M the
 * start-up code has already enabled the FPU and set up memory. */
void platform_setup(void);

/* Writes a NUL-terminated string to the console (semihosting or stdout). */
void platform_write(const char* text);

/* A monotonic counter: retired instructions on Cortex-M under qemu with
 * -icount shift=0 (SysTick based, resolution one SysTick period), nanoseconds
 * of CLOCK_MONOTONIC on Linux. platform_counter_unit() names the unit. */
uint64_t platform_counter(void);
const char* platform_counter_unit(void);

/* Stack painting: platform_stack_paint() fills the free stack below the
 * caller's frame with a canary; platform_stack_used() then returns the bytes
 * of it overwritten since (the high-water mark of everything called after the
 * paint). Both are no-ops returning 0 where unsupported (Linux). */
void platform_stack_paint(void);
size_t platform_stack_used(void);

/* Ends the program with `status` as its exit code (0 = success). */
void platform_exit(int status)
#if defined(__GNUC__)
    __attribute__((noreturn))
#endif
    ;

#ifdef __cplusplus
}
#endif

#endif /* MPSO_PORT_PLATFORM_H */
