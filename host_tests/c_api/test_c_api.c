/* The C interface, from C: its version, presets, every error path that C callers meet,
 * one-shot and incremental planning (same answer to the bit), progress and
 * bounded steps, grid edits ending a search, the reachability proof. */
#include <limits.h>
#include <stdint.h>
#include <string.h>

#include "mpso/mpso_c.h"
#include "mpso_port/format.h"
#include "mpso_port/platform.h"

static unsigned g_checks;
static unsigned g_failures;

static void check(int ok, const char* what, int line) {
  ++g_checks;
  if (ok) return;
  ++g_failures;
  platform_write("c_api: FAIL line ");
  print_u64((uint64_t)line);
  platform_write(": ");
  platform_write(what);
  platform_write("\n");
}
#define CHECK(cond) check((cond) ? 1 : 0, #cond, __LINE__)

static int same_bits(float a, float b) { return fmt_float_bits(a) == fmt_float_bits(b); }

static void test_instances_and_messages(void) {
  CHECK(mpso_get_instance(0) != NULL);
  CHECK(mpso_get_instance(MPSO_C_INSTANCES - 1) != NULL);
  CHECK(mpso_get_instance(0) != mpso_get_instance(1));
  CHECK(mpso_get_instance(MPSO_C_INSTANCES) == NULL);
  for (int s = 0; s < MPSO_STATUS_COUNT; ++s) {
    CHECK(strcmp(mpso_status_message(s), "unknown status") != 0);
    CHECK(strcmp(mpso_status_name(s), "unknown") != 0);
    CHECK(strcmp(mpso_status_name((mpso_status)s), mpso_status_name(s)) == 0); /* an mpso_status still works */
  }
  CHECK(strcmp(mpso_status_name(MPSO_OK), "ok") == 0);
  CHECK(strcmp(mpso_status_name(MPSO_GRID_CHANGED), "grid_changed") == 0);
  CHECK(MPSO_GRID_CHANGED == 14 && MPSO_FLYABLE_UNDECIDED == 15 && MPSO_NO_EARLIER_SEARCH == 16 &&
        MPSO_STATUS_COUNT == 17); /* appended: every other value kept */
  CHECK(strcmp(mpso_status_name(MPSO_NO_EARLIER_SEARCH), "no_earlier_search") == 0);
  CHECK(strcmp(mpso_status_name(MPSO_FLYABLE_UNDECIDED), "flyable_undecided") == 0);
  /* Any int: no cast to mpso_status (undefined for C++ callers out of range). */
  const int not_status[] = {-1, -256, INT_MIN, MPSO_STATUS_COUNT, 255, 256, 256 + MPSO_GRID_CHANGED, INT_MAX};
  for (unsigned i = 0; i < sizeof not_status / sizeof not_status[0]; ++i) {
    CHECK(strcmp(mpso_status_message(not_status[i]), "unknown status") == 0);
    CHECK(strcmp(mpso_status_name(not_status[i]), "unknown") == 0);
  }
}

/* A progress without a readable path carries no path fields. */
static int no_path_fields(const mpso_progress* pr) {
  return pr->blocked_cells == MPSO_NO_PATH_BLOCKED_CELLS && pr->length == 0.0F;
}

static void test_version(void) {
  CHECK(strcmp(mpso_version(), MPSO_VERSION_STRING) == 0);
#ifdef MPSO_EXPECTED_VERSION
  CHECK(strcmp(mpso_version(), MPSO_EXPECTED_VERSION) == 0); /* the CMake project's version */
#endif
  CHECK(mpso_version_number() == (uint32_t)MPSO_VERSION_NUMBER);
  CHECK(mpso_version_number() ==
        (uint32_t)MPSO_VERSION_MAJOR * 1000000U + (uint32_t)MPSO_VERSION_MINOR * 1000U + (uint32_t)MPSO_VERSION_PATCH);
#if MPSO_VERSION_NUMBER < 2000 /* usable in #if; 0.2.0 is the first version with one */
  CHECK(0);
#endif
}

