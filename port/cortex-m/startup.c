/* Cortex-M start-up: vector table, reset handler (FPU, .data, .bss, C++
 * constructors, main), and fault handlers that report and exit with a failure
 * code through semihosting, so a crash ends a qemu run instead of hanging it. */
#include <stddef.h>
#include <stdint.h>

#include "mpso_port/platform.h"
#include "semihosting.h"
#include "../common/cmdline.h"

extern uint32_t __stack_top;
extern uint32_t __data_load, __data_start, __data_end;
extern uint32_t __bss_start, __bss_end;
typedef void (*init_fn)(void);
extern init_fn __preinit_array_start[], __preinit_array_end[];
extern init_fn __init_array_start[], __init_array_end[];

int main(int argc, char** argv);
void Reset_Handler(void) __attribute__((noreturn));
void mpso_port_systick_handler(void);

/* crtbegin.o is not linked (-nostartfiles): the handle of the one DSO. */
void* __dso_handle = 0;

enum { kFaultExitCode = 134 }; /* like a shell's SIGABRT */

#define SCB_CPACR (*(volatile uint32_t*)0xE000ED88U)
#define SCB_CFSR (*(volatile uint32_t*)0xE000ED28U)
#define SCB_HFSR (*(volatile uint32_t*)0xE000ED2CU)
#define SCB_MMFAR (*(volatile uint32_t*)0xE000ED34U)
#define SCB_BFAR (*(volatile uint32_t*)0xE000ED38U)

static void write_hex(const char* label, uint32_t v) {
  char buf[24];
  size_t n = 0;
  while (label[n] != '\0') ++n;
  semihost_write(label, n);
  static const char kHex[] = "0123456789abcdef";
  buf[0] = '0';
  buf[1] = 'x';
  for (unsigned i = 0; i < 8U; ++i) buf[2U + i] = kHex[(v >> (28U - 4U * i)) & 0xFU];
  semihost_write(buf, 10U);
}

/* Exception frame pointer in r0 (from the naked entries below). */
void mpso_port_fault(const uint32_t* frame, uint32_t exc) __attribute__((noreturn, used));
void mpso_port_fault(const uint32_t* frame, uint32_t exc) {
  static const char* const kNames[] = {"?", "?", "NMI", "HardFault", "MemManage", "BusFault", "UsageFault"};
  const char* name = exc < 7U ? kNames[exc] : "unexpected exception";
  semihost_write("\n*** FAULT: ", 12U);
  size_t n = 0;
  while (name[n] != '\0') ++n;
  semihost_write(name, n);
  write_hex(" exception ", exc);
  write_hex(" pc ", frame[6]);
  write_hex(" lr ", frame[5]);
  write_hex(" CFSR ", SCB_CFSR);
  write_hex(" HFSR ", SCB_HFSR);
  write_hex(" MMFAR ", SCB_MMFAR);
  write_hex(" BFAR ", SCB_BFAR);
  semihost_write("\n", 1U);
  semihost_exit(kFaultExitCode);
}

/* Picks the stack the fault was taken on and the exception number. */
__attribute__((naked)) static void fault_entry(void) {
  __asm__ volatile(
      "tst lr, #4\n"
      "ite eq\n"
      "mrseq r0, msp\n"
      "mrsne r0, psp\n"
      "mrs r1, ipsr\n"
      "b mpso_port_fault\n");
}

void Reset_Handler(void) {
#if defined(__ARM_FP)
  /* Full access to CP10/CP11 before any floating-point instruction. */
  SCB_CPACR |= 0xFU << 20;
  __asm__ volatile("dsb\n isb" ::: "memory");
#endif
  /* Plain word loops, written so they cannot become calls to memcpy/memset. */
  volatile uint32_t* dst = &__data_start;
  const uint32_t* src = &__data_load;
  while (dst < &__data_end) *dst++ = *src++;
  for (volatile uint32_t* p = &__bss_start; p < &__bss_end; ++p) *p = 0U;
  for (init_fn* f = __preinit_array_start; f < __preinit_array_end; ++f) (*f)();
  for (init_fn* f = __init_array_start; f < __init_array_end; ++f) (*f)();

  /* argv from the semihosting command line (qemu -semihosting-config arg=...). */
  static char cmdline[256];
  static char* argv[16];
  semihost_cmdline(cmdline, sizeof cmdline);
  const int argc = mpso_port_split_cmdline(cmdline, argv, 16);
  platform_exit(main(argc, argv));
}

typedef void (*vector_fn)(void);
__attribute__((section(".vectors"), used)) static const vector_fn kVectors[16] = {
    (vector_fn)(uintptr_t)&__stack_top,
    Reset_Handler,
    fault_entry, /* NMI */
    fault_entry, /* HardFault */
    fault_entry, /* MemManage */
    fault_entry, /* BusFault */
    fault_entry, /* UsageFault */
    0, 0, 0, 0,
    fault_entry, /* SVCall */
    fault_entry, /* DebugMonitor */
    0,
    fault_entry, /* PendSV */
    mpso_port_systick_handler,
};
