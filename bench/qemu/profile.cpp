// PC-sampling profile of one full plan (paper-env2, seed 1) on Cortex-M under
// qemu -icount: SysTick samples the PC every 25 ticks (1,000 retired
// instructions on mps2); profile.sh maps the PCs to functions. Argument:
// "paper", "tuned" (the swarm alone), "tuned-scratch" (the default: tuned
// with the guide scratch lent; also when no argument is given) or
// "tuned-replan" (bench.cpp's replan after the paper-env2 box, the replan alone).
#include <cstdint>

#include "mpso/mpso.hpp"
#include "mpso_port/format.h"
#include "mpso_port/platform.h"
#include "mpso_port/profile.h"

namespace {

using Grid = mpso::OccupancyGrid<25, 25, 25>;
using Planner = mpso::Planner<Grid, 10, 8>;

Grid g_grid;
Planner g_planner;
Planner::Scratch g_scratch;
constexpr std::size_t kCapacity = 200000;
std::uint32_t g_samples[kCapacity];

// bench.cpp's replan case, not profiled: paper-env2 planned (tuned + guide),
// the vehicle at 30 % of the path, a 7x7x7 box centred on the path at 55 %.
bool box_after_plan(mpso::Cell& from) {
  if (g_planner.plan(g_grid, mpso::kPaperEnv2.start, mpso::kPaperEnv2.goal, mpso::tuned_preset(), 1U, &g_scratch) !=
      mpso::Status::kOk)
    return false;
  mpso::Vec3 pts[Planner::kMaxPathPoints];
  const int n = mpso::best_points(g_planner, pts, Planner::kMaxPathPoints);
  from = mpso::cell_at(mpso::point_along(pts, n, 0.3F));
  const mpso::Cell c = mpso::cell_at(mpso::point_along(pts, n, 0.55F));
  g_grid.fill_box(mpso::CellBox{{c.x - 3, c.y - 3, c.z - 3}, {c.x + 3, c.y + 3, c.z + 3}});
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  platform_setup();
  const char* const mode = argc > 1 ? argv[1] : "tuned-scratch";
  const bool paper = mode[0] == 'p';
  bool scratch = !paper;  // "tuned" exactly: no scratch
  if (mode[0] == 't' && mode[1] == 'u' && mode[2] == 'n' && mode[3] == 'e' && mode[4] == 'd' && mode[5] == '\0')
    scratch = false;
  if (mpso::load_environment(mpso::kPaperEnv2, g_grid) != mpso::Status::kOk) return 1;
  const bool replan = mode[0] == 't' && mode[5] == '-' && mode[6] == 'r';  // "tuned-replan"
  mpso::Cell from{0, 0, 0};
  if (replan && !box_after_plan(from)) return 1;
  platform_profile_start(g_samples, kCapacity, 25U);
  const mpso::Status s = replan ? g_planner.replan(g_grid, from, 1U)
                                : g_planner.plan(g_grid, mpso::kPaperEnv2.start, mpso::kPaperEnv2.goal,
                                                 paper ? mpso::paper_preset() : mpso::tuned_preset(), 1U,
                                                 scratch ? &g_scratch : nullptr);
  const std::size_t n = platform_profile_stop();
  platform_write("profile status=");
  platform_write(mpso::status_name(s));
  platform_write(scratch ? " scratch=1" : " scratch=0");
  platform_write(" samples=");
  print_u64(n);
  platform_write(" period=1000\n");
  char buf[MPSO_FMT_BUFFER];
  char line[9 * 12 + 2];
  const std::size_t stored = n < kCapacity ? n : kCapacity;
  for (std::size_t i = 0; i < stored; i += 8) {
    std::size_t len = 0;
    for (std::size_t j = i; j < i + 8 && j < stored; ++j) {
      const std::size_t k = fmt_hex32(buf, g_samples[j]);
      for (std::size_t c = 0; c < k; ++c) line[len++] = buf[c];
      line[len++] = ' ';
    }
    line[len++] = '\n';
    line[len] = '\0';
    platform_write(line);
  }
  return s == mpso::Status::kOk ? 0 : 1;
}
