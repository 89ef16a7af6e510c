// The lattice of motion primitives of the limit-aware search
// (flyable_search.hpp), made from the flight limits (FlyableLattice):
//  - a move goes from a cell centre c to c + d, d a primitive integer vector
//    (gcd 1) of the block [-K, K]^3, whose climb or descent is within the
//    limit, and whose straight segment is free by the exact segment rule
//    (segment.hpp);
//  - a state is (cell, the last move's d); two consecutive moves are allowed
//    when the turn between them is within the turn limit; the first move from
//    the start has no turn, nor has the goal (as in flight_limits.hpp);
//  - K = 2 (98 directions of the 5x5x5 block) unless a climb or descent limit
//    is below the block's gentlest slope (19.47 degrees) or the turn limit
//    below its finest turn (15.79): then K = 3 (gentlest 13.26, finest 5.77)
//    or K = 4 (10.02, 2.70). Below 10.02 degrees the lattice has no move that
//    climbs (or descends), below 2.70 none that turns within the limit:
//    decides() is false then (for a climb, when the start and goal are at
//    different heights), and an exhausted search proves nothing.
#pragma once

#include <cmath>
#include <cstdint>

#include "mpso/cell.hpp"
#include "mpso/flight_limits.hpp"
#include "mpso/flyable_store.hpp"
#include "mpso/vec3.hpp"

namespace mpso {

// The motion primitives allowed by the climb and descent limits, kept in
// the caller's store (a planner without one pays nothing for them).
class FlyableLattice {
 public:
  // False when the lattice has more moves than `capacity` (the table then
  // holds the first `capacity` of them: not a lattice to search).
  bool build(const FlightLimits& limits, FlyablePrimitive* table, std::uint32_t capacity) {
    primitives_ = table;
    for (int i = 0; i < 49; ++i) root_[i] = std::sqrt(static_cast<float>(i));
    half_ = 2;
    // The gentlest climb of block K is 1 / sqrt(2 K^2) (the move (K, K, 1)),
    // its finest turn that between (K, K, K - 1) and the next direction in.
    while (half_ < 4 && (too_gentle(limits, 1) || too_gentle(limits, -1) || too_fine(limits))) ++half_;
    turns_fit_ = !too_fine(limits);
    count_ = 0;
    climbs_ = false;
    descends_ = false;
    const int k = half_;
    for (int dz = -k; dz <= k; ++dz)
      for (int dy = -k; dy <= k; ++dy)
        for (int dx = -k; dx <= k; ++dx) {
          if (gcd(gcd(abs_of(dx), abs_of(dy)), abs_of(dz)) != 1) continue;
          const Vec3 d(static_cast<float>(dx), static_cast<float>(dy), static_cast<float>(dz));
          if (limits.segment_excess(Vec3::Zero(), d) != 0.0F) continue;
          if (static_cast<std::uint32_t>(count_) == capacity) return false;
          FlyablePrimitive& p = primitives_[count_++];
          p.d[0] = static_cast<std::int8_t>(dx);
          p.d[1] = static_cast<std::int8_t>(dy);
          p.d[2] = static_cast<std::int8_t>(dz);
          p.length2 = static_cast<std::uint8_t>(dx * dx + dy * dy + dz * dz);
          climbs_ = climbs_ || dz > 0;
          descends_ = descends_ || dz < 0;
        }
    return true;
  }

  int size() const { return count_; }
  int half() const { return half_; }
  const FlyablePrimitive& operator[](int i) const { return primitives_[i]; }
  float length(int i) const { return root_[primitives_[i].length2]; }
  Vec3 direction(int i) const {
    return Vec3(static_cast<float>(primitives_[i].d[0]), static_cast<float>(primitives_[i].d[1]),
                static_cast<float>(primitives_[i].d[2]));
  }
  // The lattice can join start and goal heights and turn within the limit
  // at all: then an exhausted search is a proof.
  bool decides(const Cell& start, const Cell& goal) const {
    return turns_fit_ && (goal.z <= start.z || climbs_) && (goal.z >= start.z || descends_);
  }

 private:
  static int abs_of(int v) { return v < 0 ? -v : v; }
  static int gcd(int a, int b) {
    while (b != 0) {
      const int t = a % b;
      a = b;
      b = t;
    }
    return a;
  }
  // Every climbing (sign 1) or descending (-1) move of block half_ breaks the
  // limit, while the next block would have one within it.
  bool too_gentle(const FlightLimits& limits, int sign) const {
    const float k = static_cast<float>(half_);
    const Vec3 gentlest(k, k, static_cast<float>(sign));
    return limits.segment_excess(Vec3::Zero(), gentlest) != 0.0F;
  }

  // Even the block's finest turn (15.79, 5.77, 2.70 degrees for K = 2, 3, 4)
  // breaks the turn limit: the lattice could fly straight lines only.
  bool too_fine(const FlightLimits& limits) const {
    const float k = static_cast<float>(half_);
    const Vec3 u(k, k, k - 1.0F);
    const Vec3 v = half_ == 2 ? Vec3(1.0F, 1.0F, 1.0F) : Vec3(k - 1.0F, k - 1.0F, k - 2.0F);
    return limits.turn_excess(u, v) != 0.0F;
  }

  FlyablePrimitive* primitives_ = nullptr;
  float root_[49] = {};  // sqrt(0..48), correctly rounded on every target (IEEE sqrt)
  int count_ = 0;
  int half_ = 0;  // build() sets it
  bool climbs_ = false;
  bool descends_ = false;
  bool turns_fit_ = false;
};

}  // namespace mpso
