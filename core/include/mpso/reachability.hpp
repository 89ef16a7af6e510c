// Proof of (un)reachability: is there any free route from start to goal?
//
// A collision-free segment touches a face-connected chain of free cells, and
// face-adjacent free cells are joined by a free segment, so reachability under
// the segment rule is 6-connected reachability.
//
// A flood fill a row word (32 cells along x) at a time: a word that gains
// reached cells is marked dirty; taking a dirty word pushes its reached cells
// to the six words around it (the words left and right in its row through the
// end bits, the same word of the rows +-1 in y and z), and a word that gains
// cells takes the whole free runs of its word that they lie in (two adds, see
// runs()), so within a word the fill needs no iteration. A word's reached
// cells are whole free runs, at most 16 in 32 cells, and it is dirtied only
// when it gains one: at most 16 expansions per word, 1 in open space.
//
// The dirty marks are one bit per plane word, with a summary bit per mark
// word above them, and so on up to one word (a 32-ary tree), so the lowest
// dirty word is found in one step per level: the fill never scans for work.
//
// Memory: ReachScratch, one bit plane of the grid's capacity (the reached
// cells) plus the dirty marks, 1/31 of a plane (a 25^3 grid: 2,500 + 84
// bytes; 256^3: 2 MiB + 66 KiB). That is the least a linear proof can keep:
// one bit per cell and a frontier; the guide wave (guide_path.hpp) proves the
// same with two planes and would double it on a flight controller that wants
// the proof without the guide.
//
// Work (E = the extent's row words, ex/32 rounded up times ey ez; L = the
// tree's levels, 2 for 25^3, 4 for 256^3): clearing the scratch (the
// capacity's words and marks), then at most 16 E + 1 word expansions, each
// reading 7 reached and 6 occupancy words and doing O(L) mark updates per
// word that gains cells. The fill stops as soon as the goal is reached.
#pragma once

#include <cstddef>
#include <cstdint>

#include "mpso/cell.hpp"
#include "mpso/status.hpp"

namespace mpso {

template <class Grid>
struct ReachScratch {
  using Plane = typename Grid::Plane;
  using Word = typename Plane::Word;
  static constexpr std::size_t level_words(int level) {
    std::size_t n = Plane::kWordCount;
    for (int k = 0; k <= level; ++k) n = (n + 31U) / 32U;
    return n;
  }
  static constexpr int levels() {
    int k = 0;
    while (level_words(k) > 1U) ++k;
    return k + 1;
  }
  static constexpr std::size_t level_offset(int level) {
    std::size_t off = 0;
    for (int k = 0; k < level; ++k) off += level_words(k);
    return off;
  }
  static constexpr int kLevels = levels();
  static constexpr std::size_t kMarkWords = level_offset(kLevels);

  Plane reached{};
  Word marks[kMarkWords]{};  // level 0 (a bit per plane word), then each summary level
};

namespace reach_detail {

template <class Scratch>
class DirtySet {
  using Word = typename Scratch::Word;
  static constexpr int kLevels = Scratch::kLevels;

 public:
  explicit DirtySet(Word* marks) : m_(marks) {}

  void clear() {
    for (std::size_t i = 0; i < Scratch::kMarkWords; ++i) m_[i] = 0U;
  }
  void insert(std::size_t i) {
    for (int k = 0; k < kLevels; ++k) {
      Word& w = m_[Scratch::level_offset(k) + i / 32U];
      const Word was = w;
      w |= Word{1} << (i % 32U);
      if (was != 0U) return;  // the levels above already know this word
      i /= 32U;
    }
  }
  // Removes and returns the lowest member; false when empty.
  bool pop(std::size_t& out) {
    const Word top = m_[Scratch::level_offset(kLevels - 1)];
    if (top == 0U) return false;
    std::size_t i = lowest_bit(top);
    for (int k = kLevels - 2; k >= 0; --k) i = i * 32U + lowest_bit(m_[Scratch::level_offset(k) + i]);
    out = i;
    for (int k = 0; k < kLevels; ++k) {
      Word& w = m_[Scratch::level_offset(k) + i / 32U];
      w &= ~(Word{1} << (i % 32U));
      if (w != 0U) return true;
      i /= 32U;
    }
    return true;
  }

