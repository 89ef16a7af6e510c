// Decimal text of a float for the qemu benchmark, without printf (bare metal
// has no float formatting): the exact binary value expanded in 64-bit integer
// arithmetic, then rounded half-to-even to 9 significant digits, which is
// enough to read back the same float. Fixed-point notation, always 9
// significant digits ("37.2096786", "23.0000000", "0.500000000"), no exponent; values whose exact expansion does not fit (|v| >= 2^64 or
// below 2^-37), infinities and NaNs are printed as their bits ("0x...").
#pragma once

#include <cstddef>
#include <cstdint>

#include "mpso_port/format.h"

namespace mpso_bench {

// Large enough for every output: sign, 20 integer digits, point, 60 digits.
constexpr std::size_t kDecimalBuffer = 96;

inline std::size_t fmt_float_decimal(char* out, float v) {
  const std::uint32_t bits = fmt_float_bits(v);
  const std::uint32_t biased = (bits >> 23U) & 0xFFU;
  const std::uint64_t mant = bits & 0x7FFFFFU;
  const bool negative = (bits >> 31U) != 0U;
  if (biased == 0xFFU) return fmt_hex32(out, bits);
  if (biased == 0U && mant == 0U) {
    out[0] = '0';
    out[1] = '\0';
    return 1;
  }
  const std::uint64_t m = biased != 0U ? (mant | 0x800000U) : mant;
  const int e = (biased != 0U ? static_cast<int>(biased) : 1) - 150;  // v = m * 2^e
  if (e > 40 || e < -60) return fmt_hex32(out, bits);
  std::uint64_t ip = 0;
  std::uint64_t fr = 0;
  unsigned k = 0;
  if (e >= 0) {
    ip = m << static_cast<unsigned>(e);
  } else {
    k = static_cast<unsigned>(-e);
    ip = m >> k;
    fr = m & ((std::uint64_t{1} << k) - 1U);
  }
  char d[kDecimalBuffer];
  std::size_t n = fmt_u64(d, ip);
  std::size_t int_len = n;
  const std::uint64_t mask = k == 0U ? 0U : (std::uint64_t{1} << k) - 1U;
  while (fr != 0U && n < kDecimalBuffer - 1U) {  // exact: at most k <= 60 digits
    fr *= 10U;
    d[n++] = static_cast<char>('0' + static_cast<int>(fr >> k));
    fr &= mask;
  }
  std::size_t first = 0;
  while (first < n && d[first] == '0') ++first;
  const std::size_t cut = first + 9U;
  if (cut < n) {
    bool rest = false;
    for (std::size_t i = cut + 1U; i < n; ++i) rest = rest || d[i] != '0';
    const bool up = d[cut] > '5' || (d[cut] == '5' && (rest || ((d[cut - 1U] - '0') & 1) != 0));
    if (cut < int_len) {
      for (std::size_t i = cut; i < int_len; ++i) d[i] = '0';
      n = int_len;
    } else {
      n = cut;
    }
    if (up) {
      std::size_t i = cut;
      while (i > 0U && d[i - 1U] == '9') d[--i] = '0';
      if (i == 0U) {
        for (std::size_t j = n; j > 0U; --j) d[j] = d[j - 1U];
        d[0] = '1';
        ++n;
        ++int_len;
      } else {
        ++d[i - 1U];
      }
    }
  }
  // Exactly 9 significant digits (more only in a long integer part): a carry
  // that added a leading digit leaves one zero too many, a short exact
  // expansion is padded with zeros.
  std::size_t lead = 0;
  while (lead < n && d[lead] == '0') ++lead;
  std::size_t want = lead + 9U;
  if (want < int_len) want = int_len;
  if (n > want) n = want;
  while (n < want && n < kDecimalBuffer - 1U) d[n++] = '0';
  std::size_t o = 0;
  if (negative) out[o++] = '-';
  for (std::size_t i = 0; i < int_len; ++i) out[o++] = d[i];
  if (n > int_len) {
    out[o++] = '.';
    for (std::size_t i = int_len; i < n; ++i) out[o++] = d[i];
  }
  out[o] = '\0';
  return o;
}

}  // namespace mpso_bench
