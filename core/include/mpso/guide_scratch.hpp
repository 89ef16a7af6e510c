// The memory the caller lends the guide waves (guide_path.hpp): two label bit
// planes of the grid's capacity, the active and candidate marks with their
// lists, and what the last wave left behind, so that the next one clears only
// the box the last one could label.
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
