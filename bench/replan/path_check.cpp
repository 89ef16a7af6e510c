// The replan bar's independent check: the C instance's best path against the
// brute-force segment rule of host_tests/support/path_validator.hpp.
#include "path_check.h"

#include "support/path_validator.hpp"

extern "C" int independent_path_free(const mpso_instance* inst, int ex, int ey, int ez) {
  const int extent[3] = {ex, ey, ez};
  const auto blocked = [inst](int x, int y, int z) { return mpso_grid_blocked(inst, mpso_cell{x, y, z}) != 0; };
  const int n = mpso_best_point_count(inst);
  if (n < 2) return 0;
  for (int i = 0; i + 1 < n; ++i) {
    mpso_point a{}, b{};
    if (mpso_best_point(inst, i, &a) != MPSO_OK || mpso_best_point(inst, i + 1, &b) != MPSO_OK) return 0;
    const double pa[3] = {a.x, a.y, a.z}, pb[3] = {b.x, b.y, b.z};
    if (!mpso_test::brute_force_segment_free(blocked, extent, pa, pb)) return 0;
  }
  return 1;
}
