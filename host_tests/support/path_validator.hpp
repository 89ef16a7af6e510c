// Independent check of the segment rule, for tests only.
//
// Shares no code with core/segment.hpp: for every cell near the segment it
// decides "does the closed segment meet this closed unit cube?" with the slab
// method in exact rational arithmetic (64-bit cross products, exact for every grid size the core accepts), so a bug in
// the core's traversal cannot hide behind the same bug here. Slow by design.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

namespace mpso_test {

using i64 = std::int64_t;
// Cross products of lattice spans: at most (2^21)^2 = 2^42 for any grid the core accepts.
using wide = std::int64_t;

// Exact lattice index of v in 1/256 cells, or false when v is not on it.
inline bool exact_lattice(double v, i64& out) {
  const double s = v * 256.0;
  if (!std::isfinite(s) || std::fabs(s) > 1e15 || std::floor(s) != s) return false;
  out = static_cast<i64>(s);
  return true;
}

// Does the closed segment p0-p1 (shifted units: cell i spans [256i, 256(i+1)])
// meet the closed cube of cell c? Slab method: the parameter interval of each
// axis is [num_lo/den, num_hi/den]; intersect them all with [0, 1].
inline bool segment_meets_cell(const i64 p0[3], const i64 p1[3], const i64 c[3]) {
  // Running intersection [lo_n/lo_d, hi_n/hi_d] with positive denominators.
  wide lo_n = 0, lo_d = 1, hi_n = 1, hi_d = 1;
  for (int a = 0; a < 3; ++a) {
    const i64 box_lo = c[a] * 256, box_hi = (c[a] + 1) * 256;
    const i64 d = p1[a] - p0[a];
    if (d == 0) {
      if (p0[a] < box_lo || p0[a] > box_hi) return false;
      continue;
    }
    wide n0 = box_lo - p0[a], n1 = box_hi - p0[a], den = d;
    if (den < 0) { n0 = -n0; n1 = -n1; den = -den; }
    if (n0 > n1) { const wide t = n0; n0 = n1; n1 = t; }
    if (n0 * lo_d > lo_n * den) { lo_n = n0; lo_d = den; }
    if (n1 * hi_d < hi_n * den) { hi_n = n1; hi_d = den; }
  }
  return lo_n * hi_d <= hi_n * lo_d;
}

// `Blocked(x, y, z)` answers for cells inside the extent [0, ex) x [0, ey) x [0, ez).
// Returns true when the segment is free under the rule; `why` says what failed.
template <class Blocked>
bool brute_force_segment_free(const Blocked& blocked, const int extent[3], const double a[3],
                              const double b[3], std::string* why = nullptr) {
  i64 p0[3], p1[3];
  for (int i = 0; i < 3; ++i) {
    if (!exact_lattice(a[i], p0[i]) || !exact_lattice(b[i], p1[i])) {
      if (why) *why = "coordinate not on the 1/256 lattice";
      return false;
    }
    p0[i] += 128;
    p1[i] += 128;
    const i64 limit = static_cast<i64>(extent[i]) * 256;
    if (p0[i] <= 0 || p1[i] <= 0 || p0[i] >= limit || p1[i] >= limit) {
      if (why) *why = "segment touches the grid boundary";
      return false;
    }
  }
  i64 lo[3], hi[3];
  for (int i = 0; i < 3; ++i) {
    const i64 m = p0[i] < p1[i] ? p0[i] : p1[i];
    const i64 M = p0[i] < p1[i] ? p1[i] : p0[i];
    lo[i] = m / 256 - 1;
    hi[i] = M / 256 + 1;
    if (lo[i] < 0) lo[i] = 0;
    if (hi[i] > extent[i] - 1) hi[i] = extent[i] - 1;
  }
  for (i64 z = lo[2]; z <= hi[2]; ++z)
    for (i64 y = lo[1]; y <= hi[1]; ++y)
      for (i64 x = lo[0]; x <= hi[0]; ++x) {
        const i64 c[3] = {x, y, z};
        if (blocked(static_cast<int>(x), static_cast<int>(y), static_cast<int>(z)) &&
            segment_meets_cell(p0, p1, c)) {
          if (why) *why = "segment touches occupied cell (" + std::to_string(x) + "," + std::to_string(y) + "," + std::to_string(z) + ")";
          return false;
        }
      }
  return true;
}

}  // namespace mpso_test
