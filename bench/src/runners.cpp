#include "runners.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <utility>

#include "measuring.hpp"
#include "mpso/mpso.hpp"
#include "mpso_bench/grid_search.hpp"
#include "mpso_host/capacities.hpp"
#include "path_check.hpp"
#if MPSO_BENCH_HAVE_OMPL
#include "ompl_runner.hpp"
#endif

namespace mpso_bench {
namespace {

template <class G>
Refs run_grid_refs(const World& w, const BitGrid& bg, const G& cg, int repeats, int edge, Output& out) {
  Refs refs;
  for (int which = 0; which < 2; ++which) {
    const bool theta = which == 1;
    GridSearchResult res;
    std::vector<double> times, cpus;
    for (int k = 0; k < repeats; ++k) {
      const auto t0 = Clock::now();
      const double c0 = cpu_ms();
      res = theta ? theta_star(bg, w.scenario.start, w.scenario.goal) : astar(bg, w.scenario.start, w.scenario.goal);
      cpus.push_back(cpu_ms() - c0);
      times.push_back(ms_since(t0));
      if (times.back() > kLongRunMs) break;
    }
    Row r = row_for(w, edge, theta ? "thetastar" : "astar", refs);
    r.returned = res.found;
    double len = 0.0;
    r.valid = res.found && verify(cg, to_points(res.path), w.scenario.start, w.scenario.goal, len);
    r.length = res.found ? res.length : 0.0;
    r.evals = res.segment_checks;
    r.time_ms = median(times);
    r.cpu_ms = median(cpus);
    r.mem_bytes = res.peak_bytes + bg.bytes();
    r.mem_kind = "counted";
    r.iterations = static_cast<int>(std::min<std::uint64_t>(res.expansions, 2000000000ULL));
    (theta ? refs.theta : refs.astar) = r.valid ? r.length : 0.0;
    r.theta = refs.theta;
    r.astar = refs.astar;
    out.emit(r);
  }
  return refs;
}

struct MpsoTrace {
  std::vector<std::pair<double, double>> points;  // (ms, best feasible length) at each improvement
  double length_at(double ms) const {
    double best = 0.0;
    for (const auto& p : points)
      if (p.first <= ms) best = p.second;
    return best;  // 0 = no feasible path yet
  }
  double time_to(double target) const {
    for (const auto& p : points)
      if (p.second <= target) return p.first;
    return -1.0;
  }
};

// Whether a preset gets the guide scratch on this grid: only when it uses
// it, and only up to --guide-max-cells when that is set.
template <class G>
bool lends_scratch(const G& cg, const mpso::Params& params, double guide_max_cells) {
  const mpso::Cell e = cg.extent();
  const double cells = static_cast<double>(e.x) * static_cast<double>(e.y) * static_cast<double>(e.z);
  return (params.guide_first || params.guide_after != 0U) && (guide_max_cells <= 0.0 || cells <= guide_max_cells);
}

// The core's whole footprint for an exact-fit capacity: the planner, the grid
// bits (rows of 32-bit words) and, when lent, the guide scratch (two planes
// of the grid's layout plus two bits per row word).
template <class P, class G>
std::size_t static_footprint(const G& cg, bool lend) {
  const mpso::Cell e = cg.extent();
  const std::size_t words = static_cast<std::size_t>(e.y) * static_cast<std::size_t>(e.z) *
                            ((static_cast<std::size_t>(e.x) + 31U) / 32U);
  const std::size_t plane = 4U * words;
  const std::size_t scratch = 2U * plane + 2U * 4U * ((words + 31U) / 32U);
  return sizeof(P) + plane + (lend ? scratch : 0U);
}

// The presets, and exact-fit planner capacities for them; the tuned preset's
// waypoint capacity is the room its guide routes may take (as in mpso-plan).
constexpr mpso::Params kTuned = mpso::tuned_preset();
constexpr int kTunedWaypointCapacity = 64;
constexpr mpso::Params kPaper = mpso::paper_preset();
constexpr mpso::Params kPlain = mpso::plain_pso_preset();

template <class G>
typename mpso::GuideScratch<G>& guide_scratch() {
  static mpso::GuideScratch<G> s;  // static storage, as on a target
  return s;
}

// Runs one preset; a planner of exactly the preset's capacity (particles,
// waypoints) is used, so sizeof() is the footprint a target would compile.
template <class G, int NP, int NW>
MpsoTrace run_mpso(const World& w, const G& cg, const std::string& name, const mpso::Params& params,
                   std::uint32_t seed, const Config& cfg, const Refs& refs, int edge, bool traced, Output& out) {
  using P = mpso::Planner<G, NP, NW>;
  static P planner;  // static storage: the planner is large for the stack on small targets, as on the host
  typename P::Scratch* scratch = lends_scratch(cg, params, cfg.guide_max_cells) ? &guide_scratch<G>() : nullptr;
  std::vector<double> times, cpus;
  mpso::Status st = mpso::Status::kNotStarted;
  for (int k = 0; k < cfg.repeats; ++k) {
    const auto t0 = Clock::now();
    const double c0 = cpu_ms();
    st = planner.plan(cg, w.scenario.start, w.scenario.goal, params, seed, scratch);
    cpus.push_back(cpu_ms() - c0);
    times.push_back(ms_since(t0));
    if (times.back() > kLongRunMs) break;
  }
  const mpso::Progress pr = planner.progress();
  Row r = row_for(w, edge, name, refs);
  r.returned = st == mpso::Status::kOk;
  std::vector<mpso::Vec3> pts;
  for (int i = 0; i < planner.best_point_count(); ++i) pts.push_back(planner.best_point(i));
  double len = 0.0;
  r.valid = r.returned && verify(cg, pts, w.scenario.start, w.scenario.goal, len);
  r.length = r.valid ? len : 0.0;
  r.evals = pr.evaluations;
  r.time_ms = median(times);
  r.cpu_ms = median(cpus);
  r.mem_bytes = static_footprint<P>(cg, scratch != nullptr);
  r.mem_kind = "static";
  r.iterations = pr.iteration;
  r.stop = mpso::stop_reason_name(pr.stop_reason);
  out.emit(r);

  MpsoTrace trace;
  if (!traced) return trace;
  // The same run again, one evaluation per step, timing each improvement.
  if (planner.start(cg, w.scenario.start, w.scenario.goal, params, seed, scratch) != mpso::Status::kOk) return trace;
  const auto t0 = Clock::now();
  float last = INFINITY;
  while (planner.step(1) == mpso::Status::kRunning) {
    const mpso::PathCost c = planner.best_cost();
    if (c.feasible() && c.length < last) {
      last = c.length;
      trace.points.emplace_back(ms_since(t0), static_cast<double>(c.length));
    }
  }
  const mpso::PathCost c = planner.best_cost();
  if (c.feasible() && c.length < last) trace.points.emplace_back(ms_since(t0), static_cast<double>(c.length));
  return trace;
}

// Best OMPL length at the largest budget, and the planner that had it.
struct OmplBest {
  double length = 0.0;
  std::string name = "none";
};

#if MPSO_BENCH_HAVE_OMPL
// Every OMPL planner at every budget, raw and simplified; the best of each at
// the largest budget into `best` (simplified) and `raw_best`.
template <class G>
void run_ompl_peers(const World& w, const BitGrid& bg, const G& cg, const Config& cfg, const Refs& refs, int edge,
                    Output& out, OmplBest& best, OmplBest& raw_best) {
  for (const OmplPlanner p : kOmplPlanners) {
    for (const bool simplify : {false, true}) {
      for (const double b : cfg.budgets_ms) {
        const OmplResult o = run_ompl(bg, w.scenario.start, w.scenario.goal, p, b / 1000.0, simplify, cfg.ompl_plan_share);
        Row r = row_for(w, edge, ompl_planner_name(p, simplify), refs);
        r.budget_ms = b;
        r.returned = o.exact;
        double len = 0.0;
        r.valid = o.exact && verify(cg, o.path, w.scenario.start, w.scenario.goal, len);
        r.length = r.valid ? len : 0.0;
        r.evals = o.collision_checks;
        r.time_ms = o.solve_ms;
        r.cpu_ms = o.solve_cpu_ms;
        r.mem_kind = "rss";
        if (simplify) {
          // stop: what the simplifier did; iterations: its calls undone because
          // their result failed the exact segment rule.
          r.stop = o.outcome;
          r.iterations = o.rejected_steps;
        }
        out.emit(r);
        OmplBest& to = simplify ? best : raw_best;
        if (b == cfg.budgets_ms.back() && r.valid && (to.length == 0.0 || r.length < to.length)) {
          to.length = r.length;
          to.name = r.planner;
        }
      }
    }
  }
}
#endif

template <class G>
void run_world(const World& w, const BitGrid& bg, const G& cg, const Config& cfg, std::uint32_t seed,
               const WorldPlan& plan, Output& out) {
  const int edge = w.scenario.extent[0];
  out.expect_path = w.expect_path;
  Refs refs;
  if (plan.refs) refs = run_grid_refs(w, bg, cg, cfg.repeats, edge, out);
  MpsoTrace tuned, paper;
  if (plan.mpso) {
    tuned = run_mpso<G, kTuned.particles, kTunedWaypointCapacity>(w, cg, "mpso-tuned", kTuned, seed, cfg, refs, edge,
                                                                  plan.anytime, out);
    paper = run_mpso<G, kPaper.particles, kPaper.waypoints>(w, cg, "mpso-paper", kPaper, seed, cfg, refs, edge,
                                                            plan.anytime, out);
  }
  if (plan.plain)
    run_mpso<G, kPlain.particles, kPlain.waypoints>(w, cg, "pso-plain", kPlain, seed, cfg, refs, edge, false, out);
  // Best OMPL length at the largest budget: the simplified variants are the
  // reference for the equal-time comparison, the raw ones are kept beside them.
  OmplBest ompl_best, ompl_raw_best;
#if MPSO_BENCH_HAVE_OMPL
  if (plan.ompl && cfg.ompl) run_ompl_peers(w, bg, cg, cfg, refs, edge, out, ompl_best, ompl_raw_best);
#endif
  if (plan.mpso && plan.anytime) {
    // MPSO at the same wall-time budgets (from the traced run), and the time it
    // needs to reach the best simplified (and the best raw) OMPL length of the largest budget.
    for (int k = 0; k < 2; ++k) {
      const MpsoTrace& t = k == 0 ? tuned : paper;
      const char* const name = k == 0 ? "mpso-tuned" : "mpso-paper";
      for (const double b : cfg.budgets_ms) {
        Row r = row_for(w, edge, name, refs);
        r.budget_ms = b;
        r.length = t.length_at(b);
        r.returned = r.valid = r.length > 0.0;  // trace points are verified feasible by the planner's own cost
        r.time_ms = std::min(b, t.points.empty() ? b : t.points.back().first);
        r.mem_kind = "static";
        out.emit(r);
      }
      const auto time_to = [&t](const OmplBest& o) {
        return o.length > 0.0 ? t.time_to(o.length * (1.0 + 1e-9)) : -1.0;
      };
      out.anytime.row(w.family, w.scenario.name, edge, name, ompl_best.length, ompl_best.name,
                      t.points.empty() ? 0.0 : t.points.back().second, t.points.empty() ? -1.0 : t.points.back().first,
                      time_to(ompl_best), ompl_raw_best.length, ompl_raw_best.name, time_to(ompl_raw_best));
    }
  }
  if (plan.memory) {
    // Peak resident growth of one run per planner, each in its own child process.
    // The growth of an empty child (page faults of the measurement itself) is subtracted.
    static const long floor_bytes = child_peak_growth([] {});
    const auto measure = [&](const std::string& name, const std::function<void()>& f, std::size_t counted) {
      out.memory.row(w.family, edge, name, std::max(0L, child_peak_growth(f) - floor_bytes), counted);
    };
    measure("astar", [&] { (void)astar(bg, w.scenario.start, w.scenario.goal); }, 0);
    measure("thetastar", [&] { (void)theta_star(bg, w.scenario.start, w.scenario.goal); }, 0);
    using PT = mpso::Planner<G, kTuned.particles, kTunedWaypointCapacity>;
    const bool lend = lends_scratch(cg, kTuned, cfg.guide_max_cells);
    measure("mpso-tuned", [&] {
      static PT p;
      (void)p.plan(cg, w.scenario.start, w.scenario.goal, kTuned, seed, lend ? &guide_scratch<G>() : nullptr);
    }, static_footprint<PT>(cg, lend));
#if MPSO_BENCH_HAVE_OMPL
    if (cfg.ompl)
      for (const OmplPlanner p : kOmplPlanners)
        for (const bool simplify : {false, true})
          measure(ompl_planner_name(p, simplify), [&] {
            (void)run_ompl(bg, w.scenario.start, w.scenario.goal, p, cfg.budgets_ms.back() / 1000.0, simplify, cfg.ompl_plan_share);
          }, 0);
#endif
  }
}

// Core grids of the tools' capacities (mpso_host/capacities.hpp), in static
// storage; a world uses the smallest that fits, as in mpso-plan.
template <class Shape>
mpso::OccupancyGrid<Shape::x, Shape::y, Shape::z>& core_grid() {
  static mpso::OccupancyGrid<Shape::x, Shape::y, Shape::z> g;
  return g;
}

}  // namespace

bool run_any(const World& w, const Config& cfg, std::uint32_t seed, const WorldPlan& plan, Output& out) {
  BitGrid bg;
  if (mpso_host::fill_grid(w.scenario, bg) != mpso::Status::kOk) return false;
  bool filled = false;
  (void)mpso_host::with_smallest_capacity(w.scenario, [&](auto shape) {
    auto& cg = core_grid<decltype(shape)>();
    filled = mpso_host::fill_grid(w.scenario, cg) == mpso::Status::kOk;
    if (filled) run_world(w, bg, cg, cfg, seed, plan, out);
  });
  return filled;
}

bool run_movingai(const mpso_host::Scenario& map, const std::vector<mpso_host::MovingAiRow>& rows,
                  const std::vector<std::size_t>& picked, const Config& cfg, Output& out, ProgressBar& bar) {
  // The map's cells stay in the grids; each World carries start/goal only.
  BitGrid bg;
  bool filled = false;
  (void)mpso_host::with_smallest_capacity(map, [&](auto shape) {
    auto& cg = core_grid<decltype(shape)>();
    filled = mpso_host::fill_grid(map, bg) == mpso::Status::kOk && mpso_host::fill_grid(map, cg) == mpso::Status::kOk;
    for (std::size_t k = 0; filled && k < picked.size(); ++k) {
      const std::size_t i = picked[k];
      World w;
      w.family = "movingai";
      w.scenario.name = "A1-" + std::to_string(i);
      w.scenario.extent[0] = map.extent[0];
      w.scenario.extent[1] = map.extent[1];
      w.scenario.extent[2] = map.extent[2];
      w.scenario.start = rows[i].start;
      w.scenario.goal = rows[i].goal;
      w.listed_optimum = rows[i].optimal;
      WorldPlan p;
      p.memory = k == 0;
      run_world(w, bg, cg, cfg, static_cast<std::uint32_t>(i + 1), p, out);
      bar.tick(w.scenario.name);
    }
  });
  return filled;
}

}  // namespace mpso_bench
