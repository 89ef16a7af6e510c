// The replan measurement on the Moving AI A1 map (issue 18), the same cases
// as replan_bar.c on the 64^3 worlds: plan a row's start to its goal, take
// the vehicle at 30 % of the path, add a 7x7x7 box centred on the path at
// 55 % (case A) or a 3x3x3 box in the grid corner farthest from the path
// (case B), replan from the vehicle's cell, then a cold plan from the same
// cell on the same grid. One line per row and case, in replan_bar.c's
// format, for bench/replan/run.py. Every replanned path is checked by
// host_tests/support/path_validator.hpp's brute-force rule.
//
//   mpso-replan-a1 MAP.3dmap SCEN.3dscen FIRST STRIDE COUNT
//
// The core directly (the C API holds at most the capacities it is built
// for), the tuned preset, seed 1, one run each: a long A1 row plans in
// seconds.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "mpso/mpso.hpp"
#include "mpso_host/scenario.hpp"
#include "support/path_validator.hpp"

namespace {

using Grid = mpso::OccupancyGrid<896, 390, 255>;
using Planner = mpso::Planner<Grid, 10, 64>;

// What one run holds, static (the grid's bits alone are 11 MB).
struct Run {
  Grid grid;
  Planner::Scratch scratch;
  Planner planner;
};
Run g_run;

double now_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool path_free(const Planner& p) {
  const mpso::Cell e = g_run.grid.extent();
  const int extent[3] = {e.x, e.y, e.z};
  const auto blocked = [](int x, int y, int z) { return g_run.grid.blocked(mpso::Cell{x, y, z}); };
  for (int i = 0; i + 1 < p.best_point_count(); ++i) {
    const mpso::Vec3 a = p.best_point(i), b = p.best_point(i + 1);
    const double pa[3] = {a.x(), a.y(), a.z()}, pb[3] = {b.x(), b.y(), b.z()};
    if (!mpso_test::brute_force_segment_free(blocked, extent, pa, pb)) return false;
  }
  return p.best_point_count() >= 2;
}

mpso::Cell cell_along(const Planner& p, float fraction) {
  mpso::Vec3 pts[Planner::kMaxPathPoints];
  return mpso::cell_at(mpso::point_along(pts, mpso::best_points(p, pts, Planner::kMaxPathPoints), fraction));
}

// Of the grid's 8 corner boxes (3x3x3), the one farthest from the path.
mpso::CellBox far_box(const Planner& p) {
  const mpso::Cell e = g_run.grid.extent();
  mpso::CellBox best{{0, 0, 0}, {2, 2, 2}};
  float best_d = -1.0F;
  for (int k = 0; k < 8; ++k) {
    const mpso::Cell lo{(k & 1) != 0 ? e.x - 3 : 0, (k & 2) != 0 ? e.y - 3 : 0, (k & 4) != 0 ? e.z - 3 : 0};
    const mpso::Vec3 centre(static_cast<float>(lo.x + 1), static_cast<float>(lo.y + 1), static_cast<float>(lo.z + 1));
    float d = 1e30F;
    for (int i = 0; i < p.best_point_count(); ++i) d = std::fmin(d, (p.best_point(i) - centre).norm());
    if (d > best_d) {
      best_d = d;
      best = mpso::CellBox{lo, {lo.x + 2, lo.y + 2, lo.z + 2}};
    }
  }
  return best;
}

// The cells of `box` inside the grid that were free (to clear them again).
std::vector<mpso::Cell> free_cells_of(const mpso::CellBox& box) {
  std::vector<mpso::Cell> cells;
  for (int z = box.min.z; z <= box.max.z; ++z)
    for (int y = box.min.y; y <= box.max.y; ++y)
      for (int x = box.min.x; x <= box.max.x; ++x) {
        const mpso::Cell c{x, y, z};
        if (g_run.grid.contains(c) && !g_run.grid.blocked(c)) cells.push_back(c);
      }
  return cells;
}

void run_case(const std::string& name, const mpso_host::MovingAiRow& row, bool cut) {
  const mpso::Params params = mpso::tuned_preset();
  const char which = cut ? 'A' : 'B';
  mpso::Status s = g_run.planner.plan(g_run.grid, row.start, row.goal, params, 1U, &g_run.scratch);
  if (s != mpso::Status::kOk) {
    std::printf("world=%s case=%c status=first_plan_%s\n", name.c_str(), which, mpso::status_name(s));
    return;
  }
  const mpso::Cell from = cell_along(g_run.planner, 0.3F);
  const mpso::Cell c = cell_along(g_run.planner, 0.55F);
  const mpso::CellBox box = cut ? mpso::CellBox{{c.x - 3, c.y - 3, c.z - 3}, {c.x + 3, c.y + 3, c.z + 3}} : far_box(g_run.planner);
  const std::vector<mpso::Cell> cleared = free_cells_of(box);
  g_run.grid.fill_box(box);
  if (g_run.grid.blocked(from) || g_run.grid.blocked(row.goal)) {
    std::printf("world=%s case=%c status=skipped (the box covers the vehicle or the goal)\n", name.c_str(), which);
  } else {
    double t0 = now_ms();
    s = g_run.planner.replan(g_run.grid, from, 1U);
    const double replan_ms = now_ms() - t0;
    const bool free = s == mpso::Status::kOk && path_free(g_run.planner);
    const float length = g_run.planner.best_cost().length;
    const mpso::Progress pr = g_run.planner.progress();
    t0 = now_ms();
    const mpso::Status cs = g_run.planner.plan(g_run.grid, from, row.goal, params, 1U, &g_run.scratch);
    const double cold_ms = now_ms() - t0;
    std::printf("world=%s case=%c status=%s stop=%d free=%d replan_ms=%.4f cold_ms=%.4f length=%.4f cold_status=%s "
                "cold_length=%.4f evaluations=%u cold_evaluations=%u\n",
                name.c_str(), which, mpso::status_name(s), static_cast<int>(pr.stop_reason), free ? 1 : 0, replan_ms,
                cold_ms, static_cast<double>(length), mpso::status_name(cs),
                static_cast<double>(g_run.planner.best_cost().length), static_cast<unsigned>(pr.evaluations),
                static_cast<unsigned>(g_run.planner.progress().evaluations));
  }
  for (const mpso::Cell& k : cleared) g_run.grid.set(k, false);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: mpso-replan-a1 MAP.3dmap SCEN.3dscen FIRST STRIDE COUNT\n");
    return 2;
  }
  mpso_host::Scenario map;
  std::vector<mpso_host::MovingAiRow> rows;
  std::string e = mpso_host::load_movingai_map(argv[1], map);
  if (e.empty()) e = mpso_host::load_movingai_rows(argv[2], argv[1], map.extent, rows);
  if (e.empty() && mpso_host::fill_grid(map, g_run.grid) != mpso::Status::kOk) e = "the map does not fit the grid";
  if (!e.empty()) {
    std::fprintf(stderr, "mpso-replan-a1: %s\n", e.c_str());
    return 2;
  }
  const long first = std::strtol(argv[3], nullptr, 10), stride = std::strtol(argv[4], nullptr, 10);
  const long count = std::strtol(argv[5], nullptr, 10);
  if (first < 0 || stride < 1 || count < 0) {
    std::fprintf(stderr, "mpso-replan-a1: FIRST >= 0, STRIDE >= 1, COUNT >= 0\n");
    return 2;
  }
  for (long k = 0; k < count; ++k) {
    const long i = first + k * stride;
    if (i >= static_cast<long>(rows.size())) break;
    const std::string name = "A1-" + std::to_string(i);
    run_case(name, rows[static_cast<std::size_t>(i)], true);
    run_case(name, rows[static_cast<std::size_t>(i)], false);
  }
  return 0;
}
