// A tiny byte reader for the fuzz targets (FuzzedDataProvider is clang-only;
// the replay build must also compile with gcc). Reads past the end give zeros,
// so every input, even the empty one, is a complete test case.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace mpso_fuzz {

// The target's name for its messages: each target defines it once.
extern const char* const kTargetName;

// A broken invariant is the fuzzer's crash: one line naming it, then abort.
inline void require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "%s: invariant violated: %s\n", kTargetName, what);
  std::fflush(stderr);
  std::abort();
}

class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::size_t remaining() const { return size_; }

  std::uint8_t u8() {
    if (size_ == 0U) return 0U;
    const std::uint8_t b = *data_;
    ++data_;
    --size_;
    return b;
  }
  std::uint16_t u16() {
    const auto lo = static_cast<std::uint16_t>(u8());
    const auto hi = static_cast<std::uint16_t>(u8());
    return static_cast<std::uint16_t>(lo | static_cast<std::uint16_t>(hi << 8U));
  }
  std::uint32_t u32() {
    const std::uint32_t lo = u16();
    const std::uint32_t hi = u16();
    return lo | (hi << 16U);
  }
  std::int32_t i32() {
    const std::uint32_t u = u32();
    std::int32_t v = 0;
    std::memcpy(&v, &u, sizeof v);
    return v;
  }
  bool flag() { return (u8() & 1U) != 0U; }

  // Uniform-ish integer in [lo, hi] (hi - lo < 65536) from two bytes.
  int range(int lo, int hi) {
    const auto span = static_cast<std::uint32_t>(hi - lo) + 1U;
    return lo + static_cast<int>(u16() % span);
  }

  // A float that is often one of the values that break code: NaN, the
  // infinities, the extremes, denormals, the validation limits and their
  // neighbours; otherwise four raw bytes (any bit pattern, NaN payloads too).
  float f32() {
    static constexpr float kInteresting[] = {
        0.0F, -0.0F, 1.0F, -1.0F, 0.5F, 2.0F, 0.02F, 0.9F, 4.0F, 8.0F, 8.000001F, 7.999999F,
        8192.0F, 8192.001F, 1e-3F, 1.0000001F, 0.9999999F, 1e30F, -1e30F, 16384.0F, -16384.0F,
        std::numeric_limits<float>::quiet_NaN(), -std::numeric_limits<float>::quiet_NaN(),
        std::numeric_limits<float>::signaling_NaN(), std::numeric_limits<float>::infinity(),
        -std::numeric_limits<float>::infinity(), std::numeric_limits<float>::max(),
        std::numeric_limits<float>::lowest(), std::numeric_limits<float>::min(),
        std::numeric_limits<float>::denorm_min(), -std::numeric_limits<float>::denorm_min(),
        std::numeric_limits<float>::epsilon()};
    constexpr std::size_t kCount = sizeof(kInteresting) / sizeof(kInteresting[0]);
    const std::uint8_t pick = u8();
    if (pick < kCount) return kInteresting[pick];
    const std::uint32_t bits = u32();
    float v = 0.0F;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
};

}  // namespace mpso_fuzz
