/* PC-sampling profiler (Cortex-M only, for bench/qemu): SysTick interrupts
 * every `period_ticks` SysTick ticks and records the interrupted PC. While it
 * runs, platform_counter() is not valid. Under -icount shift=0 on mps2 a tick
 * is 40 instructions, so the samples are evenly spaced in retired instructions. */
#ifndef MPSO_PORT_PROFILE_H
#define MPSO_PORT_PROFILE_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

void platform_profile_start(uint32_t* samples, size_t capacity, uint32_t period_ticks);
/* Stops sampling, restores the counter's SysTick set-up; returns the number of
 * samples taken (may exceed capacity: only the first `capacity` are stored). */
size_t platform_profile_stop(void);

#ifdef __cplusplus
}
#endif

#endif