static void test_errors(void) {
  mpso_instance* p = mpso_get_instance(0);
  mpso_params params;
  mpso_params_tuned(&params);
  const mpso_cell a = {2, 2, 2};
  const mpso_cell b = {20, 20, 20};
  CHECK(mpso_grid_reset(p, 26, 25, 25) == MPSO_INVALID_EXTENT);
  CHECK(mpso_grid_reset(p, 25, 25, 25) == MPSO_OK);
  mpso_progress pr;
  CHECK(mpso_step(p, 10, &pr) == MPSO_NOT_STARTED);
  CHECK(pr.status == MPSO_NOT_STARTED && pr.iteration == 0 && pr.evaluations == 0 && no_path_fields(&pr));
  CHECK(mpso_best_point_count(p) == 0);
  CHECK(mpso_start(p, a, a, &params, 1) == MPSO_START_EQUALS_GOAL);
  const mpso_cell outside = {25, 0, 0};
  CHECK(mpso_start(p, outside, b, &params, 1) == MPSO_START_OUTSIDE_GRID);
  CHECK(mpso_start(p, a, outside, &params, 1) == MPSO_GOAL_OUTSIDE_GRID);
  CHECK(mpso_grid_set(p, b, 1) == MPSO_OK);
  CHECK(mpso_grid_blocked(p, b) == 1);
  CHECK(mpso_start(p, a, b, &params, 1) == MPSO_GOAL_BLOCKED);
  CHECK(mpso_grid_set(p, b, 0) == MPSO_OK);
  params.particles = 0;
  CHECK(mpso_start(p, a, b, &params, 1) == MPSO_INVALID_PARAMETER);
  params.particles = MPSO_C_MAX_PARTICLES + 1;
  CHECK(mpso_start(p, a, b, &params, 1) == MPSO_INVALID_PARAMETER);
  mpso_params_tuned(&params);
  params.waypoints = MPSO_C_MAX_WAYPOINTS + 1;
  CHECK(mpso_start(p, a, b, &params, 1) == MPSO_INVALID_PARAMETER);
  CHECK(mpso_start(NULL, a, b, &params, 1) == MPSO_INVALID_PARAMETER);
  CHECK(mpso_start(p, a, b, NULL, 1) == MPSO_INVALID_PARAMETER);
  CHECK(mpso_grid_load_paper(p, 3, NULL, NULL) == MPSO_INVALID_PARAMETER);
  mpso_params_tuned(&params);
  CHECK(mpso_start(p, a, b, &params, 1) == MPSO_OK);
  CHECK(mpso_step(p, 0, NULL) == MPSO_INVALID_PARAMETER);
}

