/* Platform interface on RISC-V qemu virt, bare metal: semihosting console and
 * exit, minstret as the instruction counter (exact under -icount shift=0),
 * painted stack, and a trap handler that reports and exits with a failure. */
#include <stddef.h>
#include <stdint.h>

#include "mpso_port/platform.h"
#include "../common/cmdline.h"

enum { kSysWrite0 = 0x04, kSysGetCmdline = 0x15, kSysExitExtended = 0x20 };
#define ADP_STOPPED_APPLICATION_EXIT 0x20026U

/* The RISC-V semihosting sequence: slli x0; ebreak; srai x0, uncompressed
 * and within one page (aligned). */
static uintptr_t semihost_call(uintptr_t op, const void* arg) {
  register uintptr_t a0 __asm__("a0") = op;
  register const void* a1 __asm__("a1") = arg;
  __asm__ volatile(
      ".option push\n"
      ".option norvc\n"
      ".balign 16\n"
      "slli x0, x0, 0x1f\n"
      "ebreak\n"
      "srai x0, x0, 7\n"
      ".option pop\n"
      : "+r"(a0)
      : "r"(a1)
      : "memory");
  return a0;
}

static void semihost_exit(int status) __attribute__((noreturn));
static void semihost_exit(int status) {
  uintptr_t block[2] = {ADP_STOPPED_APPLICATION_EXIT, (uintptr_t)(intptr_t)status};
  for (;;) semihost_call(kSysExitExtended, block);
}

void platform_setup(void) {}

void platform_write(const char* text) { semihost_call(kSysWrite0, text); }

uint64_t platform_counter(void) {
  uint64_t n;
  __asm__ volatile("csrr %0, minstret" : "=r"(n));
  return n;
}

const char* platform_counter_unit(void) { return "instructions (minstret, qemu -icount shift=0)"; }

extern uint64_t __stack_limit;
static uintptr_t g_paint_top;
#define kCanary 0xC5AC5AC5C5AC5AC5ULL
#define kPaintMargin 64U

void platform_stack_paint(void) {
  uintptr_t sp;
  __asm__ volatile("mv %0, sp" : "=r"(sp));
  const uintptr_t top = (sp - kPaintMargin) & ~(uintptr_t)7U;
  for (volatile uint64_t* p = &__stack_limit; (uintptr_t)p < top; ++p) *p = kCanary;
  g_paint_top = top;
}

size_t platform_stack_used(void) {
  if (g_paint_top == 0U) return 0U;
  const volatile uint64_t* p = &__stack_limit;
  while ((uintptr_t)p < g_paint_top && *p == kCanary) ++p;
  return (size_t)(g_paint_top - (uintptr_t)p) + kPaintMargin;
}

void platform_exit(int status) { semihost_exit(status); }

static void write_hex(const char* label, uint64_t v) {
  static const char kHex[] = "0123456789abcdef";
  char buf[19];
  buf[0] = '0';
  buf[1] = 'x';
  for (unsigned i = 0; i < 16U; ++i) buf[2U + i] = kHex[(v >> (60U - 4U * i)) & 0xFU];
  buf[18] = '\0';
  platform_write(label);
  platform_write(buf);
}

void mpso_port_trap(uint64_t cause, uint64_t epc, uint64_t tval) __attribute__((noreturn, used));
void mpso_port_trap(uint64_t cause, uint64_t epc, uint64_t tval) {
  write_hex("\n*** FAULT: trap mcause ", cause);
  write_hex(" mepc ", epc);
  write_hex(" mtval ", tval);
  platform_write("\n");
  semihost_exit(134);
}

typedef void (*init_fn)(void);
extern init_fn __init_array_start[], __init_array_end[];
int main(int argc, char** argv);
void mpso_port_riscv_main(void) __attribute__((noreturn, used));
void mpso_port_riscv_main(void) {
  for (init_fn* f = __init_array_start; f < __init_array_end; ++f) (*f)();
  static char cmdline[256];
  static char* argv[16];
  uintptr_t block[2] = {(uintptr_t)cmdline, sizeof cmdline - 1U};
  if (semihost_call(kSysGetCmdline, block) == 0U) {
    cmdline[block[1] < sizeof cmdline ? block[1] : sizeof cmdline - 1U] = '\0';
  }
  const int argc = mpso_port_split_cmdline(cmdline, argv, 16);
  semihost_exit(main(argc, argv));
}

/* No crtbegin.o: the handle of the one DSO. */
void* __dso_handle = 0;