 private:
  static std::size_t lowest_bit(Word v) {
#if defined(__GNUC__) || defined(__clang__)
    return static_cast<std::size_t>(__builtin_ctz(v));
#else
    std::size_t n = 0;
    while ((v & 1U) == 0U) {
      v >>= 1U;
      ++n;
    }
    return n;
#endif
  }
  Word* m_;
};

inline std::uint32_t reverse_bits(std::uint32_t v) {
  v = ((v >> 1U) & 0x55555555U) | ((v & 0x55555555U) << 1U);
  v = ((v >> 2U) & 0x33333333U) | ((v & 0x33333333U) << 2U);
  v = ((v >> 4U) & 0x0F0F0F0FU) | ((v & 0x0F0F0F0FU) << 4U);
  v = ((v >> 8U) & 0x00FF00FFU) | ((v & 0x00FF00FFU) << 8U);
  return (v >> 16U) | (v << 16U);
}
// The free cells (f) from each seed (s, a subset of f) up to the end of its
// run: adding s to f carries through the run above the lowest seed and clears it.
inline std::uint32_t fill_up(std::uint32_t f, std::uint32_t s) {
  return ((static_cast<std::uint32_t>(f + s) ^ f) & f) | s;
}
// The whole runs of f that hold a seed: up, and up in the bit-reversed word.
inline std::uint32_t runs(std::uint32_t f, std::uint32_t s) {
  return fill_up(f, s) | reverse_bits(fill_up(reverse_bits(f), reverse_bits(s)));
}

}  // namespace reach_detail

// kOk when goal is reachable from start, kUnreachable when proven not,
// or the start/goal validation status. The scratch is overwritten. `work`,
// when given, receives the number of word expansions (at most 16 E + 1,
// see above): a counter for the tests, kept in a register otherwise.
template <class Grid>
Status check_reachable(const Grid& grid, const Cell& start, const Cell& goal, ReachScratch<Grid>& scratch,
                       std::uint64_t* work = nullptr) {
  using Plane = typename Grid::Plane;
  using Word = typename Plane::Word;
  if (work != nullptr) *work = 0U;
  if (!grid.contains(start)) return Status::kStartOutsideGrid;
  if (!grid.contains(goal)) return Status::kGoalOutsideGrid;
  if (grid.blocked(start)) return Status::kStartBlocked;
  if (grid.blocked(goal)) return Status::kGoalBlocked;
  constexpr int kWords = Plane::kWordsPerRow;
  constexpr int kTop = Plane::kWordBits - 1;
  constexpr std::size_t kRow = static_cast<std::size_t>(kWords);
  constexpr std::size_t kPlane = kRow * static_cast<std::size_t>(Grid::kCapacityY);
  const Cell e = grid.extent();
  const int last_word = (e.x - 1) / Plane::kWordBits;
  const Word last_mask = Plane::row_mask(last_word, e.x);
  Plane& reached = scratch.reached;
  reached.clear();
  reach_detail::DirtySet<ReachScratch<Grid>> dirty(scratch.marks);
  dirty.clear();

  // Free cells of word w of a row inside the extent (the occupancy bits
  // beyond the extent are clear, so they are masked off here).
  const auto free_word = [&](std::size_t i, int w) {
    if (w > last_word) return Word{0};
    return static_cast<Word>(~grid.plane().word(i) & (w == last_word ? last_mask : ~Word{0}));
  };
  const std::size_t goal_word = Plane::row_word(goal.y, goal.z) + static_cast<std::size_t>(goal.x / Plane::kWordBits);
  const Word goal_bit = Word{1} << static_cast<unsigned>(goal.x % Plane::kWordBits);
  // Cells `seed` of word i (row word w) are reached: take their whole runs.
  const auto gain = [&](std::size_t i, int w, Word seed) {
    const Word f = free_word(i, w);
    const Word fresh = seed & f & ~reached.word(i);
    if (fresh == 0U) return false;
    reached.word(i) |= reach_detail::runs(f, fresh);
    dirty.insert(i);
    return (i == goal_word) && (reached.word(i) & goal_bit) != 0U;
  };

  const int sw = start.x / Plane::kWordBits;
  if (gain(Plane::row_word(start.y, start.z) + static_cast<std::size_t>(sw), sw,
           Word{1} << static_cast<unsigned>(start.x % Plane::kWordBits))) {
    return Status::kOk;
  }
  std::uint64_t expansions = 0U;
  Status result = Status::kUnreachable;
  std::size_t i = 0;
  while (dirty.pop(i)) {
    ++expansions;
    const int w = static_cast<int>(i % kRow);
    const int y = static_cast<int>((i / kRow) % static_cast<std::size_t>(Grid::kCapacityY));
    const int z = static_cast<int>(i / kPlane);
    const Word r = reached.word(i);
    bool hit = false;
    if (w > 0) hit = gain(i - 1U, w - 1, static_cast<Word>((r & 1U) << kTop)) || hit;
    if (w < last_word) hit = gain(i + 1U, w + 1, static_cast<Word>(r >> kTop)) || hit;
    if (y > 0) hit = gain(i - kRow, w, r) || hit;
    if (y + 1 < e.y) hit = gain(i + kRow, w, r) || hit;
    if (z > 0) hit = gain(i - kPlane, w, r) || hit;
    if (z + 1 < e.z) hit = gain(i + kPlane, w, r) || hit;
    if (hit) {
      result = Status::kOk;
      break;
    }
  }
  if (work != nullptr) *work = expansions;
  return result;
}

}  // namespace mpso
