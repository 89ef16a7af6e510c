#include "semihosting.h"

void semihost_write(const char* text, size_t len) {
  char chunk[128];
  while (len > 0U) {
    size_t n = len < sizeof chunk - 1U ? len : sizeof chunk - 1U;
    for (size_t i = 0; i < n; ++i) chunk[i] = text[i] != '\0' ? text[i] : ' ';
    chunk[n] = '\0';
    semihost_call(SEMIHOST_SYS_WRITE0, chunk);
    text += n;
    len -= n;
  }
}

size_t semihost_cmdline(char* buf, size_t size) {
  uintptr_t block[2] = {(uintptr_t)buf, (uintptr_t)(size - 1U)};
  if (semihost_call(SEMIHOST_SYS_GET_CMDLINE, block) != 0U) return 0U;
  const size_t n = (size_t)block[1];
  buf[n < size ? n : size - 1U] = '\0';
  return n;
}

void semihost_exit(int status) {
  /* SYS_EXIT_EXTENDED: qemu exits with `status` as its own exit code. */
  uintptr_t block[2] = {SEMIHOST_ADP_STOPPED_APPLICATION_EXIT, (uintptr_t)(intptr_t)status};
  for (;;) semihost_call(SEMIHOST_SYS_EXIT_EXTENDED, block);
}
