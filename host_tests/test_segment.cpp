// The exact segment test against an independent brute-force check, and its
// rules at occupied corners and faces and at the grid's boundary. The walk
// behind it is checked against the one it replaced in test_segment_walk.cpp.
#include <doctest/doctest.h>

#include <cstdint>
#include <limits>
#include <string>

#include "mpso/occupancy_grid.hpp"
#include "mpso/segment.hpp"
#include "mpso/xorshift.hpp"
#include "support/lattice_point_text.hpp"
#include "support/path_validator.hpp"
#include "support/segment_world.hpp"

namespace {

using Grid = mpso_test::SegmentGrid;
using mpso_test::g_segment_world;


void random_world(Grid& g, mpso::Xorshift32& rng, std::uint32_t percent) {
  g.clear();
  const mpso::Cell e = g.extent();
  for (int z = 0; z < e.z; ++z)
    for (int y = 0; y < e.y; ++y)
      for (int x = 0; x < e.x; ++x)
        if (rng.below(100U) < percent) g.set(x, y, z);
}

bool brute(const Grid& g, const mpso::LatticePoint& a, const mpso::LatticePoint& b, std::string* why) {
  const int extent[3] = {g.extent().x, g.extent().y, g.extent().z};
  const double pa[3] = {a.x / 256.0, a.y / 256.0, a.z / 256.0};
  const double pb[3] = {b.x / 256.0, b.y / 256.0, b.z / 256.0};
  const auto blocked = [&g](int x, int y, int z) { return g.blocked(x, y, z); };
  return mpso_test::brute_force_segment_free(blocked, extent, pa, pb, why);
}

// Lattice coordinate inside the volume: cells span [-128, 256 e - 128].
std::int32_t random_coord(mpso::Xorshift32& rng, int extent, int mode) {
  switch (mode) {
    case 0:  // anywhere on the lattice
      return static_cast<std::int32_t>(rng.below(static_cast<std::uint32_t>(256 * extent - 1))) - 127;
    case 1:  // a cell centre
      return 256 * static_cast<std::int32_t>(rng.below(static_cast<std::uint32_t>(extent)));
    default:  // a cell face, edge or corner (a half-integer)
      return 256 * static_cast<std::int32_t>(rng.below(static_cast<std::uint32_t>(extent - 1))) + 128;
  }
}

void check_against_brute_force(std::uint32_t seed, int mode_a, int mode_b, int count) {
  mpso::Xorshift32 rng(seed);
  int free_count = 0, blocked_count = 0;
  for (int i = 0; i < count; ++i) {
    if (i % 50 == 0) random_world(g_segment_world, rng, 4U + rng.below(20U));
    const mpso::Cell e = g_segment_world.extent();
    const int ext[3] = {e.x, e.y, e.z};
    std::int32_t pa[3], pb[3];
    for (int k = 0; k < 3; ++k) {
      pa[k] = random_coord(rng, ext[k], mode_a);
      pb[k] = random_coord(rng, ext[k], mode_b);
    }
    // Half of the pairs share one or two coordinates: axis-aligned and planar segments.
    const std::uint32_t share = rng.below(4U);
    if (share >= 2U) {
      const std::uint32_t k = rng.below(3U);
      pb[k] = pa[k];
      if (share == 3U) pb[(k + 1U) % 3U] = pa[(k + 1U) % 3U];
    }
    const mpso::LatticePoint a{pa[0], pa[1], pa[2]}, b{pb[0], pb[1], pb[2]};
    std::string why;
    const bool expected = brute(g_segment_world, a, b, &why);
    const bool got = mpso::segment_free(g_segment_world, a, b);
    const bool reverse = mpso::segment_free(g_segment_world, b, a);
    CAPTURE(a);
    CAPTURE(b);
    CAPTURE(why);
    REQUIRE(got == expected);
    REQUIRE(reverse == expected);
    (expected ? free_count : blocked_count) += 1;
  }
  // A test that only ever sees one answer proves nothing.
  CHECK(free_count > count / 20);
  CHECK(blocked_count > count / 20);
}

}  // namespace

TEST_CASE("segment test equals brute force on random lattice segments") {
  check_against_brute_force(1U, 0, 0, 3000);
}

