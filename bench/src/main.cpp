// mpso-bench: runs every planner on every scenario family and writes raw CSV
// (runs.csv, anytime.csv, memory.csv, scaling.csv) into --out; bench/report.py
// turns them into report.md and SVG plots. bench/run.sh does both.
//
// Every returned path is verified here, independently of the planner that
// produced it: it must start at S, end at D, lie on the 1/256 lattice and
// every segment must pass mpso::segment_free on the core's own grid.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <system_error>

#include <sys/resource.h>
#include <time.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli_support.hpp"
#include "mpso/mpso.hpp"
#include "mpso_bench/grid_search.hpp"
#include "mpso_bench/world.hpp"
#include "mpso_host/capacities.hpp"
#include "mpso_host/scenario.hpp"
#include "mpso_host/worldgen.hpp"
#if MPSO_BENCH_HAVE_OMPL
#include "ompl_runner.hpp"
#endif

namespace mb = mpso_bench;
using mb::World;
using Clock = std::chrono::steady_clock;

namespace {

// --- configuration -----------------------------------------------------------

#if MPSO_BENCH_HAVE_OMPL
constexpr double kPlanShare = mb::kOmplPlanShare;
#else
constexpr double kPlanShare = 0.0;  // no OMPL peers
#endif

const char* const kFamilies[] = {"paper", "urban", "walls", "sealed", "slabs", "movingai", "scaling"};

struct Config {
  // Never a committed folder by default: bench/run.sh writes bench/results only when asked.
  std::string out = "mpso-bench-out";
  std::string movingai_dir = MPSO_MOVINGAI_DIR;
  bool quick = false;
  bool progress = true;  // only when stderr is a terminal, and not with --no-progress
  bool ompl = true;
  std::vector<int> sizes{25, 64, 128};
  int urban = 50;
  int walls = 50;
  int sealed = 5;
  int slabs = 50;
  int first = 0;  // seed of the first generated world per family and size
  int walls_max_edge = 64;   // walls at 128^3 cost Theta* minutes per world
  int sealed_max_edge = 64;  // a sealed goal makes the grid searches fill the whole world
  int movingai_stride = 100;  // every K-th row; 0 = skip
  int movingai_limit = 0;     // at most this many rows (0 = all sampled)
  double movingai_max_optimal = 0.0;  // only rows up to this optimal length (0 = all)
  std::vector<int> scaling_sizes{25, 32, 48, 64, 96, 128, 192, 256};
  int scaling = 2;
  int repeats = 3;
  std::vector<double> budgets_ms{1.0, 10.0, 100.0};
  double ompl_plan_share = kPlanShare;  // simplified OMPL variants: share of the budget for solve()
  // Scratch is lent on grids up to this many cells (0: every grid, the default,
  // as mpso-plan does).
  double guide_max_cells = 0.0;
  std::string families = "paper,urban,walls,sealed,slabs,movingai,scaling";
  bool has(const std::string& f) const { return ("," + families + ",").find("," + f + ",") != std::string::npos; }
};

// --- output ------------------------------------------------------------------

struct Row {
  std::string family, world, planner;
  int edge = 0;
  double budget_ms = 0.0;  // 0 = runs to its own end
  bool returned = false;   // the planner said it has a path
  bool valid = false;      // ... and the path passed the independent check
  double length = 0.0, theta = 0.0, astar = 0.0, optimum = 0.0;
  std::uint64_t evals = 0;
  double time_ms = 0.0;
  double cpu_ms = 0.0;
  std::size_t mem_bytes = 0;
  std::string mem_kind;
  int iterations = 0;
  std::string stop;
};

class Csv {
 public:
  bool open(const std::string& path, const std::string& header) {
    f_.open(path);
    f_ << header << "\n";
    return static_cast<bool>(f_);
  }
  template <class... T>
  void row(const T&... v) {
    bool first = true;
    ((f_ << (first ? "" : ",") << v, first = false), ...);
    f_ << "\n";
    f_.flush();
  }
  // False once a write failed (a full disk): the run goes on, its exit status says so.
  bool ok() const { return static_cast<bool>(f_); }

