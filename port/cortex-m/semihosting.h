/* ARM semihosting (bkpt 0xAB), as qemu implements it. Internal to port/cortex-m. */
#ifndef MPSO_PORT_SEMIHOSTING_H
#define MPSO_PORT_SEMIHOSTING_H

#include <stddef.h>
#include <stdint.h>

enum {
  SEMIHOST_SYS_WRITE0 = 0x04,
  SEMIHOST_SYS_GET_CMDLINE = 0x15,
  SEMIHOST_SYS_EXIT_EXTENDED = 0x20,
  SEMIHOST_ADP_STOPPED_APPLICATION_EXIT = 0x20026
};

static inline uintptr_t semihost_call(uintptr_t op, const void* arg) {
  register uintptr_t r0 __asm__("r0") = op;
  register const void* r1 __asm__("r1") = arg;
  __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

/* Writes `len` bytes (copied through a small NUL-terminated buffer). */
void semihost_write(const char* text, size_t len);
/* Reads the command line into buf; returns its length, 0 when none. */
size_t semihost_cmdline(char* buf, size_t size);
void semihost_exit(int status) __attribute__((noreturn));

#endif