TEST_CASE("segment test equals brute force between cell centres (grid moves and diagonals)") {
  check_against_brute_force(2U, 1, 1, 3000);
}

TEST_CASE("segment test equals brute force through faces, edges and corners") {
  check_against_brute_force(3U, 2, 2, 3000);
  check_against_brute_force(4U, 1, 2, 3000);
}

TEST_CASE("grid-diagonal moves obey the no-corner-cutting rule") {
  Grid g;
  g.set(5, 5, 4);
  const auto c = [](int x, int y, int z) { return mpso::LatticePoint{256 * x, 256 * y, 256 * z}; };
  CHECK_FALSE(mpso::segment_free(g, c(4, 4, 4), c(5, 5, 4)));  // ends in the occupied cell
  // The diagonal move (4,5)->(5,6) passes the corner point (4.5, 5.5) shared with
  // the occupied (5,5): a cut corner, so blocked; one row further it is free.
  CHECK_FALSE(mpso::segment_free(g, c(4, 5, 4), c(5, 6, 4)));
  CHECK(mpso::segment_free(g, c(4, 6, 4), c(5, 7, 4)));
  // Straight move along a face of the occupied cell: the half-offset line
  // x = 4.5 touches it; x = 4 does not.
  CHECK(mpso::segment_free(g, c(4, 3, 4), c(4, 7, 4)));
  CHECK_FALSE(mpso::segment_free(g, mpso::LatticePoint{4 * 256 + 128, 3 * 256, 4 * 256},
                                 mpso::LatticePoint{4 * 256 + 128, 7 * 256, 4 * 256}));
  // Through the corner of the occupied cell, diagonally: touches it.
  CHECK_FALSE(mpso::segment_free(g, c(4, 4, 3), mpso::LatticePoint{4 * 256 + 128, 4 * 256 + 128, 3 * 256 + 128}));
}

TEST_CASE("the grid boundary is blocked, the inside up to it is not") {
  Grid g;
  const mpso::LatticePoint inside{0, 0, 0};
  CHECK(mpso::segment_free(g, inside, mpso::LatticePoint{11 * 256, 9 * 256, 7 * 256}));
  // On the volume's face x = -0.5: touches cell x = -1, which is outside.
  CHECK_FALSE(mpso::segment_free(g, inside, mpso::LatticePoint{-128, 0, 0}));
  CHECK_FALSE(mpso::segment_free(g, mpso::LatticePoint{-127, 0, 0}, mpso::LatticePoint{11 * 256 + 128, 0, 0}));
  CHECK(mpso::segment_free(g, mpso::LatticePoint{-127, -127, -127}, mpso::LatticePoint{11 * 256 + 127, 9 * 256 + 127, 7 * 256 + 127}));
  // Float front door: non-finite and far-out points are blocked, lattice floats exact.
  const mpso::Vec3 nan_point(std::numeric_limits<float>::quiet_NaN(), 0.0F, 0.0F);
  CHECK_FALSE(mpso::segment_free(g, mpso::Vec3(0, 0, 0), nan_point));
  CHECK_FALSE(mpso::segment_free(g, mpso::Vec3(0, 0, 0), mpso::Vec3(1e30F, 0, 0)));
  CHECK(mpso::segment_free(g, mpso::Vec3(0, 0, 0), mpso::Vec3(11.49609375F, 0, 0)));
  CHECK_FALSE(mpso::segment_free(g, mpso::Vec3(0, 0, 0), mpso::Vec3(11.5F, 0, 0)));
}

TEST_CASE("blocked cells are counted along the segment") {
  Grid g;
  g.fill_box({{3, 0, 0}, {6, 0, 0}});
  const mpso::LatticePoint a{0, 0, 0}, b{10 * 256, 0, 0};
  CHECK(mpso::count_blocked_cells(g, a, b, 100U) == 4U);
  CHECK(mpso::count_blocked_cells(g, a, b, 2U) == 2U);
  CHECK(mpso::count_blocked_cells(g, a, mpso::LatticePoint{2 * 256, 0, 0}, 100U) == 0U);
  CHECK(mpso::max_segment_events(10 * 256, 0, 0) == 14U);
}
