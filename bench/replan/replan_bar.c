/* Replanning as flight code does it, in C against mpso::c (64^3 grids, 32
 * waypoints): plan S to D, the vehicle at 30 % of the path, then
 *   case A: a 7x7x7 box centred on the path at 55 %,
 *   case B: a 3x3x3 box far from the path (the corner of the grid farthest
 *           from every path point),
 * mpso_replan from the vehicle's cell, and a cold mpso_plan from the same
 * cell on the same grid. One line per case:
 *   world=NAME case=A|B status=... stop=... free=0|1 replan_ms=... cold_ms=...
 *   length=... cold_length=... evaluations=... cold_evaluations=...
 * Times are the fastest of 3 repeats (CLOCK_MONOTONIC). A world file holds
 * "ex ey ez", "sx sy sz gx gy gz", the box count and one "x0 y0 z0 x1 y1 z1"
 * per line (bench/replan/run.py writes them from mpso-worldgen's JSON).
 * Usage: mpso-replan-bar WORLD.txt... */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "mpso/mpso_c.h"
#include "path_check.h"

enum { kMaxBoxes = 4096, kRepeats = 3 };

typedef struct world {
  int ex, ey, ez;
  mpso_cell start, goal;
  int boxes;
  mpso_box box[kMaxBoxes];
} world;

static world g_world;

static int read_world(const char* path, world* w) {
  FILE* f = fopen(path, "r");
  if (f == NULL) return 0;
  int ok = fscanf(f, "%d %d %d", &w->ex, &w->ey, &w->ez) == 3 &&
           fscanf(f, "%d %d %d %d %d %d", &w->start.x, &w->start.y, &w->start.z, &w->goal.x, &w->goal.y,
                  &w->goal.z) == 6 &&
           fscanf(f, "%d", &w->boxes) == 1 && w->boxes >= 0 && w->boxes <= kMaxBoxes;
  for (int i = 0; ok && i < w->boxes; ++i) {
    mpso_box* b = &w->box[i];
    ok = fscanf(f, "%d %d %d %d %d %d", &b->min.x, &b->min.y, &b->min.z, &b->max.x, &b->max.y, &b->max.z) == 6;
  }
  fclose(f);
  return ok;
}

static void load(mpso_instance* p, const world* w) {
  mpso_grid_reset(p, w->ex, w->ey, w->ez);
  for (int i = 0; i < w->boxes; ++i) mpso_grid_fill_box(p, &w->box[i], 1);
}

static double now_ms(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec * 1e3 + (double)t.tv_nsec * 1e-6;
}

typedef struct vec {
  double x, y, z;
} vec;

static vec point(const mpso_instance* p, int i) {
  mpso_point q = {0.0F, 0.0F, 0.0F};
  mpso_best_point(p, i, &q);
  const vec v = {(double)q.x, (double)q.y, (double)q.z};
  return v;
}

static double dist(vec a, vec b) {
  const double dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  return sqrt(dx * dx + dy * dy + dz * dz);
}

static double path_length(const mpso_instance* p) {
  double total = 0.0;
  for (int i = 0; i + 1 < mpso_best_point_count(p); ++i) total += dist(point(p, i), point(p, i + 1));
  return total;
}

/* The cell holding the point at fraction f of the instance's best path. */
static mpso_cell cell_along(const mpso_instance* p, double f) {
  const int n = mpso_best_point_count(p);
  double left = f * path_length(p);
  vec q = point(p, n - 1);
  for (int i = 0; i + 1 < n; ++i) {
    const vec a = point(p, i), b = point(p, i + 1);
    const double len = dist(a, b);
    if (left <= len && len > 0.0) {
      const double t = left / len;
      q.x = a.x + t * (b.x - a.x);
      q.y = a.y + t * (b.y - a.y);
      q.z = a.z + t * (b.z - a.z);
      break;
    }
    left -= len;
  }
  const mpso_cell c = {(int32_t)floor(q.x + 0.5), (int32_t)floor(q.y + 0.5), (int32_t)floor(q.z + 0.5)};
  return c;
}