static void test_plan_and_step(void) {
  mpso_instance* one = mpso_get_instance(0);
  mpso_instance* inc = mpso_get_instance(1);
  mpso_cell s, g;
  mpso_params params;
  mpso_params_tuned(&params);
  CHECK(mpso_grid_load_paper(one, 2, &s, &g) == MPSO_OK);
  CHECK(mpso_grid_load_paper(inc, 2, &s, &g) == MPSO_OK);
  CHECK(s.x == 2 && g.z == 23);
  CHECK(mpso_check_reachable(one, s, g) == MPSO_OK);

  mpso_progress done;
  CHECK(mpso_plan(one, s, g, &params, 42, &done) == MPSO_OK);
  CHECK(done.status == MPSO_OK && done.blocked_cells == 0 && done.length > 0.0F);
  CHECK(mpso_best_point_count(one) == done.waypoints + 2 && done.waypoints >= params.waypoints);

  /* The same search in bounded slices: progress never exceeds the budget. */
  const uint32_t budget = 10;
  CHECK(mpso_start(inc, s, g, &params, 42) == MPSO_OK);
  mpso_progress pr;
  uint32_t before = 0;
  unsigned slices = 0;
  mpso_status st;
  do {
    st = mpso_step(inc, budget, &pr);
    CHECK(pr.evaluations - before <= budget);
    before = pr.evaluations;
    ++slices;
    /* The best path so far is always readable. */
    mpso_point first;
    CHECK(mpso_best_point(inc, 0, &first) == MPSO_OK && first.x == 2.0F);
  } while (st == MPSO_RUNNING && slices < 100000U);
  CHECK(st == MPSO_OK);
  CHECK(slices > 1U);
  CHECK(pr.evaluations == done.evaluations && pr.iteration == done.iteration);
  CHECK(same_bits(pr.length, done.length));
  const int n = mpso_best_point_count(inc);
  CHECK(n == mpso_best_point_count(one));
  for (int i = 0; i < n; ++i) {
    mpso_point x, y;
    CHECK(mpso_best_point(one, i, &x) == MPSO_OK && mpso_best_point(inc, i, &y) == MPSO_OK);
    CHECK(same_bits(x.x, y.x) && same_bits(x.y, y.y) && same_bits(x.z, y.z));
  }
  mpso_point end;
  CHECK(mpso_best_point(one, n - 1, &end) == MPSO_OK && end.x == 23.0F && end.y == 23.0F && end.z == 23.0F);
  CHECK(mpso_best_point(one, n, &end) == MPSO_INVALID_PARAMETER);

  platform_write("c_api: paper-env2 tuned seed 42: ");
  print_u64(pr.iteration);
  platform_write(" iterations, ");
  print_u64(pr.evaluations);
  platform_write(" evaluations, ");
  print_u64(slices);
  platform_write(" slices of 10\n");

  /* Editing the grid ends the search, finished or not: its path is void. */
  const mpso_cell c = {0, 0, 0};
  CHECK(mpso_grid_set(inc, c, 1) == MPSO_OK);
  CHECK(mpso_step(inc, 5, &pr) == MPSO_GRID_CHANGED && pr.status == MPSO_GRID_CHANGED);
  CHECK(no_path_fields(&pr));
  CHECK(pr.evaluations == done.evaluations && pr.iteration == done.iteration); /* of the ended search */
  mpso_progress got;
  CHECK(mpso_get_progress(inc, &got) == MPSO_OK && got.status == MPSO_GRID_CHANGED && no_path_fields(&got));
  CHECK(mpso_best_point_count(inc) == 0);
  CHECK(mpso_best_point(inc, 0, &end) == MPSO_GRID_CHANGED);
  /* A refused start then clears the search's progress. */
  CHECK(mpso_start(inc, s, s, &params, 42) == MPSO_START_EQUALS_GOAL);
  CHECK(mpso_get_progress(inc, &got) == MPSO_OK && got.status == MPSO_NOT_STARTED && got.iteration == 0 &&
        got.evaluations == 0 && got.stop_reason == MPSO_STOP_NONE && got.waypoints == 0 && got.guide_turns == 0 &&
        no_path_fields(&got));
  /* So does a NULL params pointer (C1, found by fuzz_c_api): the running search ends, its path is gone. */
  CHECK(mpso_start(inc, s, g, &params, 42) == MPSO_OK);
  CHECK(mpso_step(inc, 5, &pr) == MPSO_RUNNING);
  CHECK(mpso_start(inc, s, g, NULL, 42) == MPSO_INVALID_PARAMETER);
  CHECK(mpso_get_progress(inc, &got) == MPSO_OK && got.status == MPSO_NOT_STARTED && got.evaluations == 0 &&
        no_path_fields(&got));
  CHECK(mpso_best_point_count(inc) == 0);
}

/* An obstacle put on the best path of a running search: the search ends with
 * MPSO_GRID_CHANGED, never MPSO_OK with a path through it; refused edits change
 * nothing and let it go on. */
