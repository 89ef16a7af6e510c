/* The few C library functions the firmware needs, so that it links with
 * -nostdlib and provably contains no allocator. The compiler emits calls to
 * memcpy/memset/memmove for structure copies; soft-float targets call sqrtf. */
#include <stddef.h>
#include <stdint.h>

void* memcpy(void* restrict dst, const void* restrict src, size_t n);
void* memmove(void* dst, const void* src, size_t n);
void* memset(void* dst, int c, size_t n);
int memcmp(const void* a, const void* b, size_t n);
size_t strlen(const char* s);
int strcmp(const char* a, const char* b);

/* Byte loops on volatile pointers: GCC must not turn them back into calls to
 * the functions they implement. */
void* memcpy(void* restrict dst, const void* restrict src, size_t n) {
  volatile unsigned char* d = (volatile unsigned char*)dst;
  const unsigned char* s = (const unsigned char*)src;
  while (n-- > 0U) *d++ = *s++;
  return dst;
}

void* memmove(void* dst, const void* src, size_t n) {
  volatile unsigned char* d = (volatile unsigned char*)dst;
  const unsigned char* s = (const unsigned char*)src;
  if (d < s) {
    while (n-- > 0U) *d++ = *s++;
  } else {
    while (n-- > 0U) d[n] = s[n];
  }
  return dst;
}

void* memset(void* dst, int c, size_t n) {
  volatile unsigned char* d = (volatile unsigned char*)dst;
  while (n-- > 0U) *d++ = (unsigned char)c;
  return dst;
}

int memcmp(const void* a, const void* b, size_t n) {
  const unsigned char* x = (const unsigned char*)a;
  const unsigned char* y = (const unsigned char*)b;
  for (size_t i = 0; i < n; ++i)
    if (x[i] != y[i]) return x[i] < y[i] ? -1 : 1;
  return 0;
}

size_t strlen(const char* s) {
  const volatile char* p = s;
  while (*p != '\0') ++p;
  return (size_t)(p - s);
}

int strcmp(const char* a, const char* b) {
  while (*a != '\0' && *a == *b) {
    ++a;
    ++b;
  }
  return (int)(unsigned char)*a - (int)(unsigned char)*b;
}

#if defined(__arm__) && !defined(__ARM_FP)
/* Without an FPU GCC calls sqrtf even with -fno-math-errno. newlib's
 * correctly rounded __ieee754_sqrtf (libm, no errno, no allocation) is the
 * same code the test images reach through newlib's sqrtf wrapper. */
float __ieee754_sqrtf(float x);
float sqrtf(float x);
float sqrtf(float x) { return __ieee754_sqrtf(x); }
#endif
