#include <doctest/doctest.h>

#include <cstdint>

#include "mpso/xorshift.hpp"

TEST_CASE("xorshift32 follows Marsaglia's published sequence") {
  // Marsaglia, "Xorshift RNGs" (2003): state 2463534242, shifts 13, 17, 5.
  auto r = mpso::Xorshift32::from_state(2463534242U);
  CHECK(r.next_u32() == 723471715U);
  CHECK(r.next_u32() == 2497366906U);
  CHECK(r.next_u32() == 2064144800U);
  CHECK(r.next_u32() == 2008045182U);
  CHECK(r.next_u32() == 3532304609U);
}

TEST_CASE("seeds are scrambled with fmix32 into a documented sequence") {
  mpso::Xorshift32 one(1U);
  CHECK(one.state() == 0x514E28B7U);
  CHECK(one.next_u32() == 524866043U);
  CHECK(one.next_u32() == 2877414208U);
  CHECK(one.next_u32() == 2380002740U);
  CHECK(one.next_u32() == 2664205378U);
  mpso::Xorshift32 other(12345U);
  CHECK(other.next_u32() == 1255823138U);
  CHECK(other.next_u32() == 134017181U);
  // Seed 0 hashes to 0, the state xorshift cannot leave: it gets Marsaglia's state.
  CHECK(mpso::Xorshift32(0U).state() == mpso::Xorshift32::kZeroSeedState);
  CHECK(mpso::Xorshift32::from_state(0U).state() == mpso::Xorshift32::kZeroSeedState);
}

TEST_CASE("uniform floats are the top 24 bits, exactly") {
  mpso::Xorshift32 a(99U), b(99U);
  for (int i = 0; i < 10000; ++i) {
    const std::uint32_t top = b.next_u32() >> 8U;
    const float u = a.uniform();
    REQUIRE(u >= 0.0F);
    REQUIRE(u < 1.0F);
    // u * 2^24 is an exact integer equal to the generator's top bits.
    REQUIRE(static_cast<std::uint32_t>(u * 16777216.0F) == top);
    REQUIRE(static_cast<float>(top) == u * 16777216.0F);
  }
}

TEST_CASE("below(n) stays in range and covers it") {
  mpso::Xorshift32 r(3U);
  int seen[7] = {};
  for (int i = 0; i < 7000; ++i) {
    const std::uint32_t v = r.below(7U);
    REQUIRE(v < 7U);
    ++seen[v];
  }
  for (int c : seen) CHECK(c > 800);
}