static void test_grid_edit_mid_search(void) {
  mpso_instance* p = mpso_get_instance(1);
  mpso_cell s, g;
  mpso_params params;
  mpso_params_tuned(&params);
  unsigned ended = 0, edits = 0;
  for (uint32_t seed = 1; seed <= 6; ++seed) {
    CHECK(mpso_grid_load_paper(p, 2, &s, &g) == MPSO_OK);
    CHECK(mpso_start(p, s, g, &params, seed) == MPSO_OK);
    mpso_progress pr;
    CHECK(mpso_get_progress(p, &pr) == MPSO_OK && pr.status == MPSO_RUNNING);
    mpso_status st = MPSO_RUNNING;
    for (int i = 0; i < 100000 && st == MPSO_RUNNING && (pr.evaluations < 30U * seed || pr.blocked_cells != 0U); ++i) {
      st = mpso_step(p, 3, &pr);
    }
    if (st != MPSO_RUNNING) continue;
    /* Refused edits: not a write. */
    const mpso_cell outside = {25, 0, 0};
    CHECK(mpso_grid_set(p, outside, 1) == MPSO_INVALID_PARAMETER);
    CHECK(mpso_grid_inflate(p, -1) == MPSO_INVALID_PARAMETER);
    CHECK(mpso_grid_reset(p, 0, 25, 25) == MPSO_INVALID_EXTENT);
    CHECK(mpso_get_progress(p, &pr) == MPSO_OK && pr.status == MPSO_RUNNING && pr.blocked_cells == 0U);
    /* The middle of the first segment that is neither end's cell. */
    const int n = mpso_best_point_count(p);
    int placed = 0;
    for (int i = 0; i + 1 < n && !placed; ++i) {
      mpso_point a = {0.0F, 0.0F, 0.0F}, b = {0.0F, 0.0F, 0.0F};
      CHECK(mpso_best_point(p, i, &a) == MPSO_OK && mpso_best_point(p, i + 1, &b) == MPSO_OK);
      const mpso_cell c = {(int32_t)(0.5F * (a.x + b.x) + 0.5F), (int32_t)(0.5F * (a.y + b.y) + 0.5F),
                           (int32_t)(0.5F * (a.z + b.z) + 0.5F)};
      if ((c.x == s.x && c.y == s.y && c.z == s.z) || (c.x == g.x && c.y == g.y && c.z == g.z)) continue;
      if (mpso_grid_blocked(p, c) != 0) continue;
      CHECK(mpso_grid_set(p, c, 1) == MPSO_OK);
      placed = 1;
    }
    if (!placed) continue;
    ++edits;
    for (unsigned calls = 0; calls < 100000U && st == MPSO_RUNNING; ++calls) st = mpso_step(p, 7, &pr);
    CHECK(st == MPSO_GRID_CHANGED);
    if (st == MPSO_GRID_CHANGED && pr.status == MPSO_GRID_CHANGED && no_path_fields(&pr) &&
        mpso_best_point_count(p) == 0)
      ++ended;
  }
  CHECK(edits >= 5U);
  CHECK(ended == edits);
}

/* Instance 0 on an x * y * z grid: `solid` filled, then `hole` cleared in it. */
static mpso_instance* carved_world(int x, int y, int z, const mpso_box* solid, const mpso_box* hole) {
  mpso_instance* p = mpso_get_instance(0);
  CHECK(mpso_grid_reset(p, x, y, z) == MPSO_OK);
  CHECK(mpso_grid_fill_box(p, solid, 1) == MPSO_OK);
  CHECK(mpso_grid_fill_box(p, hole, 0) == MPSO_OK);
  return p;
}

