// What fuzz_core builds from its bytes: cells anywhere (inside, just outside,
// any int now and then), a grid of any extent and occupancy (checked as it is
// built: reset, fill, inflate against their contracts) and Params with any
// values. The oracles of the plan and the segments stay in fuzz_core.cpp.
// Include after the MPSO_FUZZ_GUIDE default (fuzz_core.cpp).
#pragma once

#include <cstdint>

#include "fuzz_input.hpp"
#include "mpso/mpso.hpp"

namespace mpso_fuzz {

using mpso::Cell;
using mpso::Params;
using mpso::Status;


inline bool valid_status(Status s) { return static_cast<unsigned>(s) < mpso::kStatusCount; }

inline void require_valid_status(Status s) {
  require(valid_status(s), "status is not a valid enumerator");
  const char* m = mpso::status_message(s);
  require(m != nullptr && m[0] != '\0', "status has no message");
}

template <class Grid>
int read_coord(Input& in, int capacity) {
  if ((in.u8() & 0xC0U) == 0xC0U) return in.i32();  // anything at all, now and then
  return in.range(-3, capacity + 3);
}

template <class Grid>
Cell read_cell(Input& in) {
  const int x = read_coord<Grid>(in, Grid::kCapacityX);
  const int y = read_coord<Grid>(in, Grid::kCapacityY);
  const int z = read_coord<Grid>(in, Grid::kCapacityZ);
  return Cell{x, y, z};
}

// Extent, occupancy (bitmap and/or boxes, set and clear), then inflate.
template <class Grid>
void build_grid(Input& in, Grid& g) {
  const Cell want = read_cell<Grid>(in);
  const Status rs = g.reset(want.x, want.y, want.z);
  require_valid_status(rs);
  const bool extent_ok = want.x >= 1 && want.y >= 1 && want.z >= 1 && want.x <= Grid::kCapacityX &&
                         want.y <= Grid::kCapacityY && want.z <= Grid::kCapacityZ;
  require((rs == Status::kOk) == extent_ok, "reset() accepts exactly the extents within capacity");
  require(rs == Status::kInvalidExtent || rs == Status::kOk, "reset() returns kOk or kInvalidExtent");
  if (rs != Status::kOk) {
    require(g.reset(Grid::kCapacityX, Grid::kCapacityY, Grid::kCapacityZ) == Status::kOk, "full extent");
  }
  const Cell e = g.extent();

  const std::uint8_t mode = in.u8();
  if ((mode & 1U) != 0U) {  // bitmap, one bit a cell while the input lasts
    std::uint8_t byte = 0U;
    int bit = 8;
    for (int z = 0; z < e.z && in.remaining() > 0U; ++z)
      for (int y = 0; y < e.y; ++y)
        for (int x = 0; x < e.x; ++x) {
          if (bit == 8) {
            byte = in.u8();
            bit = 0;
          }
          g.set(x, y, z, ((static_cast<unsigned>(byte) >> static_cast<unsigned>(bit)) & 1U) != 0U);
          ++bit;
        }
  }
  if ((mode & 2U) != 0U) {  // boxes, possibly inverted or far outside
    const int n = in.u8() % 12;
    for (int i = 0; i < n; ++i) {
      const Cell a = read_cell<Grid>(in);
      const Cell b = read_cell<Grid>(in);
      g.fill_box(mpso::CellBox{a, b}, !in.flag());
    }
  }
  if ((mode & 4U) != 0U) {  // single cells, inside or outside
    const int n = in.u8() % 16;
    for (int i = 0; i < n; ++i) g.set(read_cell<Grid>(in), !in.flag());
  }
  require(g.extent() == e, "filling never changes the extent");

  if ((mode & 8U) != 0U) {
    constexpr int kMaxLine = Grid::kCapacityX > Grid::kCapacityY
                                 ? (Grid::kCapacityX > Grid::kCapacityZ ? Grid::kCapacityX : Grid::kCapacityZ)
                                 : (Grid::kCapacityY > Grid::kCapacityZ ? Grid::kCapacityY : Grid::kCapacityZ);
    const int clearance = (in.u8() & 0xE0U) == 0xE0U ? in.i32() : in.range(-2, kMaxLine + 2);
    const Grid before = g;
    const Status is = g.inflate(clearance);
    require_valid_status(is);
    const bool clearance_ok = clearance >= 0 && clearance <= kMaxLine;
    require((is == Status::kOk) == clearance_ok, "inflate() accepts exactly 0..capacity");
    require(is == Status::kOk || is == Status::kInvalidParameter, "inflate() returns kOk or kInvalidParameter");
    if (is != Status::kOk) {
      require(g.occupied_count() == before.occupied_count(), "refused inflate() changes nothing");
    } else if (clearance <= 1 || Grid::kCellCount <= 512U) {
      // Chebyshev dilation by brute force, inside the extent.
      for (int z = 0; z < e.z; ++z)
        for (int y = 0; y < e.y; ++y)
          for (int x = 0; x < e.x; ++x) {
            bool expect = false;
            for (int dz = -clearance; dz <= clearance && !expect; ++dz)
              for (int dy = -clearance; dy <= clearance && !expect; ++dy)
                for (int dx = -clearance; dx <= clearance && !expect; ++dx)
                  expect = before.contains(x + dx, y + dy, z + dz) && before.blocked(x + dx, y + dy, z + dz);
            require(g.blocked(x, y, z) == expect, "inflate() is the Chebyshev dilation of the obstacles");
          }
    }
  }
}

template <int MaxP, int MaxW>
Params read_params(Input& in) {
  const std::uint8_t preset = in.u8() % 3U;
  Params p = preset == 0U ? mpso::paper_preset() : preset == 1U ? mpso::tuned_preset() : mpso::plain_pso_preset();
  p.max_iterations = static_cast<std::uint16_t>(in.range(0, 24));  // small by default: the fuzzer runs whole plans
  p.particles = static_cast<std::uint16_t>(in.range(1, MaxP));
  p.waypoints = static_cast<std::uint16_t>(in.range(1, MaxW));
  const std::uint16_t mask = in.u16();
  const auto size = [&in](int max) {
    return in.flag() ? in.u16() : static_cast<std::uint16_t>(in.range(0, max + 1));
  };
  if ((mask & 0x0001U) != 0U) p.particles = size(MaxP);
  if ((mask & 0x0002U) != 0U) p.waypoints = size(MaxW);
  if ((mask & 0x0004U) != 0U) p.inertia = in.f32();
  if ((mask & 0x0008U) != 0U) p.inertia_improved = in.f32();
  if ((mask & 0x0010U) != 0U) p.c1 = in.f32();
  if ((mask & 0x0020U) != 0U) p.c2 = in.f32();
  if ((mask & 0x0040U) != 0U) p.max_speed = in.f32();
  if ((mask & 0x0080U) != 0U) p.max_iterations = in.u16();
  if ((mask & 0x0100U) != 0U) p.stall_iterations = size(40);
  if ((mask & 0x0200U) != 0U) p.error_factor = in.f32();
  if ((mask & 0x0400U) != 0U) p.repair_radius = in.flag() ? in.u8() : static_cast<std::uint8_t>(in.range(0, 17));
  if ((mask & 0x0800U) != 0U) {
    const std::uint8_t b = in.u8();
    p.adaptive_inertia = (b & 1U) != 0U;
    p.stop_on_error_factor = (b & 2U) != 0U;
    p.straight_line_particle = (b & 4U) != 0U;
    p.refine_gbest = (b & 8U) != 0U;
  }
  if ((mask & 0x1000U) != 0U) p.max_evaluations = in.flag() ? in.u32() : static_cast<std::uint32_t>(in.range(0, 400));
#if MPSO_FUZZ_GUIDE
  if ((mask & 0x2000U) != 0U) p.guide_after = size(30);
#endif
  if ((mask & 0x4000U) != 0U) {
    // Flight limits: mostly sensible angles, sometimes any float.
    const auto angle = [&in](float hi) { return in.flag() ? in.f32() : static_cast<float>(in.range(0, static_cast<int>(hi) + 1)); };
    p.max_climb_deg = angle(90.0F);
    p.max_descent_deg = angle(90.0F);
    p.max_turn_deg = angle(180.0F);
  }
  return p;
}


}  // namespace mpso_fuzz
