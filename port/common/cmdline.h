/* argv for bare-metal main(): the semihosting command line (qemu
 * -semihosting-config arg=...) split in place at spaces. Header-only and
 * static, so each start-up file compiles its own copy: no extra object for
 * the bare-metal links (a shared object file broke the riscv64-virt link's
 * relaxation). */
#ifndef MPSO_PORT_COMMON_CMDLINE_H
#define MPSO_PORT_COMMON_CMDLINE_H

#include <stddef.h>

/* Splits `cmdline` into at most max_args - 1 words, sets argv[argc] = NULL and
 * returns argc; an empty line gives the single word "program". */
static inline int mpso_port_split_cmdline(char* cmdline, char** argv, int max_args) {
  static char fallback_name[] = "program";
  int argc = 0;
  char* p = cmdline;
  while (*p != '\0' && argc < max_args - 1) {
    while (*p == ' ') *p++ = '\0';
    if (*p == '\0') break;
    argv[argc++] = p;
    while (*p != '\0' && *p != ' ') ++p;
  }
  if (argc == 0) argv[argc++] = fallback_name;
  argv[argc] = NULL;
  return argc;
}

#endif