static void test_unreachable(void) {
  const mpso_box shell = {{18, 18, 18}, {24, 24, 24}};
  const mpso_box hollow = {{19, 19, 19}, {23, 23, 23}};
  mpso_instance* p = carved_world(25, 25, 25, &shell, &hollow);
  const mpso_cell s = {2, 2, 2};
  const mpso_cell g = {21, 21, 21};
  CHECK(mpso_check_reachable(p, s, g) == MPSO_UNREACHABLE);
  /* The guide wave proves it too, and an unreachable plan has no points. */
  mpso_params params;
  mpso_params_tuned(&params);
  mpso_point pt;
  mpso_progress pr;
  CHECK(mpso_plan(p, s, g, &params, 1, &pr) == MPSO_UNREACHABLE);
  CHECK(no_path_fields(&pr) && pr.stop_reason == MPSO_STOP_PROVEN_UNREACHABLE);
  CHECK(mpso_best_point_count(p) == 0);
  CHECK(mpso_best_point(p, 0, &pt) == MPSO_UNREACHABLE);
  CHECK(mpso_grid_inflate(p, -1) == MPSO_INVALID_PARAMETER);
}

/* A 20 x 20 x 10 world with one wall across x = 10 and a 2 x 2 window at its
 * far end: the swarm alone does not find the window, the guide always does.
 * After NO_PATH the readers return no points (no path through the wall). */
static void test_wall_with_window(void) {
  const mpso_box wall = {{10, 0, 0}, {10, 19, 9}};
  const mpso_box window = {{10, 17, 4}, {10, 18, 5}};
  mpso_instance* p = carved_world(20, 20, 10, &wall, &window);
  const mpso_cell s = {3, 2, 4};
  const mpso_cell g = {16, 2, 5};
  mpso_params guided, alone;
  mpso_params_tuned(&guided);
  mpso_params_tuned(&alone);
  alone.guide_first = 0;
  alone.guide_after = 0;
  unsigned solved = 0, refused_points = 0, alone_failed = 0;
  for (uint32_t seed = 1; seed <= 10; ++seed) {
    mpso_progress pr;
    if (mpso_plan(p, s, g, &guided, seed, &pr) == MPSO_OK && pr.blocked_cells == 0 &&
        mpso_best_point_count(p) == pr.waypoints + 2)
      ++solved;
    mpso_point pt;
    const mpso_status st = mpso_plan(p, s, g, &alone, seed, &pr);
    if (st != MPSO_OK) {
      ++alone_failed;
      if (st == MPSO_NO_PATH_FOUND && mpso_best_point_count(p) == 0 && mpso_best_point(p, 0, &pt) == MPSO_NO_PATH_FOUND &&
          no_path_fields(&pr))
        ++refused_points;
    }
  }
  CHECK(solved == 10);
  CHECK(alone_failed > 0);
  CHECK(refused_points == alone_failed);
}

/* Flight limits through the C fields: a wall to climb over stays within
 * 40 deg climb / 30 deg descent / 75 deg turn (checked without libm:
 * dz^2 <= tan^2(limit) h^2); a goal at the top of a one-cell shaft is
 * MPSO_NOT_FLYABLE with no points; a turn limit over 180 is refused. */
static int within_slope(const mpso_point* a, const mpso_point* b) {
  const double dx = (double)b->x - (double)a->x, dy = (double)b->y - (double)a->y;
  const double dz = (double)b->z - (double)a->z;
  const double tan2 = dz > 0.0 ? 0.83909963117728 * 0.83909963117728 : 0.57735026918963 * 0.57735026918963;
  return dz * dz <= tan2 * (dx * dx + dy * dy);
}

