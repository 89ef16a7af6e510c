// One planning run on a grid of compile-time capacity, and the choice of the
// smallest compiled capacity that holds a scenario.
//
// The grids, the reachability scratch and the planner live in static
// storage, one set per capacity: the Moving AI A1 map alone is 11 MB of bits
// per grid (world, reachability proof, and the guide's two label planes),
// far beyond any stack, and a fixed set of sizes is what a target would have.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "mpso/mpso.hpp"
#include "mpso_host/capacities.hpp"
#include "mpso_host/replan_events.hpp"
#include "mpso_host/result.hpp"
#include "mpso_host/scenario.hpp"

namespace mpso_host {

// Planner capacity of the front end; --particles/--waypoints above it are bad
// input. The waypoint capacity is the room a guide route may take: the search
// raises its waypoint count to the route's turning points, up to this.
constexpr int kMaxParticles = 32;
constexpr int kMaxWaypoints = 64;

// A clearance of `cells` keeps the path that far (Chebyshev, in cells) from
// the obstacles (inflation), the ground (the cells below z = cells) and the
// grid's other five faces, as switched on.
struct Clearance {
  int cells = 0;
  bool obstacles = true;
  bool ground = true;
  bool faces = true;
};

struct RunRequest {
  const Scenario* scenario = nullptr;
  mpso::Params params{};
  std::uint32_t seed = 0;
  Clearance clearance{};
  const std::vector<ReplanEvent>* events = nullptr;  // --events: replans after the plan
};

// Blocks the layers a clearance keeps free of the ground and the faces.
template <class Grid>
void block_border(Grid& grid, const Clearance& c) {
  const mpso::Cell e = grid.extent();
  const int k = c.cells;
  const auto layer = [&grid](int x0, int y0, int z0, int x1, int y1, int z1) {
    if (x0 <= x1 && y0 <= y1 && z0 <= z1) grid.fill_box(mpso::CellBox{{x0, y0, z0}, {x1, y1, z1}});
  };
  const auto clip = [](int v, int hi) { return v < hi ? v : hi; };
  if (c.ground) layer(0, 0, 0, e.x - 1, e.y - 1, clip(k, e.z) - 1);
  if (c.faces) {
    layer(0, 0, 0, clip(k, e.x) - 1, e.y - 1, e.z - 1);
    layer(e.x - clip(k, e.x), 0, 0, e.x - 1, e.y - 1, e.z - 1);
    layer(0, 0, 0, e.x - 1, clip(k, e.y) - 1, e.z - 1);
    layer(0, e.y - clip(k, e.y), 0, e.x - 1, e.y - 1, e.z - 1);
    layer(0, 0, e.z - clip(k, e.z), e.x - 1, e.y - 1, e.z - 1);
  }
}

struct RunOutcome {
  mpso::Status status = mpso::Status::kNotStarted;
  PlanResult result;
  double plan_ms = 0.0;   // planner start + search
  double reach_ms = 0.0;  // reachability proof
  std::string capacity;   // "25x25x25", ...
  std::string detail;     // what a bad-input status refers to, when the status alone does not say
  mpso::StopReason stop = mpso::StopReason::kNone;
  int guide_turns = 0;  // most turning points of a guide route
  int waypoints = 0;    // the search's waypoint count (raised for a guide route)
};

template <int NX, int NY, int NZ>
struct Workspace {
  using Grid = mpso::OccupancyGrid<NX, NY, NZ>;
  using Planner = mpso::Planner<Grid, kMaxParticles, kMaxWaypoints>;
  Grid grid;
  mpso::ReachScratch<Grid> reached;  // reachability proof
  typename Planner::Scratch guide;  // lent to the planner for its guide-route fallback
  Planner planner;
};

// The flight-limit lattice's store (flyable_search.hpp), one for every
// capacity: kFlyableNodes states (36 bytes each) and kFlyableCells cells
// (wide costs: 3 bytes each), from calloc on the first plan with limits, so the pages a
// search does not touch cost nothing and a plan without limits never asks
// for them. Null when the memory is refused.
constexpr std::uint32_t kFlyableNodes = 1U << 22;
constexpr std::uint32_t kFlyableCells = 1U << 24;  // 256^3: larger grids get no lattice search
inline mpso::FlyableStore* flyable_store() {
  static mpso::FlyableStore store{};
  if (store.nodes == nullptr) {
    constexpr std::uint32_t slots = mpso::flyable_detail::slots_for(kFlyableNodes);
    constexpr std::uint32_t planes = 8U;  // wide costs
    constexpr std::uint32_t plane_words = mpso::flyable_plane_words(kFlyableCells);
    // calloc: its untouched pages cost nothing; the store lives as long as the process.
    // NOLINTBEGIN(cppcoreguidelines-no-malloc,cppcoreguidelines-owning-memory)
    void* primitives = std::calloc(mpso::kMaxFlyablePrimitives, sizeof(mpso::FlyablePrimitive));
    void* swept = std::calloc(mpso::kFlyableSweptCells, sizeof(std::int32_t));
    void* nodes = std::calloc(kFlyableNodes, sizeof(mpso::FlyableNode));
    void* slot = std::calloc(slots, sizeof(std::uint32_t));
    void* heap = std::calloc(kFlyableNodes, sizeof(std::uint32_t));
    void* to_goal = std::calloc(kFlyableCells, sizeof(std::uint16_t));
    void* buckets = std::calloc(static_cast<std::size_t>(planes) * plane_words, sizeof(std::uint32_t));
    if (primitives == nullptr || swept == nullptr || nodes == nullptr || slot == nullptr || heap == nullptr ||
        to_goal == nullptr || buckets == nullptr) {
      for (void* p : {primitives, swept, nodes, slot, heap, to_goal, buckets}) std::free(p);
      return nullptr;
    }
    // NOLINTEND(cppcoreguidelines-no-malloc,cppcoreguidelines-owning-memory)
    store = mpso::FlyableStore{static_cast<mpso::FlyablePrimitive*>(primitives),
                               static_cast<std::int32_t*>(swept),
                               mpso::kMaxFlyablePrimitives,
                               mpso::kFlyableSweptCells,
                               static_cast<mpso::FlyableNode*>(nodes),
                               static_cast<std::uint32_t*>(slot),
                               static_cast<std::uint32_t*>(heap),
                               kFlyableNodes,
                               slots - 1U,
                               0U,
                               static_cast<std::uint16_t*>(to_goal),
                               static_cast<std::uint32_t*>(buckets),
                               kFlyableCells,
                               nullptr,
                               nullptr,
                               planes};
  }
  return &store;
}

template <int NX, int NY, int NZ>
Workspace<NX, NY, NZ>& workspace() {
  static Workspace<NX, NY, NZ> ws;  // static storage: never on the stack
  return ws;
}

inline double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

inline const char* replan_kind_name(int kind) {
  static const char* const kNames[] = {"none", "kept", "repaired", "widened", "rerouted"};
  return kind >= 0 && kind < 5 ? kNames[kind] : "none";
}

// --events: for each event the vehicle's point at its fraction of the
// current path, the grid edited, a replan from the cell holding the point
// (seed as the plan's). Stops after a replan without a path.
template <class Planner, class Grid>
void run_events(const RunRequest& req, Planner& planner, Grid& grid, RunOutcome& out) {
  out.result.has_replans = true;
  for (const ReplanEvent& ev : *req.events) {
    ReplanRecord rec;
    rec.at = ev.at;
    mpso::Vec3 pts[Planner::kMaxPathPoints];
    const int n = mpso::best_points(planner, pts, Planner::kMaxPathPoints);
    mpso::Vec3 at;
    const int seg = mpso::segment_along(pts, n, static_cast<float>(ev.at), at);
    const mpso::Cell from = mpso::cell_at(at);
    rec.from[0] = from.x;
    rec.from[1] = from.y;
    rec.from[2] = from.z;
    for (int i = 0; i <= seg && i < n; ++i) rec.flown.push_back({pts[i].x(), pts[i].y(), pts[i].z()});
    rec.flown.push_back({at.x(), at.y(), at.z()});
    // An added box grows by the clearance like the scenario's obstacles (a
    // removed one does not shrink what the clearance grew around it).
    const int grow = req.clearance.obstacles ? req.clearance.cells : 0;
    const mpso::Cell e = grid.extent();
    const int extent[3] = {e.x, e.y, e.z};
    mpso::CellBox clipped{};
    for (const mpso::CellBox& b : ev.add) {
      const mpso::CellBox grown{{b.min.x - grow, b.min.y - grow, b.min.z - grow},
                                {b.max.x + grow, b.max.y + grow, b.max.z + grow}};
      if (clip_box(grown, extent, clipped)) grid.fill_box(clipped);
    }
    for (const mpso::CellBox& b : ev.remove) grid.fill_box(b, false);
    const auto t0 = std::chrono::steady_clock::now();
    const mpso::Status st = planner.replan(grid, from, req.seed);
    rec.time_ms = ms_since(t0);
    const mpso::Progress p = planner.progress();
    rec.status = mpso::status_name(st);
    rec.stop_reason = mpso::stop_reason_name(p.stop_reason);
    rec.kind = replan_kind_name(static_cast<int>(planner.replan_kind()));
    rec.evaluations = p.evaluations;
    if (st == mpso::Status::kOk) {
      rec.length = p.best.length;
      for (int i = 0; i < planner.best_point_count(); ++i) {
        const mpso::Vec3 q = planner.best_point(i);
        rec.waypoints.push_back({q.x(), q.y(), q.z()});
      }
    }
    out.result.replans.push_back(rec);
    if (st != mpso::Status::kOk) break;
  }
}

template <int NX, int NY, int NZ>
RunOutcome run_on(const RunRequest& req) {
  RunOutcome out;
  out.capacity = std::to_string(NX) + "x" + std::to_string(NY) + "x" + std::to_string(NZ);
  out.result.seed = req.seed;
  auto& ws = workspace<NX, NY, NZ>();
  const Scenario& s = *req.scenario;
  out.status = fill_grid(s, ws.grid);
  if (out.status != mpso::Status::kOk) return out;
  const Clearance& clear = req.clearance;
  if (clear.cells > 0 && clear.obstacles) {
    out.status = ws.grid.inflate(clear.cells);
    if (out.status != mpso::Status::kOk) {
      out.detail = "a clearance of " + std::to_string(clear.cells) + " cells is more than this grid's capacity allows";
      return out;
    }
  }
  if (clear.cells > 0) block_border(ws.grid, clear);
  // The planner would report these too; checking first keeps the proof below
  // from running on an input that is wrong anyway.
  if (s.start == s.goal) {
    out.status = mpso::Status::kStartEqualsGoal;
    return out;
  }
  // A preset that traces the guide first proves an unreachable goal with its
  // wave (kUnreachable); the others get the separate proof.
  auto t0 = std::chrono::steady_clock::now();
  if (!req.params.guide_first) {
    out.status = mpso::check_reachable(ws.grid, s.start, s.goal, ws.reached);
    out.reach_ms = ms_since(t0);
    if (out.status != mpso::Status::kOk) return out;
  }

  t0 = std::chrono::steady_clock::now();
  auto& planner = ws.planner;
  out.status = planner.start(ws.grid, s.start, s.goal, req.params, req.seed, &ws.guide,
                             mpso::has_flight_limits(req.params) ? flyable_store() : nullptr);
  if (out.status != mpso::Status::kOk) return out;
  // One evaluation per step: the same search as plan() (the budget only cuts
  // the work into pieces), sampled after every iteration for the plot.
  std::uint32_t last_iteration = 0;
  bool have_initial = false;
  mpso::Status st = mpso::Status::kRunning;
  while (st == mpso::Status::kRunning) {
    st = planner.step(1U);
    const mpso::Progress p = planner.progress();
    if (!have_initial && p.evaluations >= req.params.particles) {
      out.result.convergence.push_back({0U, p.best.blocked_cells, p.best.length});
      have_initial = true;
    }
    if (p.iteration != last_iteration) {
      last_iteration = p.iteration;
      out.result.convergence.push_back({p.iteration, p.best.blocked_cells, p.best.length});
    }
  }
  out.plan_ms = ms_since(t0);
  out.status = st;
  const mpso::Progress p = planner.progress();
  out.result.iterations = p.iteration;
  out.stop = p.stop_reason;
  out.result.evaluations = p.evaluations;
  out.guide_turns = planner.guide_turns();
  out.waypoints = planner.waypoints();
  if (st == mpso::Status::kOk) {
    out.result.length = p.best.length;
    for (int i = 0; i < planner.best_point_count(); ++i) {
      const mpso::Vec3 q = planner.best_point(i);
      out.result.waypoints.push_back({q.x(), q.y(), q.z()});
    }
  }
  if (req.events != nullptr && st == mpso::Status::kOk) run_events(req, planner, ws.grid, out);
  return out;
}

// Runs on the first capacity (mpso_host/capacities.hpp) that holds the
// scenario. False when none does.
inline bool run_smallest(const RunRequest& req, RunOutcome& out) {
  return with_smallest_capacity(*req.scenario, [&](auto shape) {
    out = run_on<decltype(shape)::x, decltype(shape)::y, decltype(shape)::z>(req);
  });
}

}  // namespace mpso_host
