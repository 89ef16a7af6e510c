/* newlib system calls for the TEST images (doctest needs a C and C++ library
 * with a heap): console output through semihosting, a heap between .bss and
 * the stack, exit through SYS_EXIT_EXTENDED. The firmware does not link this. */
#include <errno.h>
#include <stddef.h>
#include <stdint.h>
#include <sys/stat.h>

#include "semihosting.h"

#undef errno
extern int errno;

extern char __heap_start, __heap_limit;
static char* g_brk = &__heap_start;

void* _sbrk(ptrdiff_t increment);
void* _sbrk(ptrdiff_t increment) {
  char* old = g_brk;
  if (increment > &__heap_limit - g_brk || increment < &__heap_start - g_brk) {
    errno = ENOMEM;
    return (void*)-1;
  }
  g_brk += increment;
  return old;
}

int _write(int fd, const char* buf, int len);
int _write(int fd, const char* buf, int len) {
  (void)fd;
  if (len > 0) semihost_write(buf, (size_t)len);
  return len;
}

int _read(int fd, char* buf, int len);
int _read(int fd, char* buf, int len) {
  (void)fd;
  (void)buf;
  (void)len;
  return 0;
}

int _close(int fd);
int _close(int fd) {
  (void)fd;
  return -1;
}

int _fstat(int fd, struct stat* st);
int _fstat(int fd, struct stat* st) {
  (void)fd;
  st->st_mode = S_IFCHR;
  return 0;
}

int _isatty(int fd);
int _isatty(int fd) {
  (void)fd;
  return 1;
}

int _lseek(int fd, int offset, int whence);
int _lseek(int fd, int offset, int whence) {
  (void)fd;
  (void)offset;
  (void)whence;
  return 0;
}

int _kill(int pid, int sig);
int _kill(int pid, int sig) {
  (void)pid;
  (void)sig;
  errno = EINVAL;
  return -1;
}

int _getpid(void);
int _getpid(void) { return 1; }

void _exit(int status);
void _exit(int status) { semihost_exit(status); }

/* Referenced by newlib's __libc_init_array/__libc_fini_array; the start-up
 * code runs the init arrays itself. */
void _init(void);
void _init(void) {}
void _fini(void);
void _fini(void) {}

int _open(const char* path, int flags, int mode);
int _open(const char* path, int flags, int mode) {
  (void)path;
  (void)flags;
  (void)mode;
  errno = ENOSYS;
  return -1;
}

/* No real-time clock: time stands at the epoch (doctest's timer reads 0). */
struct timeval;
int _gettimeofday(struct timeval* tv, void* tz);
int _gettimeofday(struct timeval* tv, void* tz) {
  (void)tv;
  (void)tz;
  errno = ENOSYS;
  return -1;
}
