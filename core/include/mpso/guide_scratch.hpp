// The memory the caller lends the guide waves (guide_path.hpp): two label bit
// planes of the grid's capacity, the active and candidate marks with their
// lists, and what the last wave left behind, so that the next one clears only
// the box the last one could label; and the marks' dilation, a layer's first
// step.
#pragma once

#include <cstddef>
#include <cstdint>

#include "mpso/cell.hpp"

namespace mpso {
namespace guide_detail {
template <bool Small>
struct MarkIndex {
  using Type = std::uint32_t;
};
template <>
struct MarkIndex<true> {
  using Type = std::uint16_t;
};

// dst |= src and src shifted by +-s1, +-s2, +-s3 bits (0: none), for the
// src mark words listed in src_list[0, n); src is cleared on the way. dst
// must be all 0 on entry; its list is written, and its length returned.
// (`marks`: the words of each mark array.)
template <class Word, class Index>
std::size_t dilate_marks(Word* src, const Index* src_list, std::size_t n, Word* dst, Index* dst_list,
                         std::size_t marks, std::size_t s1, std::size_t s2, std::size_t s3) {
  const std::size_t shifts[3] = {s1, s2, s3};
  std::size_t count = 0;
  const auto put = [&](std::size_t m, Word v) {
    if (v == 0U || m >= marks) return;
    if (dst[m] == 0U) dst_list[count++] = static_cast<Index>(m);
    dst[m] |= v;
  };
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t m = src_list[k];
    const Word v = src[m];
    src[m] = 0U;
    put(m, v);
    for (const std::size_t sh : shifts) {
      if (sh == 0U) continue;
      const std::size_t q = sh / 32U;
      const unsigned r = static_cast<unsigned>(sh % 32U);
      // Up: bit b of word m lands on bit b + sh; down: on bit b - sh
      // (bits shifted past either end of the marks are dropped).
      put(m + q, v << r);
      if (r != 0U) put(m + q + 1U, v >> (32U - r));
      if (m >= q) put(m - q, v >> r);
      if (r != 0U && m >= q + 1U) put(m - q - 1U, v << (32U - r));
    }
  }
  return count;
}

inline unsigned lowest_bit(std::uint32_t v) {
#if defined(__GNUC__) || defined(__clang__)
  return static_cast<unsigned>(__builtin_ctz(v));
#else
  unsigned n = 0;
  while ((v & 1U) == 0U) {
    v >>= 1U;
    ++n;
  }
  return n;
#endif
}
}  // namespace guide_detail

// Label bit planes in the grid's layout: label = low + 2 high; 0 = not
// reached, 1..3 = (distance mod 3) + 1. Then one bit per row word of the
// plane: `active` (the last layer labelled a cell in it) and `candidate`
// (the next layer computes it), and for each the list of its mark words
// that are not 0 (in no order: a layer's result does not depend on it).
//
// `growing` is 0 while every mark word is 0 and every label outside `dirty`
// is 0: as constructed (every member is zeroed, `dirty` one cell), and after
// a wave that stopped growing. A wave sets it while it grows, so one left
// half grown makes the next wave clear all of the scratch.
template <class Grid>
struct GuideScratch {
  using Word = typename Grid::Plane::Word;
  static constexpr std::size_t kMarkWords = (Grid::Plane::kWordCount + 31U) / 32U;
  using MarkIndex = typename guide_detail::MarkIndex<(kMarkWords <= 65536U)>::Type;
  typename Grid::Plane low{};
  typename Grid::Plane high{};
  Word active[kMarkWords]{};
  Word candidate[kMarkWords]{};
  MarkIndex active_list[kMarkWords]{};
  MarkIndex candidate_list[kMarkWords]{};
  CellBox dirty{{0, 0, 0}, {0, 0, 0}};
  std::uint32_t growing = 0;
};

}  // namespace mpso
