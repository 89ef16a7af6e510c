#include "mpso_port/format.h"

#include "mpso_port/platform.h"

size_t fmt_u64(char* out, uint64_t v) {
  char tmp[24];
  size_t n = 0;
  do {
    tmp[n++] = (char)('0' + (int)(v % 10U));
    v /= 10U;
  } while (v != 0U);
  for (size_t i = 0; i < n; ++i) out[i] = tmp[n - 1U - i];
  out[n] = '\0';
  return n;
}

size_t fmt_i64(char* out, int64_t v) {
  if (v >= 0) return fmt_u64(out, (uint64_t)v);
  out[0] = '-';
  return 1U + fmt_u64(out + 1, (uint64_t)0 - (uint64_t)v);
}

static size_t fmt_hex(char* out, uint64_t v, unsigned digits) {
  static const char kHex[] = "0123456789abcdef";
  out[0] = '0';
  out[1] = 'x';
  for (unsigned i = 0; i < digits; ++i) out[2U + i] = kHex[(v >> (4U * (digits - 1U - i))) & 0xFU];
  out[2U + digits] = '\0';
  return 2U + digits;
}

size_t fmt_hex64(char* out, uint64_t v) { return fmt_hex(out, v, 16U); }
size_t fmt_hex32(char* out, uint32_t v) { return fmt_hex(out, v, 8U); }

uint32_t fmt_float_bits(float v) {
  union {
    float f;
    uint32_t u;
  } pun;
  pun.f = v;
  return pun.u;
}

size_t fmt_lattice_float(char* out, float v) {
  const float scaled = v * 256.0F; /* exact for lattice values */
  if (!(scaled > -8388608.0F && scaled < 8388608.0F)) return fmt_hex32(out, fmt_float_bits(v));
  const int32_t k = (int32_t)scaled;
  if ((float)k != scaled) return fmt_hex32(out, fmt_float_bits(v));
  size_t n = 0;
  uint32_t m = (uint32_t)(k < 0 ? -k : k);
  if (k < 0) out[n++] = '-';
  n += fmt_u64(out + n, m >> 8U);
  uint32_t frac = (m & 0xFFU) * 390625U; /* (m mod 256) / 256 = frac / 10^8 */
  if (frac != 0U) {
    out[n++] = '.';
    char digits[8];
    for (int i = 7; i >= 0; --i) {
      digits[i] = (char)('0' + (int)(frac % 10U));
      frac /= 10U;
    }
    int last = 7;
    while (last > 0 && digits[last] == '0') --last;
    for (int i = 0; i <= last; ++i) out[n++] = digits[i];
  }
  out[n] = '\0';
  return n;
}

void print_u64(uint64_t v) {
  char buf[MPSO_FMT_BUFFER];
  fmt_u64(buf, v);
  platform_write(buf);
}

void print_hex64(uint64_t v) {
  char buf[MPSO_FMT_BUFFER];
  fmt_hex64(buf, v);
  platform_write(buf);
}
