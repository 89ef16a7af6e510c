/* Linux (host, and the cross targets under qemu user mode). */
#define _POSIX_C_SOURCE 200809L
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "mpso_port/platform.h"

void platform_setup(void) {}

void platform_write(const char* text) {
  size_t left = strlen(text);
  while (left > 0U) {
    const ssize_t n = write(1, text, left);
    if (n <= 0) return;
    text += n;
    left -= (size_t)n;
  }
}

uint64_t platform_counter(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (uint64_t)t.tv_sec * 1000000000U + (uint64_t)t.tv_nsec;
}

const char* platform_counter_unit(void) { return "ns"; }

void platform_stack_paint(void) {}
size_t platform_stack_used(void) { return 0U; }

void platform_exit(int status) { exit(status); }
