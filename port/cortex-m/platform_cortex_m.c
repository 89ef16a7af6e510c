/* Platform interface on Cortex-M under qemu: semihosting console, SysTick
 * instruction counter, painted stack. */
#include <stddef.h>
#include <stdint.h>

#include "mpso_port/platform.h"
#include "mpso_port/profile.h"
#include "semihosting.h"

#ifndef MPSO_PORT_SYSCLK_HZ
#error "MPSO_PORT_SYSCLK_HZ (the board's SysTick processor clock) must be defined"
#endif

#define SYST_CSR (*(volatile uint32_t*)0xE000E010U)
#define SYST_RVR (*(volatile uint32_t*)0xE000E014U)
#define SYST_CVR (*(volatile uint32_t*)0xE000E018U)

enum { kReload = 0xFFFFFFU };

static volatile uint32_t g_systick_wraps;

static uint32_t* volatile g_profile_buf;
static volatile size_t g_profile_cap;
static volatile size_t g_profile_count;

/* Called with the exception frame (r0..r3, r12, lr, pc, xpsr). */
void mpso_port_systick_frame(const uint32_t* frame) __attribute__((used));
void mpso_port_systick_frame(const uint32_t* frame) {
  uint32_t* buf = g_profile_buf;
  if (buf == NULL) {
    g_systick_wraps = g_systick_wraps + 1U;
    return;
  }
  const size_t n = g_profile_count;
  if (n < g_profile_cap) buf[n] = frame[6];
  g_profile_count = n + 1U;
}

__attribute__((naked)) void mpso_port_systick_handler(void) {
  __asm__ volatile(
      "tst lr, #4\n"
      "ite eq\n"
      "mrseq r0, msp\n"
      "mrsne r0, psp\n"
      "b mpso_port_systick_frame\n");
}

void platform_setup(void) {
  /* SysTick on the processor clock, interrupt on every wrap of its 24 bits. */
  SYST_CSR = 0U;
  SYST_RVR = kReload;
  SYST_CVR = 0U;
  SYST_CSR = 0x7U; /* CLKSOURCE | TICKINT | ENABLE */
  /* The first reload happens on the first tick; wait for it so that every
   * later reading counts down from kReload. */
  while (SYST_CVR == 0U) {
  }
  g_systick_wraps = 0U;
}

void platform_profile_start(uint32_t* samples, size_t capacity, uint32_t period_ticks) {
  SYST_CSR = 0U;
  g_profile_count = 0U;
  g_profile_cap = capacity;
  g_profile_buf = samples;
  SYST_RVR = period_ticks - 1U;
  SYST_CVR = 0U;
  SYST_CSR = 0x7U;
}

size_t platform_profile_stop(void) {
  SYST_CSR = 0U;
  g_profile_buf = NULL;
  const size_t n = g_profile_count;
  platform_setup();
  return n;
}

void platform_write(const char* text) {
  size_t n = 0;
  while (text[n] != '\0') ++n;
  semihost_write(text, n);
}

static uint64_t systick_ticks(void) {
  /* Retry when the wrap interrupt ran between the two reads. */
  uint32_t wraps, value;
  do {
    wraps = g_systick_wraps;
    value = SYST_CVR;
  } while (wraps != g_systick_wraps);
  return ((uint64_t)wraps << 24) + (uint64_t)(kReload - value);
}

uint64_t platform_counter(void) {
  /* Under qemu -icount shift=0 one instruction is one virtual nanosecond. */
  return systick_ticks() * 1000000000ULL / (uint64_t)MPSO_PORT_SYSCLK_HZ;
}

const char* platform_counter_unit(void) { return "instructions (qemu -icount shift=0, SysTick resolution)"; }

extern uint32_t __stack_limit;
static uintptr_t g_paint_top;
#define kCanary 0xC5AC5AC5U
#define kPaintMargin 64U

static inline uintptr_t current_sp(void) {
  uintptr_t sp;
  __asm__ volatile("mov %0, sp" : "=r"(sp));
  return sp;
}

void platform_stack_paint(void) {
  const uintptr_t top = (current_sp() - kPaintMargin) & ~(uintptr_t)3U;
  for (volatile uint32_t* p = &__stack_limit; (uintptr_t)p < top; ++p) *p = kCanary;
  g_paint_top = top;
}

size_t platform_stack_used(void) {
  if (g_paint_top == 0U) return 0U;
  const volatile uint32_t* p = &__stack_limit;
  while ((uintptr_t)p < g_paint_top && *p == kCanary) ++p;
  /* Bytes used below the painter's frame, plus the margin left unpainted. */
  return (size_t)(g_paint_top - (uintptr_t)p) + kPaintMargin;
}

void platform_exit(int status) { semihost_exit(status); }