static void test_flight_limits(void) {
  mpso_instance* p = mpso_get_instance(0);
  CHECK(mpso_grid_reset(p, 25, 25, 25) == MPSO_OK);
  const mpso_box wall = {{11, 0, 0}, {13, 24, 6}};
  CHECK(mpso_grid_fill_box(p, &wall, 1) == MPSO_OK);
  const mpso_cell s = {2, 12, 1};
  const mpso_cell g = {22, 12, 1};
  mpso_params params;
  mpso_params_tuned(&params);
  CHECK(params.max_climb_deg == 0.0F && params.max_descent_deg == 0.0F && params.max_turn_deg == 0.0F);
  params.max_climb_deg = 40.0F;
  params.max_descent_deg = 30.0F;
  params.max_turn_deg = 75.0F;
  mpso_progress pr;
  unsigned solved = 0, within = 0;
  for (uint32_t seed = 1; seed <= 3; ++seed) {
    if (mpso_plan(p, s, g, &params, seed, &pr) != MPSO_OK) continue;
    ++solved;
    int ok = 1;
    for (int i = 0; i + 1 < mpso_best_point_count(p); ++i) {
      mpso_point a, b;
      ok = ok && mpso_best_point(p, i, &a) == MPSO_OK && mpso_best_point(p, i + 1, &b) == MPSO_OK && within_slope(&a, &b);
    }
    if (ok) ++within;
  }
  CHECK(solved >= 2);
  CHECK(within == solved);

  const mpso_box slab = {{0, 0, 10}, {24, 24, 20}};
  const mpso_box shaft = {{12, 12, 10}, {12, 12, 20}};
  CHECK(mpso_grid_reset(p, 25, 25, 25) == MPSO_OK);
  CHECK(mpso_grid_fill_box(p, &slab, 1) == MPSO_OK);
  CHECK(mpso_grid_fill_box(p, &shaft, 0) == MPSO_OK);
  const mpso_cell low = {12, 12, 2};
  const mpso_cell high = {12, 12, 22};
  mpso_point pt;
#if MPSO_C_FLYABLE_NODES > 0
  const mpso_status shaft_status = MPSO_NOT_FLYABLE; /* proven by the flight-limit lattice */
#else
  const mpso_status shaft_status = MPSO_FLYABLE_UNDECIDED; /* no lattice store compiled in: no proof */
#endif
  CHECK(mpso_plan(p, low, high, &params, 1, &pr) == shaft_status);
  CHECK(no_path_fields(&pr)); /* collision-free paths were found, but none is handed out */
  CHECK(mpso_best_point_count(p) == 0);
  CHECK(mpso_best_point(p, 0, &pt) == shaft_status);
  params.max_turn_deg = 200.0F;
  CHECK(mpso_plan(p, low, high, &params, 1, &pr) == MPSO_INVALID_PARAMETER);
  params.max_turn_deg = 75.0F;
  CHECK(params.min_turn_radius == 0.0F); /* the presets have none */
  params.min_turn_radius = -1.0F;
  CHECK(mpso_plan(p, low, high, &params, 1, &pr) == MPSO_INVALID_PARAMETER);
  /* (NaN is refused by the core's own test and the command line's; C here has no <math.h> on bare metal.) */
  params.min_turn_radius = 20000.0F; /* past the lattice's range */
  CHECK(mpso_plan(p, low, high, &params, 1, &pr) == MPSO_INVALID_PARAMETER);
}

/* Every point of the path in a free cell, the first at `from`'s centre. */
static int path_starts_free(mpso_instance* p, mpso_cell from) {
  const int n = mpso_best_point_count(p);
  mpso_point a;
  if (n < 2 || mpso_best_point(p, 0, &a) != MPSO_OK) return 0;
  if (a.x != (float)from.x || a.y != (float)from.y || a.z != (float)from.z) return 0;
  for (int i = 0; i < n; ++i) {
    mpso_point q;
    if (mpso_best_point(p, i, &q) != MPSO_OK) return 0;
    const mpso_cell c = {(int32_t)(q.x + 0.5F), (int32_t)(q.y + 0.5F), (int32_t)(q.z + 0.5F)};
    if (mpso_grid_blocked(p, c)) return 0;
  }
  return 1;
}

