// The one escaping of every text the host tools write for people: the SVG's
// texts, the terminal summary and every error line. Names and paths come from
// the input, so they may hold anything: a newline would split the one-line
// error, an escape sequence would colour or move the terminal, and XML 1.0
// forbids most control characters even as character references, so an SVG
// holding one is not a picture at all. Dropping them would hide that the
// input holds them; they are shown instead, byte by byte, as \xHH.
#pragma once

#include <cstddef>
#include <string>

namespace mpso_host {

// `s` with every C0 control (tab and newline too), DEL, C1 control
// (U+0080..U+009F, which some terminals obey like ESC [), noncharacter
// U+FFFE/U+FFFF and every byte that is not part of well-formed UTF-8 written
// as \xHH; everything else is kept as it is. Idempotent: the result holds no
// byte it would change.
inline std::string visible(const std::string& s) {
  static const char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(s.size());
  const auto escape = [&out](unsigned char b) {
    out += "\\x";
    out += kHex[b >> 4U];
    out += kHex[b & 15U];
  };
  const std::size_t n = s.size();
  std::size_t i = 0;
  while (i < n) {
    const auto b = static_cast<unsigned char>(s[i]);
    if (b < 0x80U) {
      if (b < 0x20U || b == 0x7FU) {
        escape(b);
      } else {
        out += static_cast<char>(b);
      }
      ++i;
      continue;
    }
    // The length of the sequence a lead byte starts and its least code point
    // (anything shorter is an overlong form); 0: not a lead byte.
    std::size_t len = 0;
    unsigned long least = 0;
    unsigned long cp = 0;
    if (b >= 0xC2U && b <= 0xDFU) {
      len = 2;
      least = 0x80UL;
      cp = b & 0x1FU;
    } else if (b >= 0xE0U && b <= 0xEFU) {
      len = 3;
      least = 0x800UL;
      cp = b & 0x0FU;
    } else if (b >= 0xF0U && b <= 0xF4U) {
      len = 4;
      least = 0x10000UL;
      cp = b & 0x07U;
    }
    bool ok = len > 0 && i + len <= n;
    for (std::size_t k = 1; ok && k < len; ++k) {
      const auto c = static_cast<unsigned char>(s[i + k]);
      ok = (c & 0xC0U) == 0x80U;
      cp = (cp << 6U) | (c & 0x3FUL);
    }
    ok = ok && cp >= least && cp <= 0x10FFFFUL && !(cp >= 0xD800UL && cp <= 0xDFFFUL);
    const bool shown = ok && !(cp <= 0x9FUL) && cp != 0xFFFEUL && cp != 0xFFFFUL;
    if (shown) {
      out.append(s, i, len);
      i += len;
    } else if (ok) {  // a well-formed control or noncharacter: all of its bytes
      for (std::size_t k = 0; k < len; ++k) escape(static_cast<unsigned char>(s[i + k]));
      i += len;
    } else {  // one bad byte; what follows may be good again
      escape(b);
      ++i;
    }
  }
  return out;
}

}  // namespace mpso_host