/* Case B's box: of the grid's 8 corner boxes, the one farthest from the path. */
static mpso_box far_box(const mpso_instance* p, const world* w) {
  mpso_box best = {{0, 0, 0}, {2, 2, 2}};
  double best_d = -1.0;
  for (int k = 0; k < 8; ++k) {
    const mpso_cell lo = {(k & 1) ? w->ex - 3 : 0, (k & 2) ? w->ey - 3 : 0, (k & 4) ? w->ez - 3 : 0};
    const vec centre = {(double)lo.x + 1.0, (double)lo.y + 1.0, (double)lo.z + 1.0};
    double d = 1e30;
    for (int i = 0; i < mpso_best_point_count(p); ++i) {
      const double e = dist(point(p, i), centre);
      if (e < d) d = e;
    }
    if (d > best_d) {
      best_d = d;
      best.min = lo;
      best.max.x = lo.x + 2;
      best.max.y = lo.y + 2;
      best.max.z = lo.z + 2;
    }
  }
  return best;
}

static int run_case(mpso_instance* p, const char* name, int cut) {
  mpso_params params;
  mpso_params_tuned(&params);
  mpso_progress pr;
  double best_replan = 1e30, best_cold = 1e30;
  mpso_status rs = MPSO_NOT_STARTED, cs = MPSO_NOT_STARTED;
  int free_path = 0;
  double length = 0.0, cold_length = 0.0;
  uint32_t evaluations = 0, cold_evaluations = 0;
  mpso_stop_reason stop = MPSO_STOP_NONE;
  for (int r = 0; r < kRepeats; ++r) {
    load(p, &g_world);
    if (mpso_plan(p, g_world.start, g_world.goal, &params, 1, &pr) != MPSO_OK) {
      printf("world=%s case=%c status=first_plan_%s\n", name, cut ? 'A' : 'B', mpso_status_name(pr.status));
      return 0;
    }
    const mpso_cell from = cell_along(p, 0.3);
    mpso_box box;
    if (cut) {
      const mpso_cell c = cell_along(p, 0.55);
      box.min.x = c.x - 3;
      box.min.y = c.y - 3;
      box.min.z = c.z - 3;
      box.max.x = c.x + 3;
      box.max.y = c.y + 3;
      box.max.z = c.z + 3;
    } else {
      box = far_box(p, &g_world);
    }
    mpso_grid_fill_box(p, &box, 1);
    if (mpso_grid_blocked(p, from) || mpso_grid_blocked(p, g_world.goal)) {
      printf("world=%s case=%c status=skipped (the box covers the vehicle or the goal)\n", name, cut ? 'A' : 'B');
      return 0;
    }
    double t0 = now_ms();
    rs = mpso_replan(p, from, 1, &pr);
    const double t_replan = now_ms() - t0;
    free_path = rs == MPSO_OK && independent_path_free(p, g_world.ex, g_world.ey, g_world.ez);
    length = path_length(p);
    evaluations = pr.evaluations;
    stop = pr.stop_reason;
    t0 = now_ms();
    cs = mpso_plan(p, from, g_world.goal, &params, 1, &pr);
    const double t_cold = now_ms() - t0;
    cold_length = path_length(p);
    cold_evaluations = pr.evaluations;
    if (t_replan < best_replan) best_replan = t_replan;
    if (t_cold < best_cold) best_cold = t_cold;
  }
  printf("world=%s case=%c status=%s stop=%d free=%d replan_ms=%.4f cold_ms=%.4f length=%.4f cold_status=%s "
         "cold_length=%.4f evaluations=%u cold_evaluations=%u\n",
         name, cut ? 'A' : 'B', mpso_status_name(rs), (int)stop, free_path, best_replan, best_cold, length,
         mpso_status_name(cs), cold_length, (unsigned)evaluations, (unsigned)cold_evaluations);
  return rs == MPSO_OK && free_path;
}

int main(int argc, char** argv) {
  mpso_instance* p = mpso_get_instance(0);
  int failures = 0;
  for (int i = 1; i < argc; ++i) {
    if (!read_world(argv[i], &g_world)) {
      fprintf(stderr, "mpso-replan-bar: cannot read %s\n", argv[i]);
      return 2;
    }
    const char* name = strrchr(argv[i], '/') != NULL ? strrchr(argv[i], '/') + 1 : argv[i];
    for (int cut = 1; cut >= 0; --cut)
      if (!run_case(p, name, cut)) ++failures;
  }
  return failures == 0 ? 0 : 1;
}