static void test_replan(void) {
  mpso_instance* p = mpso_get_instance(1);
  mpso_progress pr;
  mpso_params params;
  mpso_params_tuned(&params);
  const mpso_cell s = {2, 12, 3};
  const mpso_cell g = {22, 12, 3};
  const mpso_cell from = {5, 12, 3};
  const mpso_cell outside = {-1, 0, 0};
  CHECK(mpso_grid_reset(p, 25, 25, 25) == MPSO_OK);
  /* A refused start leaves nothing to replan from. */
  CHECK(mpso_start(p, s, s, &params, 1) == MPSO_START_EQUALS_GOAL);
  CHECK(mpso_replan(p, from, 1, &pr) == MPSO_NO_EARLIER_SEARCH);
  CHECK(mpso_best_point_count(p) == 0);
  CHECK(strcmp(mpso_status_message(MPSO_NO_EARLIER_SEARCH), "unknown status") != 0);
  /* A wall with a window between start and goal. */
  const mpso_box wall = {{11, 0, 0}, {12, 24, 24}};
  const mpso_box window = {{11, 10, 2}, {12, 14, 6}};
  CHECK(mpso_grid_fill_box(p, &wall, 1) == MPSO_OK);
  CHECK(mpso_grid_fill_box(p, &window, 0) == MPSO_OK);
  CHECK(mpso_plan(p, s, g, &params, 1, &pr) == MPSO_OK);
  /* B: a box far from the path: the path ahead kept (path_still_free), or
     the route the last wave gives from the vehicle, refined, when shorter. */
  const mpso_box far_box = {{20, 20, 20}, {22, 22, 22}};
  CHECK(mpso_grid_fill_box(p, &far_box, 1) == MPSO_OK);
  CHECK(mpso_replan(p, from, 2, &pr) == MPSO_OK);
  CHECK(pr.stop_reason == MPSO_STOP_PATH_STILL_FREE || pr.stop_reason == MPSO_STOP_CONVERGED);
  CHECK(path_starts_free(p, from));
  /* A: a box across the path before the goal: a detour, stepped. */
  const mpso_box cut = {{16, 9, 0}, {18, 15, 6}};
  CHECK(mpso_grid_fill_box(p, &cut, 1) == MPSO_OK);
  CHECK(mpso_replan_start(p, from, 3) == MPSO_OK);
  mpso_status st = MPSO_RUNNING;
  for (int i = 0; i < 100000 && st == MPSO_RUNNING; ++i) st = mpso_step(p, 7, &pr);
  CHECK(st == MPSO_OK && pr.blocked_cells == 0U && pr.stop_reason != MPSO_STOP_PATH_STILL_FREE);
  CHECK(path_starts_free(p, from));
  /* Refusals: no path exposed after them. */
  CHECK(mpso_replan(p, outside, 1, &pr) == MPSO_START_OUTSIDE_GRID);
  CHECK(mpso_best_point_count(p) == 0);
  CHECK(mpso_plan(p, s, g, &params, 1, &pr) == MPSO_OK);
  CHECK(mpso_grid_set(p, from, 1) == MPSO_OK);
  CHECK(mpso_replan(p, from, 1, &pr) == MPSO_START_BLOCKED);
  CHECK(mpso_grid_set(p, from, 0) == MPSO_OK);
  CHECK(mpso_plan(p, s, g, &params, 1, &pr) == MPSO_OK);
  CHECK(mpso_grid_set(p, g, 1) == MPSO_OK);
  CHECK(mpso_replan(p, from, 1, &pr) == MPSO_GOAL_BLOCKED);
  CHECK(mpso_best_point_count(p) == 0);
  CHECK(mpso_replan(NULL, from, 1, &pr) == MPSO_INVALID_PARAMETER);
}

int main(void) {
  platform_setup();
  test_version();
  test_instances_and_messages();
  test_errors();
  test_plan_and_step();
  test_grid_edit_mid_search();
  test_unreachable();
  test_wall_with_window();
  test_flight_limits();
  test_replan();
  platform_write("c_api: ");
  print_u64(g_checks);
  platform_write(" checks, ");
  print_u64(g_failures);
  platform_write(g_failures == 0U ? " failures: OK\n" : " failures: FAIL\n");
  return g_failures == 0U ? 0 : 1;
}
