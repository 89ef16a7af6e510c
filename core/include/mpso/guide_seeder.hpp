// The planner's guide part: runs the guide waves (guide_path.hpp) in the
// caller's scratch and hands their routes to the swarm, one pass per wave:
// pass 0 the face-move wave, pass 1 the 26-move wave. It remembers what the
// routes proved (the goal unreachable) and what they need (how many
// waypoints their turning points take), which decides the planner's final
// status and its run-time waypoint count.
//
// Memory: a GuideWave (a few words) and the caller's GuideScratch. Work: as
// GuideWave, one layer per grow().
#pragma once

#include <cstdint>

#include "mpso/cell.hpp"
#include "mpso/guide_path.hpp"
#include "mpso/vec3.hpp"

namespace mpso {

template <class Grid, int MaxWaypoints>
class GuideSeeder {
 public:
  using Scratch = GuideScratch<Grid>;

  // Forgets the last search; `scratch` may be null (no guide).
  void reset(Scratch* scratch) {
    scratch_ = scratch;
    pass_ = 0;
    tried_ = false;
    unreachable_ = false;
    needed_ = 0;
    over_capacity_ = false;
  }

  bool available() const { return scratch_ != nullptr; }
  bool tried() const { return tried_; }
  int pass() const { return pass_; }

  // Starts pass 0 (face moves) or 1 (26 moves) from the goal.
  void begin(const Grid& grid, const Cell& goal, int pass) {
    tried_ = true;
    pass_ = pass;
    wave_.begin(grid, goal, *scratch_, pass == 0 ? GuideMoves::kFaces : GuideMoves::kAll);
  }

  // One layer; true while the wave goes on.
  bool grow(const Cell& start) { return wave_.grow(start); }

  // After the wave ended: the route's turning points, at most MaxWaypoints
  // (all of them when they fit: then start, out[0..count), goal is
  // collision-free). Returns the count, or -1 when the wave proved the goal
  // unreachable (remembered).
  int take_route(const Cell& start, const Cell& goal, Vec3* out) {
    if (!wave_.reached_start()) {
      unreachable_ = true;
      return -1;
    }
    int turns = 0;
    const int stored = wave_.turning_points(start, goal, out, MaxWaypoints, &turns);
    if (turns > needed_) needed_ = turns;
    if (turns > MaxWaypoints) over_capacity_ = true;
    return stored;
  }

  bool proven_unreachable() const { return unreachable_; }
  // Most turning points of any route taken so far.
  int needed_waypoints() const { return needed_; }
  // A route had more turning points than MaxWaypoints: it was trimmed and may collide.
  bool over_capacity() const { return over_capacity_; }

 private:
  Scratch* scratch_ = nullptr;
  GuideWave<Grid> wave_{};
  int pass_ = 0;
  int needed_ = 0;
  bool tried_ = false;
  bool unreachable_ = false;
  bool over_capacity_ = false;
};

}  // namespace mpso