 private:
  std::ofstream f_;
};

Csv g_runs, g_anytime, g_memory;
int g_violations = 0;
bool g_progress = false;  // a \r progress line is on stderr
bool g_expect_path = true;  // of the world being run
double g_guide_max_cells = 0.0;

void emit(const Row& r) {
  g_runs.row(r.family, r.world, r.edge, r.planner, r.budget_ms, r.returned ? 1 : 0, r.valid ? 1 : 0, r.length, r.theta,
             r.astar, r.optimum, r.evals, r.time_ms, r.mem_bytes, r.mem_kind, r.iterations, r.stop, r.cpu_ms);
  const auto violation = [&](const char* what) {
    ++g_violations;
    std::fprintf(stderr, "%s%s: %s on %s\n", g_progress ? "\n" : "", what, r.planner.c_str(), r.world.c_str());
  };
  if (r.returned && !r.valid) violation("INVALID PATH");
  if (!g_expect_path && r.returned) violation("PATH RETURNED FOR A SEALED GOAL");
  const bool reference = r.planner == "astar" || r.planner == "thetastar";
  if (reference && g_expect_path && !r.valid) violation("GRID REFERENCE FOUND NO PATH");
  if (r.planner == "astar" && r.optimum > 0.0 && r.valid && std::fabs(r.length - r.optimum) > 1e-6 * r.optimum)
    violation("A* DIFFERS FROM THE LISTED OPTIMUM");
}

class ProgressBar {
 public:
  void begin(std::size_t total, bool on) {
    total_ = total;
    done_ = 0;
    on_ = on;
    t0_ = Clock::now();
  }
  void tick(const std::string& label) {
    ++done_;
    if (!on_) return;
    const int width = 30;
    const int fill = total_ == 0 ? width : static_cast<int>(width * done_ / total_);
    const double el = std::chrono::duration<double>(Clock::now() - t0_).count();
    std::fprintf(stderr, "\r[%-*s] %zu/%zu %5.0fs %-28s", width, std::string(static_cast<std::size_t>(fill), '#').c_str(),
                 done_, total_, el, label.c_str());
    if (done_ == total_) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }

 private:
  std::size_t total_ = 0, done_ = 0;
  bool on_ = true;
  Clock::time_point t0_;
};
ProgressBar g_bar;

// --- measuring ---------------------------------------------------------------

// CPU time of this thread: robust against the other jobs sharing the machine.
double cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

long proc_status_kb(const char* key) {
  std::ifstream f("/proc/self/status");
  std::string line;
  const std::size_t n = std::strlen(key);
  while (std::getline(f, line))
    if (line.compare(0, n, key) == 0) return std::atol(line.c_str() + n + 1);
  return -1;
}

// Runs f in a forked child and returns the growth of its peak resident set
// (VmHWM after f minus VmRSS before it, peak reset through clear_refs) in bytes.
long child_peak_growth(const std::function<void()>& f) {
  int fd[2];
  if (pipe(fd) != 0) return -1;
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    { std::ofstream c("/proc/self/clear_refs"); c << "5"; }
    const long base = proc_status_kb("VmRSS:");
    f();
    const long peak = proc_status_kb("VmHWM:");
    const long growth = (peak - base) * 1024L;
    ssize_t w = write(fd[1], &growth, sizeof growth);
    (void)w;
    _exit(0);
  }
  close(fd[1]);
  long growth = -1;
  if (read(fd[0], &growth, sizeof growth) != static_cast<ssize_t>(sizeof growth)) growth = -1;
  close(fd[0]);
  int st = 0;
  waitpid(pid, &st, 0);
  return growth;
}

// --- verification --------------------------------------------------------------

template <class G>
bool verify(const G& grid, const std::vector<mpso::Vec3>& pts, const mpso::Cell& s, const mpso::Cell& d, double& length) {
  length = 0.0;
  if (pts.size() < 2) return false;
  const auto at = [](const mpso::Vec3& p, const mpso::Cell& c) {
    return p.x() == static_cast<float>(c.x) && p.y() == static_cast<float>(c.y) && p.z() == static_cast<float>(c.z);
  };
  if (!at(pts.front(), s) || !at(pts.back(), d)) return false;
  for (const auto& p : pts)
    for (int a = 0; a < 3; ++a)
      if (mpso::snap_to_lattice(p(a)) != p(a)) return false;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (!mpso::segment_free(grid, pts[i - 1], pts[i])) return false;
    const double dx = static_cast<double>(pts[i].x()) - static_cast<double>(pts[i - 1].x());
    const double dy = static_cast<double>(pts[i].y()) - static_cast<double>(pts[i - 1].y());
    const double dz = static_cast<double>(pts[i].z()) - static_cast<double>(pts[i - 1].z());
    length += std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  return true;
}

