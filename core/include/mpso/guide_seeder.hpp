// The planner's guide part: runs the guide waves (guide_path.hpp) in the
// caller's scratch and hands their routes to the swarm, one pass per wave:
// pass 0 the face-move wave, pass 1 the 26-move wave. It remembers what the
// routes proved (the goal unreachable) and what they need (how many
// waypoints their turning points take), which decides the planner's final
// status and its run-time waypoint count.
//
// Memory: a GuideWave and a GuideTrace (a few words), the route's turning
// points (MaxWaypoints points, 12 bytes each) and the caller's GuideScratch.
// Work: one unit per grow(): a layer of the wave while it grows, then one
// step of the route trace (GuideWave::trace_step), so no unit walks the
// whole route.
#pragma once

#include <cstddef>
#include <cstdint>

#include "mpso/cell.hpp"
#include "mpso/guide_path.hpp"
#include "mpso/point_store.hpp"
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
  Scratch* scratch() const { return scratch_; }
  bool tried() const { return tried_; }
  int pass() const { return pass_; }

  // Starts pass 0 (face moves) or 1 (26 moves) from the goal towards the
  // start; with a region, the wave labels only its cells (GuideWave::begin).
  // The wave is bounded by a limit on the route's length a little above the
  // start's lower-bound distance and kept to a tube around the segment from
  // the goal to the start (guide_bound.hpp); a wave that does not reach the
  // start is begun again with four times the slack and the tube's width,
  // until one reaches it or withheld nothing: only that one ends the search
  // (a proof that the goal is unreachable).
  void begin(const Grid& grid, const Cell& goal, const Cell& start, int pass, const CellBox* region = nullptr) {
    tried_ = true;
    pass_ = pass;
    grid_ = &grid;
    goal_ = goal;
    start_ = start;
    has_region_ = region != nullptr;
    if (has_region_) region_ = *region;
    tries_ = 0;
    const std::uint32_t h = lower_bound_distance(goal, start, pass == 1);
    slack_ = kFirstSlack + h / kSlackShare;
    tube_ = slack_;
    if (!bound_small_worlds_ && extent_words() < kMinBoundedWords) {
      tube_ = 0U;  // a small world: its first try is unbounded (see kMinBoundedWords)
      slack_ = kUnbounded;
    }
    begin_wave();
  }
  // The wave, bounded to a region, stopped growing without reaching the
  // start: the region holds no route, which proves nothing (begin again
  // without it).
  bool region_exhausted() const { return wave_.bounded() && !tracing_ && !wave_.reached_start(); }

  // One unit: a layer of the wave, or once it reached the start a step of
  // the route trace. True while either goes on: then call again; after
  // false, take_route().
  bool grow(const Cell& start) {
    if (!tracing_) {
      if (wave_.grow(start)) return true;
      if (!wave_.reached_start()) {
        if (!wave_.pruned()) return false;  // nothing withheld, by the bound or the tube: a proof
        slack_ = slack_ > kUnbounded / kGrowth ? kUnbounded : slack_ * kGrowth;
        tube_ = tube_ > kUnbounded / kGrowth ? kUnbounded : tube_ * kGrowth;
        begin_wave();
        return true;
      }
      wave_.begin_trace(trace_, start, goal_);
      tracing_ = true;
      return !trace_.done;
    }
    return wave_.trace_step(trace_, MaxWaypoints, [this](int k, const Vec3& p) { route_.col(k) = p; });
  }

  // After grow() returned false: the route's turning points, at most
  // MaxWaypoints (all of them when they fit: then start, out[0..count), goal
  // is collision-free). Returns the count, or -1 when the wave proved the
  // goal unreachable (remembered). Finishes a wave or trace left unfinished.
  int take_route(const Cell& start, const Cell& goal, Vec3* out) {
    static_cast<void>(goal);  // the wave's own (begin()), the same in every caller
    while (grow(start)) {
    }
    if (!wave_.reached_start()) {
      unreachable_ = true;
      return -1;
    }
    const int turns = trace_.total;
    const int stored = turns < 0 ? -1 : trace_.points;
    if (turns > needed_) needed_ = turns;
    if (turns > MaxWaypoints) over_capacity_ = true;
    for (int k = 0; k < stored; ++k) out[k] = route_.col(k);
    return stored;
  }

  // A replan's route from the vehicle without a new wave: the last wave
  // still in the scratch, grown from `goal` (a detour's wave from another
  // cell does not count) over this extent. Its labels are distances on the
  // grid as it was; traced on the grid as it is now, they give a route where
  // the change left a descending chain free, and none where it did not.
  bool holds_wave_to(const Grid& grid, const Cell& goal) const {
    return scratch_ != nullptr && goal_ == goal && wave_.holds(grid, goal, *scratch_);
  }
  // Starts that trace from `start` (holds_wave_to()): grow() steps it; then
  // take_retrace().
  void begin_retrace(const Grid& grid, const Cell& start) {
    wave_.rebind(grid);
    wave_.begin_trace(trace_, start, goal_);
    tracing_ = true;
  }
  // After grow() returned false: the retraced route's turning points (all of
  // them: start, out[0..count), goal is collision-free), or -1 when the trace
  // found no route or its turns do not fit MaxWaypoints. Changes nothing the
  // final status reads.
  int take_retrace(const Cell& start, Vec3* out) {
    while (grow(start)) {
    }
    if (trace_.total < 0 || trace_.total > MaxWaypoints) return -1;
    for (int k = 0; k < trace_.points; ++k) out[k] = route_.col(k);
    return trace_.points;
  }

  // Bounds the waves of worlds under kMinBoundedWords too (the tests of the
  // tries need it on small worlds).
  void bound_small_worlds(bool on) { bound_small_worlds_ = on; }

  bool proven_unreachable() const { return unreachable_; }
  // Waves begun since the last begin(): 1 when the first bound and tube held.
  int tries() const { return tries_; }
  // Most turning points of any route taken so far.
  int needed_waypoints() const { return needed_; }
  // A route had more turning points than MaxWaypoints: it was trimmed and may collide.
  bool over_capacity() const { return over_capacity_; }

 private:
  // The first wave's slack over the lower-bound distance h: kFirstSlack +
  // h / kSlackShare layers, and its tube as many cells across; each try
  // after one that did not reach the start has kGrowth times both. Past
  // kUnbounded the wave has no bound; a tube whose box holds the extent is
  // dropped.
  static constexpr std::uint32_t kFirstSlack = 2U;
  static constexpr std::uint32_t kSlackShare = 32U;
  static constexpr std::uint32_t kUnbounded = std::uint32_t{1} << 26;
  static constexpr std::uint32_t kGrowth = 4U;
  // Below 4,096 row words (32^3 cells) a whole wave costs less than the
  // bounded tries: its bound is tested at every word, and a wave whose route
  // is much longer than its lower bound needs several (Cortex-M4F, paper-env2
  // from the vehicle's cell: 6.86 M instructions bounded, 6.14 M not; its
  // 26-move route is 30 moves where the chessboard distance is 21).
  static constexpr std::size_t kMinBoundedWords = 4096U;

  // The box of the start and the goal grown by the tube holds the extent:
  // the tube withholds nothing there.
  bool tube_holds_extent() const {
    const Cell e = grid_->extent();
    const auto m = static_cast<std::int32_t>(tube_);
    const CellBox c = box_around(start_, goal_, Cell{m, m, m});
    return c.min.x <= 0 && c.min.y <= 0 && c.min.z <= 0 && c.max.x >= e.x - 1 && c.max.y >= e.y - 1 &&
           c.max.z >= e.z - 1;
  }

  // The extent's row words (E in core/README.md's bounds).
  std::size_t extent_words() const {
    constexpr int kBits = Grid::Plane::kWordBits;
    const Cell e = grid_->extent();
    return static_cast<std::size_t>((e.x + kBits - 1) / kBits) * static_cast<std::size_t>(e.y) *
           static_cast<std::size_t>(e.z);
  }

  // Why a tube: a face wave's cells on a shortest route fill the box of the
  // start and the goal (every monotone staircase is one), and a 26-move
  // wave's the double cone between them, while the traced route, which
  // prefers the step most nearly towards the goal, keeps near the segment.
  // On Moving AI A1 the tube takes a 392-cell row's face wave from 235 ms to
  // 28 ms; on 64^3 cities it changes a few routes (seeds 17001-17020: four
  // 0.2-2.4 % longer, none shorter).
  void begin_wave() {
    ++tries_;
    const GuideMoves moves = pass_ == 0 ? GuideMoves::kFaces : GuideMoves::kAll;
    WaveBound bound{start_, lower_bound_distance(goal_, start_, pass_ == 1) + slack_};
    if (tube_ != 0U && tube_holds_extent()) tube_ = 0U;
    bound.tube = static_cast<std::int32_t>(tube_);
    wave_.begin(*grid_, goal_, *scratch_, moves, has_region_ ? &region_ : nullptr,
                slack_ >= kUnbounded && tube_ == 0U ? nullptr : &bound);
    tracing_ = false;
  }

  Scratch* scratch_ = nullptr;
  const Grid* grid_ = nullptr;
  GuideWave<Grid> wave_{};
  GuideTrace trace_{};
  PointStore<MaxWaypoints> route_{};  // the kept turning points, written by the trace
  Cell goal_{0, 0, 0};
  Cell start_{0, 0, 0};
  CellBox region_{{0, 0, 0}, {0, 0, 0}};
  std::uint32_t slack_ = 0;
  std::uint32_t tube_ = 0;  // the tube's width (WaveBound::tube), 0: none
  int tries_ = 0;
  bool bound_small_worlds_ = false;  // false by default: a static planner stays in .bss
  bool has_region_ = false;
  bool tracing_ = false;  // the wave reached the start; grow() steps the trace
  int pass_ = 0;
  int needed_ = 0;
  bool tried_ = false;
  bool unreachable_ = false;
  bool over_capacity_ = false;
};

}  // namespace mpso
