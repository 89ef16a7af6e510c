// One bit per cell of a 3D box, stored as rows of 32-bit words with x along
// the word: the vocabulary that the occupancy grid, the guide waves' labels
// and the segment walk share.
//
// Row (y, z) starts at word row_word(y, z) and takes kWordsPerRow words; cell
// (x, y, z) is bit x % 32 of word row_word(y, z) + x / 32. Rows are padded to
// whole words, so a wave can treat a row as a bit vector (shift by one to
// move along x, AND with the neighbouring rows to move along y and z), and a
// cell's bit index bit_index(x, y, z) = 32 row_word(y, z) + x makes the
// neighbour offsets constants: +-1 (x), +-kRowBits (y), +-kPlaneBits (z).
// 32-bit words because every target's integer unit is at least that wide.
#pragma once

#include <cstddef>
#include <cstdint>

namespace mpso {

template <int NX, int NY, int NZ>
class BitPlane {
  static_assert(NX > 0 && NY > 0 && NZ > 0, "bit plane size must be positive");

 public:
  using Word = std::uint32_t;
  static constexpr int kWordBits = 32;
  static constexpr int kWordsPerRow = (NX + kWordBits - 1) / kWordBits;
  static constexpr std::size_t kRowCount = static_cast<std::size_t>(NY) * static_cast<std::size_t>(NZ);
  static constexpr std::size_t kWordCount = kRowCount * static_cast<std::size_t>(kWordsPerRow);
  static constexpr std::size_t kByteCount = kWordCount * sizeof(Word);
  static constexpr std::size_t kRowBits = static_cast<std::size_t>(kWordsPerRow) * kWordBits;
  static constexpr std::size_t kPlaneBits = kRowBits * static_cast<std::size_t>(NY);

  static constexpr std::size_t row_word(int y, int z) {
    return (static_cast<std::size_t>(z) * NY + static_cast<std::size_t>(y)) * static_cast<std::size_t>(kWordsPerRow);
  }
  static constexpr std::size_t bit_index(int x, int y, int z) {
    return row_word(y, z) * kWordBits + static_cast<std::size_t>(x);
  }

  constexpr bool get(std::size_t bit) const { return ((words_[bit / kWordBits] >> (bit % kWordBits)) & 1U) != 0U; }
  void set(std::size_t bit) { words_[bit / kWordBits] |= Word{1} << (bit % kWordBits); }
  void reset(std::size_t bit) { words_[bit / kWordBits] &= ~(Word{1} << (bit % kWordBits)); }
  constexpr bool get(int x, int y, int z) const { return get(bit_index(x, y, z)); }

  void clear() {
    for (std::size_t i = 0; i < kWordCount; ++i) words_[i] = 0U;
  }

  constexpr Word word(std::size_t i) const { return words_[i]; }
  Word& word(std::size_t i) { return words_[i]; }

  // The bits of word w of a row that lie below x = extent (the rest of the
  // last word is padding, or cells outside a smaller extent).
  static constexpr Word row_mask(int w, int extent) {
    const int below = extent - w * kWordBits;
    return below >= kWordBits ? ~Word{0} : below <= 0 ? Word{0} : (Word{1} << below) - 1U;
  }

 private:
  Word words_[kWordCount]{};
};

}  // namespace mpso