std::vector<mpso::Vec3> to_points(const std::vector<mpso::Cell>& cells) {
  std::vector<mpso::Vec3> v;
  for (const auto& c : cells) v.push_back(mpso::cell_centre(c));
  return v;
}

// --- planners ------------------------------------------------------------------

constexpr double kLongRunMs = 200.0;

struct Refs {
  double theta = 0.0, astar = 0.0;
};

template <class G>
Refs run_grid_refs(const World& w, const mb::BitGrid& bg, const G& cg, int repeats, int edge) {
  Refs refs;
  for (int which = 0; which < 2; ++which) {
    const bool theta = which == 1;
    mb::GridSearchResult res;
    std::vector<double> times, cpus;
    for (int k = 0; k < repeats; ++k) {
      const auto t0 = Clock::now();
      const double c0 = cpu_ms();
      res = theta ? mb::theta_star(bg, w.scenario.start, w.scenario.goal) : mb::astar(bg, w.scenario.start, w.scenario.goal);
      cpus.push_back(cpu_ms() - c0);
      times.push_back(ms_since(t0));
      if (times.back() > kLongRunMs) break;  // long runs are timed once: their noise is small
    }
    Row r;
    r.family = w.family;
    r.world = w.scenario.name;
    r.edge = edge;
    r.planner = theta ? "thetastar" : "astar";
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
    r.optimum = w.listed_optimum;
    (theta ? refs.theta : refs.astar) = r.valid ? r.length : 0.0;
    r.theta = refs.theta;
    r.astar = refs.astar;
    emit(r);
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
bool lends_scratch(const G& cg, const mpso::Params& params) {
  const mpso::Cell e = cg.extent();
  const double cells = static_cast<double>(e.x) * static_cast<double>(e.y) * static_cast<double>(e.z);
  return (params.guide_first || params.guide_after != 0U) && (g_guide_max_cells <= 0.0 || cells <= g_guide_max_cells);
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
                   std::uint32_t seed, int repeats, const Refs& refs, int edge, bool traced) {
  using P = mpso::Planner<G, NP, NW>;
  static P planner;  // static storage: the planner is large for the stack on small targets, as on the host
  typename P::Scratch* scratch = lends_scratch(cg, params) ? &guide_scratch<G>() : nullptr;
  std::vector<double> times, cpus;
  mpso::Status st = mpso::Status::kNotStarted;
  for (int k = 0; k < repeats; ++k) {
    const auto t0 = Clock::now();
    const double c0 = cpu_ms();
    st = planner.plan(cg, w.scenario.start, w.scenario.goal, params, seed, scratch);
    cpus.push_back(cpu_ms() - c0);
    times.push_back(ms_since(t0));
    if (times.back() > kLongRunMs) break;
  }
  const mpso::Progress pr = planner.progress();
  Row r;
  r.family = w.family;
  r.world = w.scenario.name;
  r.edge = edge;
  r.planner = name;
  r.returned = st == mpso::Status::kOk;
  std::vector<mpso::Vec3> pts;
  for (int i = 0; i < planner.best_point_count(); ++i) pts.push_back(planner.best_point(i));
  double len = 0.0;
  r.valid = r.returned && verify(cg, pts, w.scenario.start, w.scenario.goal, len);
  r.length = r.valid ? len : 0.0;
  r.theta = refs.theta;
  r.astar = refs.astar;
  r.optimum = w.listed_optimum;
  r.evals = pr.evaluations;
  r.time_ms = median(times);
  r.cpu_ms = median(cpus);
  r.mem_bytes = static_footprint<P>(cg, scratch != nullptr);
  r.mem_kind = "static";
  r.iterations = pr.iteration;
  r.stop = mpso::stop_reason_name(pr.stop_reason);
  emit(r);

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

// --- one world -------------------------------------------------------------------

struct WorldPlan {
  bool refs = true, mpso = true, plain = true, ompl = true, anytime = true, memory = false;
};

template <class G>
void run_world(const World& w, const mb::BitGrid& bg, const G& cg, const Config& cfg, std::uint32_t seed,
               const WorldPlan& plan) {
  const int edge = w.scenario.extent[0];
  g_expect_path = w.expect_path;
  Refs refs;
  if (plan.refs) refs = run_grid_refs(w, bg, cg, cfg.repeats, edge);
  MpsoTrace tuned, paper;
  if (plan.mpso) {
    tuned = run_mpso<G, kTuned.particles, kTunedWaypointCapacity>(w, cg, "mpso-tuned", kTuned, seed, cfg.repeats, refs, edge,
                                                           plan.anytime);
    paper = run_mpso<G, kPaper.particles, kPaper.waypoints>(w, cg, "mpso-paper", kPaper, seed, cfg.repeats, refs, edge,
                                                           plan.anytime);
  }
  if (plan.plain)
    run_mpso<G, kPlain.particles, kPlain.waypoints>(w, cg, "pso-plain", kPlain, seed, cfg.repeats, refs, edge, false);
  // Best OMPL length at the largest budget: the simplified variants are the
  // reference for the equal-time comparison, the raw ones are kept beside them.
  double ompl_best = 0.0, ompl_raw_best = 0.0;
  std::string ompl_best_name = "none", ompl_raw_best_name = "none";
#if MPSO_BENCH_HAVE_OMPL
  if (plan.ompl && cfg.ompl) {
    for (const mb::OmplPlanner p : mb::kOmplPlanners) {
      for (const bool simplify : {false, true}) {
        for (const double b : cfg.budgets_ms) {
          const mb::OmplResult o = mb::run_ompl(bg, w.scenario.start, w.scenario.goal, p, b / 1000.0, simplify, cfg.ompl_plan_share);
          Row r;
          r.family = w.family;
          r.world = w.scenario.name;
          r.edge = edge;
          r.planner = mb::ompl_planner_name(p, simplify);
          r.budget_ms = b;
          r.returned = o.exact;
          double len = 0.0;
          r.valid = o.exact && verify(cg, o.path, w.scenario.start, w.scenario.goal, len);
          r.length = r.valid ? len : 0.0;
          r.theta = refs.theta;
          r.astar = refs.astar;
          r.optimum = w.listed_optimum;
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
          emit(r);
          double& best = simplify ? ompl_best : ompl_raw_best;
          std::string& best_name = simplify ? ompl_best_name : ompl_raw_best_name;
          if (b == cfg.budgets_ms.back() && r.valid && (best == 0.0 || r.length < best)) {
            best = r.length;
            best_name = r.planner;
          }
        }
      }
    }
  }
#endif
  if (plan.mpso && plan.anytime) {
    // MPSO at the same wall-time budgets (from the traced run), and the time it
    // needs to reach the best simplified (and the best raw) OMPL length of the largest budget.
    for (int k = 0; k < 2; ++k) {
      const MpsoTrace& t = k == 0 ? tuned : paper;
      for (const double b : cfg.budgets_ms) {
        Row r;
        r.family = w.family;
        r.world = w.scenario.name;
        r.edge = edge;
        r.planner = k == 0 ? "mpso-tuned" : "mpso-paper";
        r.budget_ms = b;
        r.length = t.length_at(b);
        r.returned = r.valid = r.length > 0.0;  // trace points are verified feasible by the planner's own cost
        r.theta = refs.theta;
        r.astar = refs.astar;
        r.optimum = w.listed_optimum;
        r.time_ms = std::min(b, t.points.empty() ? b : t.points.back().first);
        r.mem_kind = "static";
        emit(r);
      }
      g_anytime.row(w.family, w.scenario.name, edge, k == 0 ? "mpso-tuned" : "mpso-paper", ompl_best, ompl_best_name,
                    t.points.empty() ? 0.0 : t.points.back().second, t.points.empty() ? -1.0 : t.points.back().first,
                    ompl_best > 0.0 ? t.time_to(ompl_best * (1.0 + 1e-9)) : -1.0, ompl_raw_best, ompl_raw_best_name,
                    ompl_raw_best > 0.0 ? t.time_to(ompl_raw_best * (1.0 + 1e-9)) : -1.0);
    }
  }
  if (plan.memory) {
    // Peak resident growth of one run per planner, each in its own child process.
    // The growth of an empty child (page faults of the measurement itself) is subtracted.
    static const long floor_bytes = child_peak_growth([] {});
    const auto measure = [&](const std::string& name, const std::function<void()>& f, std::size_t counted) {
      g_memory.row(w.family, edge, name, std::max(0L, child_peak_growth(f) - floor_bytes), counted);
    };
    measure("astar", [&] { (void)mb::astar(bg, w.scenario.start, w.scenario.goal); }, 0);
    measure("thetastar", [&] { (void)mb::theta_star(bg, w.scenario.start, w.scenario.goal); }, 0);
    using PT = mpso::Planner<G, kTuned.particles, kTunedWaypointCapacity>;
    const bool lend = lends_scratch(cg, kTuned);
    measure("mpso-tuned", [&] {
      static PT p;
      (void)p.plan(cg, w.scenario.start, w.scenario.goal, kTuned, seed, lend ? &guide_scratch<G>() : nullptr);
    }, static_footprint<PT>(cg, lend));
#if MPSO_BENCH_HAVE_OMPL
    if (cfg.ompl)
      for (const mb::OmplPlanner p : mb::kOmplPlanners)
        for (const bool simplify : {false, true})
          measure(mb::ompl_planner_name(p, simplify), [&] {
            (void)mb::run_ompl(bg, w.scenario.start, w.scenario.goal, p, cfg.budgets_ms.back() / 1000.0, simplify, cfg.ompl_plan_share);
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

bool run_any(const World& w, const Config& cfg, std::uint32_t seed, const WorldPlan& plan) {
  mb::BitGrid bg;
  if (mpso_host::fill_grid(w.scenario, bg) != mpso::Status::kOk) return false;
  bool filled = false;
  (void)mpso_host::with_smallest_capacity(w.scenario, [&](auto shape) {
    auto& cg = core_grid<decltype(shape)>();
    filled = mpso_host::fill_grid(w.scenario, cg) == mpso::Status::kOk;
    if (filled) run_world(w, bg, cg, cfg, seed, plan);
  });
  return filled;
}

// A generated world of one of mpso_host::kWorldFamilies.
World generated(const std::string& family, int edge, std::uint32_t seed) {
  World w;
  (void)mpso_host::generate_world(family, edge, seed, w.scenario);  // the families are the generator's own
  w.family = family;
  w.expect_path = family != "sealed";
  return w;
}

World paper_world(const mpso::EnvironmentSpec& e) {
  World w;
  w.scenario = mpso_host::scenario_from_environment(e);
  w.family = "paper";
  return w;
}

// The command line (CLI11, port/host/src/cli_support.hpp): strict numbers,
// --help and --version exit 0, anything unknown is exit 2 with one line.
// --quick sets smaller counts; an option given beside it still wins.
// Returns -1 to go on, else the exit status.
int parse_command_line(int argc, char** argv, Config& cfg) {
  namespace cli = mpso_host::cli;
  CLI::App app{
      "mpso-bench: every planner on every scenario family, raw CSV into --out (bench/run.sh also writes "
      "the report)",
      "mpso-bench"};
  app.set_version_flag("--version", cli::version_line("mpso-bench"), "Print the version and exit");
  app.set_help_flag("-h,--help", "Print this help and exit");
  char share[160];
  (void)std::snprintf(share, sizeof share,
                      "OMPL planners run raw and simplified (\"+simplify\": solve() for F of each budget, default "
                      "%.2f, then OMPL's PathSimplifier for the rest of the same budget).\n",
                      kPlanShare);
  app.footer(mpso_host::capacity_help_line() + share +
             "Exit status: 0 done, 1 a violation (a path that fails the independent check, a world that fits no\n"
             "grid) or a CSV file that could not be written, 2 bad options, no output folder or not enough memory.\n");
  std::vector<std::string> families;
  for (const char* f : kFamilies) families.emplace_back(f);
  const auto count = [](long long hi) { return cli::Integer(0, hi); };
  std::string sizes = "25,64,128", scaling_sizes = "25,32,48,64,96,128,192,256", budgets = "1,10,100";
  CLI::Option* quick = app.add_flag("--quick", cfg.quick, "smoke run: a few small worlds per family, seconds");
  app.add_option("--out", cfg.out, "folder for runs.csv, anytime.csv, memory.csv (made if missing)")
      ->type_name("DIR")
      ->check(cli::FileName())
      ->capture_default_str();
  app.add_option("--families", cfg.families, "families to run: " + cli::join(families))
      ->type_name("LIST")
      ->check(cli::WordList(families))
      ->capture_default_str();
  CLI::Option* o_sizes = app.add_option("--sizes", sizes, "edges of the generated worlds")
                             ->type_name("LIST")
                             ->check(cli::IntegerList(mpso_host::kWorldMinEdge, 256))
                             ->capture_default_str();
  CLI::Option* o_urban = app.add_option("--urban", cfg.urban, "urban worlds per size")
                             ->type_name("N")
                             ->transform(count(100000))
                             ->capture_default_str();
  CLI::Option* o_walls = app.add_option("--walls", cfg.walls, "walls-with-windows worlds per size")
                             ->type_name("N")
                             ->transform(count(100000))
                             ->capture_default_str();
  CLI::Option* o_sealed = app.add_option("--sealed", cfg.sealed, "sealed-goal worlds per size")
                              ->type_name("N")
                              ->transform(count(100000))
                              ->capture_default_str();
  CLI::Option* o_slabs = app.add_option("--slabs", cfg.slabs, "floating-slab worlds per size")
                             ->type_name("N")
                             ->transform(count(100000))
                             ->capture_default_str();
  app.add_option("--first", cfg.first, "seed of the first generated world per family and size")
      ->type_name("SEED")
      ->transform(count(1000000000))
      ->capture_default_str();
  CLI::Option* o_repeats = app.add_option("--repeats", cfg.repeats, "timed repeats per run (median)")
                               ->type_name("R")
                               ->transform(cli::Integer(1, 1000))
                               ->capture_default_str();
  app.add_option("--walls-max-edge", cfg.walls_max_edge, "largest edge for walls worlds")
      ->type_name("E")
      ->transform(count(1024))
      ->capture_default_str();
  app.add_option("--sealed-max-edge", cfg.sealed_max_edge, "largest edge for sealed worlds")
      ->type_name("E")
      ->transform(count(1024))
      ->capture_default_str();
  CLI::Option* o_stride = app.add_option("--movingai-stride", cfg.movingai_stride, "every K-th A1 row, 0 = none")
                              ->type_name("K")
                              ->transform(count(1000000000))
                              ->capture_default_str();
  CLI::Option* o_limit = app.add_option("--movingai-limit", cfg.movingai_limit, "at most N A1 rows, 0 = all sampled")
                             ->type_name("N")
                             ->transform(count(1000000000))
                             ->capture_default_str();
  CLI::Option* o_optimal = app.add_option("--movingai-max-optimal", cfg.movingai_max_optimal,
                                          "only A1 rows up to this optimal length, 0 = all")
                               ->type_name("L")
                               ->transform(cli::Real(0.0, 1e9, "cells"))
                               ->capture_default_str();
  app.add_option("--movingai-dir", cfg.movingai_dir, "folder with A1.3dmap and A1.3dmap.3dscen")
      ->type_name("DIR")
      ->check(cli::FileName())
      ->capture_default_str();
  CLI::Option* o_scaling = app.add_option("--scaling", cfg.scaling, "urban worlds per scaling edge")
                               ->type_name("N")
                               ->transform(count(1000))
                               ->capture_default_str();
  CLI::Option* o_scaling_sizes = app.add_option("--scaling-sizes", scaling_sizes, "edges of the scaling study")
                                     ->type_name("LIST")
                                     ->check(cli::IntegerList(mpso_host::kWorldMinEdge, 256))
                                     ->capture_default_str();
  CLI::Option* o_budgets = app.add_option("--budgets", budgets, "wall-time budgets, ms (OMPL, anytime MPSO)")
                               ->type_name("LIST")
                               ->check(cli::RealList(0.001, 1e6, "milliseconds"))
                               ->capture_default_str();
  app.add_option("--ompl-plan-share", cfg.ompl_plan_share, "share of each budget for OMPL's solve() (+simplify)")
      ->type_name("F")
      ->transform(cli::Real(0.0, 1.0, ""))
      ->capture_default_str();
  app.add_option("--guide-max-cells", cfg.guide_max_cells,
                 "lend the guide scratch only up to this many cells, 0 = always")
      ->type_name("C")
      ->transform(cli::Real(0.0, 1e12, "cells"))
      ->capture_default_str();
  bool no_ompl = false, no_progress = false;
  app.add_flag("--no-ompl", no_ompl, "leave the OMPL peers out")->disable_flag_override();
  app.add_flag("--no-progress", no_progress, "no progress line (there is none when stderr is not a terminal)")
      ->disable_flag_override();
  quick->disable_flag_override();

  const cli::Parsed p = cli::parse(app, argc, argv, "argument");
  if (p.stop && p.exit_code == 0) return std::fputs(p.text.c_str(), stdout) < 0 ? 1 : 0;  // and guarded_main's check
  if (p.stop) {
    (void)std::fprintf(stderr, "mpso-bench: %s\n", p.text.c_str());
    return 2;
  }
  const auto ints = [](const std::string& text) {
    std::vector<int> v;
    for (const long long x : cli::integer_list(text)) v.push_back(static_cast<int>(x));
    return v;
  };
  cfg.sizes = ints(sizes);
  cfg.scaling_sizes = ints(scaling_sizes);
  cfg.budgets_ms = cli::real_list(budgets);
  if (cfg.quick) {
    const auto unless_given = [](CLI::Option* o, auto& field, auto value) {
      if (o->count() == 0) field = value;
    };
    unless_given(o_sizes, cfg.sizes, std::vector<int>{25});
    unless_given(o_urban, cfg.urban, 2);
    unless_given(o_walls, cfg.walls, 2);
    unless_given(o_sealed, cfg.sealed, 2);
    unless_given(o_slabs, cfg.slabs, 2);
    unless_given(o_stride, cfg.movingai_stride, 97);
    unless_given(o_limit, cfg.movingai_limit, 3);
    unless_given(o_optimal, cfg.movingai_max_optimal, 60.0);
    unless_given(o_scaling_sizes, cfg.scaling_sizes, std::vector<int>{25, 32});
    unless_given(o_scaling, cfg.scaling, 1);
    unless_given(o_repeats, cfg.repeats, 1);
    unless_given(o_budgets, cfg.budgets_ms, std::vector<double>{1.0, 5.0});
  }
  cfg.ompl = !no_ompl;
  cfg.progress = !no_progress && isatty(STDERR_FILENO) == 1;
  return -1;
}

}  // namespace

int bench_main(int argc, char** argv) {
  Config cfg;
  const int parsed = parse_command_line(argc, argv, cfg);
  if (parsed >= 0) return parsed;
#if MPSO_BENCH_HAVE_OMPL
  mb::ompl_seed(12345U);
#else
  cfg.ompl = false;
#endif
  g_guide_max_cells = cfg.guide_max_cells;
  g_progress = cfg.progress;
  std::error_code ec;
  std::filesystem::create_directories(cfg.out, ec);
  if (ec) {
    mpso_host::cli::print_error("mpso-bench", "cannot make the output folder " + cfg.out + ": " + ec.message());
    return 2;
  }
  const bool opened =
      g_runs.open(
          cfg.out + "/runs.csv",
          "family,world,edge,planner,budget_ms,returned,valid,length,theta,astar,optimum,evals,time_ms,mem_bytes,"
          "mem_kind,iterations,stop,cpu_ms") &&
      g_anytime.open(cfg.out + "/anytime.csv",
                     "family,world,edge,planner,ompl_best,ompl_best_planner,mpso_final,mpso_final_ms,"
                     "mpso_time_to_ompl_best_ms,ompl_raw_best,ompl_raw_best_planner,mpso_time_to_ompl_raw_best_ms") &&
      g_memory.open(cfg.out + "/memory.csv", "family,edge,planner,rss_growth_bytes,static_bytes");
  if (!opened) {
    mpso_host::cli::print_error("mpso-bench", "cannot write the CSV files in " + cfg.out);
    return 2;
  }

  // The work list, so the progress bar knows its length.
  struct Job {
    World w;
    std::uint32_t seed = 1;
    WorldPlan plan;
  };
  std::vector<Job> jobs;
  if (cfg.has("paper")) {
    jobs.push_back({paper_world(mpso::kPaperEnv1), 1U, {}});
    jobs.push_back({paper_world(mpso::kPaperEnv2), 2U, {}});
  }
  for (const int n : cfg.sizes) {
    for (const std::string fam : {"urban", "walls", "sealed", "slabs"}) {
      if (!cfg.has(fam)) continue;
      if (fam == "walls" && n > cfg.walls_max_edge) continue;
      if (fam == "sealed" && n > cfg.sealed_max_edge) continue;
      const int count = fam == "urban" ? cfg.urban : fam == "walls" ? cfg.walls : fam == "sealed" ? cfg.sealed : cfg.slabs;
      for (int k = cfg.first; k < cfg.first + count; ++k) {
        Job j;
        j.w = generated(fam, n, static_cast<std::uint32_t>(k));
        j.seed = static_cast<std::uint32_t>(k + 1);
        j.plan.memory = fam == "urban" && k == 0;
        j.plan.anytime = fam != "sealed";
        jobs.push_back(j);
      }
    }
  }
  if (cfg.has("scaling"))
    for (const int n : cfg.scaling_sizes)
      for (int k = 0; k < cfg.scaling; ++k) {
        Job j;
        j.w = generated("urban", n, static_cast<std::uint32_t>(1000 + k));
        j.w.family = "scaling";
        j.seed = static_cast<std::uint32_t>(k + 1);
        j.plan.plain = false;
        j.plan.ompl = false;
        j.plan.anytime = false;
        j.plan.memory = k == 0;
        jobs.push_back(j);
      }
  // Moving AI rows share one map, read by the same strict reader as mpso-plan's.
  mpso_host::Scenario a1;
  std::vector<mpso_host::MovingAiRow> rows;
  std::vector<std::size_t> picked;
  if (cfg.has("movingai") && cfg.movingai_stride > 0) {
    const std::string map = cfg.movingai_dir + "/A1.3dmap";
    std::string e = mpso_host::load_movingai_map(map, a1);
    if (e.empty()) e = mpso_host::load_movingai_rows(map + ".3dscen", map, a1.extent, rows);
    if (e.empty()) {
      for (std::size_t i = 0; i < rows.size(); i += static_cast<std::size_t>(cfg.movingai_stride)) {
        if (cfg.movingai_limit > 0 && picked.size() >= static_cast<std::size_t>(cfg.movingai_limit)) break;
        if (cfg.movingai_max_optimal > 0.0 && rows[i].optimal > cfg.movingai_max_optimal) continue;
        picked.push_back(i);
      }
    } else {
      std::fprintf(stderr, "Moving AI family skipped: %s\n", mpso_host::visible(e).c_str());
    }
  }

  g_bar.begin(jobs.size() + picked.size(), cfg.progress);
  for (const Job& j : jobs) {
    if (!run_any(j.w, cfg, j.seed, j.plan)) {
      ++g_violations;
      std::fprintf(stderr, "%sWORLD DOES NOT FIT THE BENCH'S GRIDS: %s\n", g_progress ? "\n" : "",
                   j.w.scenario.name.c_str());
    }
    g_bar.tick(j.w.scenario.name);
  }
  if (!picked.empty()) {
    // The map's cells stay in the grids; each World carries start/goal only.
    mb::BitGrid bg;
    bool filled = false;
    (void)mpso_host::with_smallest_capacity(a1, [&](auto shape) {
      auto& cg = core_grid<decltype(shape)>();
      filled = mpso_host::fill_grid(a1, bg) == mpso::Status::kOk && mpso_host::fill_grid(a1, cg) == mpso::Status::kOk;
      for (std::size_t k = 0; filled && k < picked.size(); ++k) {
        const std::size_t i = picked[k];
        World w;
        w.family = "movingai";
        w.scenario.name = "A1-" + std::to_string(i);
        w.scenario.extent[0] = a1.extent[0];
        w.scenario.extent[1] = a1.extent[1];
        w.scenario.extent[2] = a1.extent[2];
        w.scenario.start = rows[i].start;
        w.scenario.goal = rows[i].goal;
        w.listed_optimum = rows[i].optimal;
        WorldPlan p;
        p.memory = k == 0;
        run_world(w, bg, cg, cfg, static_cast<std::uint32_t>(i + 1), p);
        g_bar.tick(w.scenario.name);
      }
    });
    if (!filled) {
      std::fprintf(stderr, "the Moving AI map does not fit the tools' grids (%s)\n", mpso_host::capacity_list().c_str());
      return 1;
    }
  }
  if (!g_runs.ok() || !g_anytime.ok() || !g_memory.ok()) {
    mpso_host::cli::print_error("mpso-bench", "cannot write the CSV files in " + cfg.out + " (are they complete?)");
    return mpso_host::cli::kExitOutputFailed;
  }
  std::fprintf(stderr, "wrote %s/{runs,anytime,memory}.csv; %d violations\n", cfg.out.c_str(), g_violations);
  return g_violations == 0 ? 0 : 1;
}

int main(int argc, char** argv) { return mpso_host::cli::guarded_main("mpso-bench", bench_main, argc, argv); }
