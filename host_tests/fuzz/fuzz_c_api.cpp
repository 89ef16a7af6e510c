// libFuzzer target for the C API (core/c_api/include/mpso/mpso_c.h): a random
// sequence of calls with random arguments on the static instances (NULL and
// bad indices included): grid edits of every kind, also in the middle of a
// search, starts with any parameters (invalid flags, NaN, huge sizes), steps
// with any budget, whole plans, the path readers with any index, and the
// status texts for any int. Checked after every call:
//   - every status is a value of mpso_status below MPSO_STATUS_COUNT, with a
//     non-empty message and name; any int gives a text, never NULL;
//   - NULL instances and pointers are MPSO_INVALID_PARAMETER;
//   - mpso_step(budget) does at most `budget` evaluations;
//   - MPSO_OK from mpso_step/mpso_plan: the path has waypoints + 2 points,
//     starts at the start cell's centre, ends at the goal's, and every segment
//     is free on the grid as it is now, by the exact validator
//     (host_tests/support/path_validator.hpp) reading cells through
//     mpso_grid_blocked; progress says collision-free;
//   - after any final status other than MPSO_OK there are no points and
//     mpso_best_point returns that status;
//   - a grid edit that changed a cell of a running search ends it: the next
//     step is neither MPSO_RUNNING nor MPSO_OK (it is MPSO_GRID_CHANGED).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "fuzz_input.hpp"
#include "mpso/mpso_c.h"
#include "mpso/paper_environments.hpp"
#include "support/path_validator.hpp"

const char* const mpso_fuzz::kTargetName = "fuzz_c_api";

namespace {

using mpso_fuzz::Input;

using mpso_fuzz::require;

int status_int(mpso_status s) { return static_cast<int>(s); }

bool valid(mpso_status s) { return status_int(s) >= 0 && status_int(s) < static_cast<int>(MPSO_STATUS_COUNT); }

mpso_status check(mpso_status s) {
  require(valid(s), "a status outside mpso_status");
  const char* m = mpso_status_message(status_int(s));
  const char* n = mpso_status_name(status_int(s));
  require(m != nullptr && m[0] != '\0' && n != nullptr && n[0] != '\0', "a status without message or name");
  return s;
}

// What the fuzzer knows about each instance (the API has no extent reader).
struct Model {
  int extent[3] = {MPSO_C_GRID_X, MPSO_C_GRID_Y, MPSO_C_GRID_Z};
  bool running = false;       // the last start/step said MPSO_OK/MPSO_RUNNING and no edit since
  bool changed = false;       // a cell or the extent changed while running
  mpso_cell start{0, 0, 0};
  mpso_cell goal{0, 0, 0};
};

Model g_model[MPSO_C_INSTANCES];

// The grid as mpso_grid_blocked reads it (extent and cells), to tell an edit
// that changed something from one that wrote what was there.
struct Snapshot {
  int extent[3] = {0, 0, 0};
  bool cell[MPSO_C_GRID_X * MPSO_C_GRID_Y * MPSO_C_GRID_Z] = {};
};

void take(const mpso_instance* inst, const Model& m, Snapshot& s) {
  for (int a = 0; a < 3; ++a) s.extent[a] = m.extent[a];
  std::size_t i = 0;
  for (int z = 0; z < m.extent[2]; ++z)
    for (int y = 0; y < m.extent[1]; ++y)
      for (int x = 0; x < m.extent[0]; ++x) s.cell[i++] = mpso_grid_blocked(inst, mpso_cell{x, y, z}) == 1;
}

bool differ(const Snapshot& a, const Snapshot& b) {
  if (a.extent[0] != b.extent[0] || a.extent[1] != b.extent[1] || a.extent[2] != b.extent[2]) return true;
  const auto n = static_cast<std::size_t>(a.extent[0] * a.extent[1] * a.extent[2]);
  for (std::size_t i = 0; i < n; ++i)
    if (a.cell[i] != b.cell[i]) return true;
  return false;
}

int coord(Input& in, int capacity) {
  const std::uint8_t how = in.u8();
  if ((how & 0xE0U) == 0xE0U) return in.i32();
  return in.range(-2, capacity + 2);
}

mpso_cell read_cell(Input& in) {
  mpso_cell c;
  c.x = coord(in, MPSO_C_GRID_X);
  c.y = coord(in, MPSO_C_GRID_Y);
  c.z = coord(in, MPSO_C_GRID_Z);
  return c;
}

bool inside(const Model& m, const mpso_cell& c) {
  return c.x >= 0 && c.y >= 0 && c.z >= 0 && c.x < m.extent[0] && c.y < m.extent[1] && c.z < m.extent[2];
}

void read_params(Input& in, mpso_params& p) {
  if (in.flag()) {
    mpso_params_paper(&p);
  } else {
    mpso_params_tuned(&p);
  }
  // Small searches by default: a plan runs to its end within the fuzzer's time.
  p.max_iterations = static_cast<std::uint16_t>(in.range(0, 30));
  p.particles = static_cast<std::uint16_t>(in.range(0, MPSO_C_MAX_PARTICLES + 1));
  p.waypoints = static_cast<std::uint16_t>(in.range(0, MPSO_C_MAX_WAYPOINTS + 1));
  const std::uint16_t mask = in.u16();
  if ((mask & 0x0001U) != 0U) p.inertia = in.f32();
  if ((mask & 0x0002U) != 0U) p.c1 = in.f32();
  if ((mask & 0x0004U) != 0U) p.c2 = in.f32();
  if ((mask & 0x0008U) != 0U) p.max_speed = in.f32();
  if ((mask & 0x0010U) != 0U) p.error_factor = in.f32();
  if ((mask & 0x0020U) != 0U) p.repair_radius = in.u8();
  if ((mask & 0x0040U) != 0U) {  // flags documented as 0 or 1, given any byte
    p.adaptive_inertia = in.u8();
    p.stop_on_error_factor = in.u8();
    p.straight_line_particle = in.u8();
    p.refine_gbest = in.u8();
    p.guide_first = in.u8();
    p.guide_diagonal = in.u8();
    p.swarm_when_guided = in.u8();
  }
  if ((mask & 0x0080U) != 0U) p.max_evaluations = static_cast<std::uint32_t>(in.range(0, 3000));
  if ((mask & 0x0100U) != 0U) p.guide_after = static_cast<std::uint16_t>(in.range(0, 40));
  if ((mask & 0x0200U) != 0U) p.stall_iterations = in.u16();
  if ((mask & 0x0400U) != 0U) {
    p.max_climb_deg = in.f32();
    p.max_descent_deg = in.f32();
    p.max_turn_deg = in.f32();
  }
  if ((mask & 0x0800U) != 0U) p.particles = in.u16();
  if ((mask & 0x1000U) != 0U) p.waypoints = in.u16();
  if ((mask & 0x2000U) != 0U) p.max_iterations = in.u16();  // large: the step budget cap still bounds the work
}

// The final status of a search: no points, and the reader says the status.
void check_no_points(const mpso_instance* inst, mpso_status s) {
  require(mpso_best_point_count(inst) == 0, "points readable after a final status other than MPSO_OK");
  mpso_point p{0.0F, 0.0F, 0.0F};
  require(mpso_best_point(inst, 0, &p) == s, "mpso_best_point does not return the final status");
}

void check_ok_path(const mpso_instance* inst, const Model& m) {
  mpso_progress pr;
  require(check(mpso_get_progress(inst, &pr)) == MPSO_OK, "get_progress refused a good instance");
  require(pr.status == MPSO_OK && pr.blocked_cells == 0U, "MPSO_OK without a collision-free progress");
  const int n = mpso_best_point_count(inst);
  require(n == pr.waypoints + 2 && n <= MPSO_C_MAX_PATH_POINTS, "MPSO_OK path without waypoints + 2 points");
  mpso_point pts[MPSO_C_MAX_PATH_POINTS];
  for (int i = 0; i < n; ++i) {
    require(check(mpso_best_point(inst, i, &pts[i])) == MPSO_OK, "a point of an MPSO_OK path is not readable");
  }
  mpso_point past;
  require(mpso_best_point(inst, n, &past) == MPSO_INVALID_PARAMETER, "a point past the end is readable");
  require(mpso_best_point(inst, -1, &past) == MPSO_INVALID_PARAMETER, "point -1 is readable");
  require(mpso_best_point(inst, 0, nullptr) == MPSO_INVALID_PARAMETER, "a NULL output is accepted");
  const auto at = [](const mpso_point& p, const mpso_cell& c) {
    return p.x == static_cast<float>(c.x) && p.y == static_cast<float>(c.y) && p.z == static_cast<float>(c.z);
  };
  require(at(pts[0], m.start) && at(pts[n - 1], m.goal), "MPSO_OK path does not run from start to goal");
  const auto blocked = [inst](int x, int y, int z) { return mpso_grid_blocked(inst, mpso_cell{x, y, z}) != 0; };
  for (int i = 0; i + 1 < n; ++i) {
    const mpso_point& u = pts[i];
    const mpso_point& v = pts[i + 1];
    const double a[3] = {static_cast<double>(u.x), static_cast<double>(u.y), static_cast<double>(u.z)};
    const double b[3] = {static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z)};
    require(mpso_test::brute_force_segment_free(blocked, m.extent, a, b), "MPSO_OK path collides on the grid");
  }
}

// MPSO_FUZZ_TRACE=1 in the environment prints what each search call returned.
bool tracing() {
  static const bool on = std::getenv("MPSO_FUZZ_TRACE") != nullptr;
  return on;
}

// After a status from mpso_step or mpso_plan.
void after_search(mpso_instance* inst, Model& m, mpso_status s) {
  check(s);
  if (tracing()) {
    mpso_progress pr{};
    (void)mpso_get_progress(inst, &pr);
    std::fprintf(stderr, "  search: %s after %u evaluations, %d points%s\n",
                 mpso_status_name(status_int(s)), static_cast<unsigned>(pr.evaluations),
                 mpso_best_point_count(inst), m.changed ? " (grid changed)" : "");
  }
  if (m.changed) require(s != MPSO_OK && s != MPSO_RUNNING, "a search went on after its grid changed");
  if (s == MPSO_OK) check_ok_path(inst, m);
  if (s != MPSO_OK && s != MPSO_RUNNING) check_no_points(inst, s);
  m.running = s == MPSO_RUNNING;
  m.changed = false;
}

Snapshot g_before, g_after;

// Before a grid edit: what the grid is, when a running search could notice.
void before_edit(const mpso_instance* inst, const Model& m) {
  if (inst != nullptr && m.running) take(inst, m, g_before);
}

// A grid edit returned `s` (m.extent already updated): a change while running
// must end the search.
void after_edit(const mpso_instance* inst, Model& m, mpso_status s) {
  check(s);
  if (inst == nullptr || !m.running || s != MPSO_OK) return;
  take(inst, m, g_after);
  if (differ(g_before, g_after)) m.changed = true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Every input starts from fresh grids and stopped searches.
  for (unsigned i = 0; i < MPSO_C_INSTANCES; ++i) {
    mpso_instance* inst = mpso_get_instance(i);
    require(inst != nullptr && inst == mpso_get_instance(i), "an instance index gives another instance");
    require(mpso_grid_reset(inst, MPSO_C_GRID_X, MPSO_C_GRID_Y, MPSO_C_GRID_Z) == MPSO_OK, "full extent refused");
    g_model[i] = Model{};
  }
  require(mpso_get_instance(MPSO_C_INSTANCES) == nullptr, "an instance past the last");
  require(std::strcmp(mpso_version(), MPSO_VERSION_STRING) == 0, "version string");
  require(mpso_version_number() == static_cast<std::uint32_t>(MPSO_VERSION_NUMBER), "version number");

  Input in(data, size);
  unsigned current = 0;
  std::uint64_t work = 0;  // evaluations asked for, all steps of the input together
  constexpr std::uint64_t kWorkCap = 30000U;
  for (int calls = 0; calls < 200 && in.remaining() > 0U; ++calls) {
    mpso_instance* inst = mpso_get_instance(current);  // NULL for an index past the last
    Model dummy;
    Model& m = inst != nullptr ? g_model[current] : dummy;
    const std::uint8_t op = in.u8();
    if (tracing()) std::fprintf(stderr, "call %d: op %u on instance %u\n", calls, op % 16U, current);
    switch (op % 16U) {
      case 0: {  // pick an instance; one index past the end gives NULL
        current = in.u8() % (MPSO_C_INSTANCES + 1U);
        break;
      }
      case 1: {
        const int ex = coord(in, MPSO_C_GRID_X), ey = coord(in, MPSO_C_GRID_Y), ez = coord(in, MPSO_C_GRID_Z);
        before_edit(inst, m);
        const mpso_status s = check(mpso_grid_reset(inst, ex, ey, ez));
        if (inst == nullptr) require(s == MPSO_INVALID_PARAMETER, "NULL instance accepted");
        const bool ok_extent = ex >= 1 && ey >= 1 && ez >= 1 && ex <= MPSO_C_GRID_X && ey <= MPSO_C_GRID_Y &&
                               ez <= MPSO_C_GRID_Z;
        if (inst != nullptr) require((s == MPSO_OK) == ok_extent, "grid_reset accepts exactly the extents that fit");
        if (s == MPSO_OK) {
          m.extent[0] = ex;
          m.extent[1] = ey;
          m.extent[2] = ez;
        }
        after_edit(inst, m, s);
        break;
      }
      case 2: {
        const mpso_cell c = read_cell(in);
        const int occupied = in.flag() ? 1 : (in.flag() ? 0 : in.i32());
        before_edit(inst, m);
        const mpso_status s = check(mpso_grid_set(inst, c, occupied));
        if (inst == nullptr) require(s == MPSO_INVALID_PARAMETER, "NULL instance accepted");
        if (s == MPSO_OK) require(mpso_grid_blocked(inst, c) == (occupied != 0 ? 1 : 0), "grid_set did not set");
        after_edit(inst, m, s);
        break;
      }
      case 3: {
        mpso_box b{read_cell(in), read_cell(in)};
        const bool null_box = (in.u8() & 0x0FU) == 0U;
        const int occupied = in.flag() ? 1 : 0;
        before_edit(inst, m);
        const mpso_status s = check(mpso_grid_fill_box(inst, null_box ? nullptr : &b, occupied));
        if (inst == nullptr || null_box) require(s == MPSO_INVALID_PARAMETER, "NULL instance or box accepted");
        after_edit(inst, m, s);
        break;
      }
      case 4: {
        const int clearance = (in.u8() & 0xF0U) == 0xF0U ? in.i32() : in.range(-2, 6);
        before_edit(inst, m);
        const mpso_status s = check(mpso_grid_inflate(inst, clearance));
        if (inst == nullptr) require(s == MPSO_INVALID_PARAMETER, "NULL instance accepted");
        after_edit(inst, m, s);
        break;
      }
      case 5: {
        const int which = in.range(-1, 3);
        mpso_cell s0{-7, -7, -7}, g0{-7, -7, -7};
        const bool null_out = in.flag();
        before_edit(inst, m);
        const mpso_status s = check(mpso_grid_load_paper(inst, which, null_out ? nullptr : &s0, null_out ? nullptr : &g0));
        const bool good = inst != nullptr && (which == 1 || which == 2);
        require((s == MPSO_OK) == good, "grid_load_paper accepts exactly environments 1 and 2");
        if (s == MPSO_OK) {
          const mpso::EnvironmentSpec& env = which == 1 ? mpso::kPaperEnv1 : mpso::kPaperEnv2;
          m.extent[0] = env.extent.x;
          m.extent[1] = env.extent.y;
          m.extent[2] = env.extent.z;
          if (!null_out) require(s0.x == env.start.x && g0.x == env.goal.x, "load_paper start/goal");
        }
        after_edit(inst, m, s);
        break;
      }
      case 6: {
        const mpso_cell c = read_cell(in);
        const int b = mpso_grid_blocked(inst, c);
        require(inst == nullptr ? b == -1 : (b == 0 || b == 1), "grid_blocked is -1, 0 or 1");
        if (inst != nullptr && !inside(m, c)) require(b == 1, "a cell outside the extent reads free");
        break;
      }
      case 7: {
        const mpso_cell a = read_cell(in), b = read_cell(in);
        const mpso_status s = check(mpso_check_reachable(inst, a, b));
        if (inst == nullptr) require(s == MPSO_INVALID_PARAMETER, "NULL instance accepted");
        break;
      }
      case 8:
      case 9: {  // start, with the cells of the last start or new ones
        mpso_params p;
        read_params(in, p);
        const bool keep = in.flag();
        const mpso_cell a = keep ? m.start : read_cell(in);
        const mpso_cell b = keep ? m.goal : read_cell(in);
        const bool null_params = (in.u8() & 0x1FU) == 0U;
        const mpso_status s = check(mpso_start(inst, a, b, null_params ? nullptr : &p, in.u32()));
        if (inst == nullptr || null_params) require(s == MPSO_INVALID_PARAMETER, "NULL instance or params accepted");
        if (tracing()) {
          std::fprintf(stderr, "  start%s: %s\n", null_params ? " (NULL params)" : "",
                       mpso_status_name(status_int(s)));
        }
        if (s == MPSO_OK) {
          m.start = a;
          m.goal = b;
          mpso_progress pr;
          require(mpso_get_progress(inst, &pr) == MPSO_OK && pr.status == MPSO_RUNNING && pr.evaluations == 0U,
                  "a started search is running with no evaluations");
        } else if (inst != nullptr) {  // C1: a NULL params pointer too
          mpso_progress pr;
          require(mpso_get_progress(inst, &pr) == MPSO_OK && pr.status != MPSO_RUNNING && pr.status != MPSO_OK,
                  "a refused start leaves a search running");
          check_no_points(inst, pr.status);
        }
        m.running = s == MPSO_OK;
        m.changed = false;
        break;
      }
      case 10:
      case 11:
      case 12: {  // step
        std::uint32_t budget = in.flag() ? static_cast<std::uint32_t>(in.range(0, 50)) : in.u32();
        if (work >= kWorkCap) budget = budget == 0U ? 0U : 1U;
        else if (budget > kWorkCap - work) budget = static_cast<std::uint32_t>(kWorkCap - work);
        work += budget;
        mpso_progress before{}, after{};
        const bool have_before = inst != nullptr && mpso_get_progress(inst, &before) == MPSO_OK;
        mpso_progress* out = in.flag() ? nullptr : &after;
        const mpso_status s = mpso_step(inst, budget, out);
        if (inst == nullptr || budget == 0U) {
          require(check(s) == MPSO_INVALID_PARAMETER, "NULL instance or budget 0 accepted");
          break;
        }
        if (out == nullptr) require(mpso_get_progress(inst, &after) == MPSO_OK, "get_progress");
        require(after.status == s, "progress.status is not the status step returned");
        if (have_before && before.status == MPSO_RUNNING) {
          require(after.evaluations >= before.evaluations && after.evaluations - before.evaluations <= budget,
                  "mpso_step(budget) did more than budget evaluations");
        }
        after_search(inst, m, s);
        break;
      }
      case 13: {  // a whole plan, small searches only
        mpso_params p;
        read_params(in, p);
        p.max_iterations = static_cast<std::uint16_t>(p.max_iterations % 31U);
        if (p.max_evaluations == 0U || p.max_evaluations > 3000U) p.max_evaluations = 3000U;
        if (work >= kWorkCap) break;
        work += p.max_evaluations;
        const mpso_cell a = read_cell(in), b = read_cell(in);
        mpso_progress pr{};
        const bool null_progress = in.flag();
        const mpso_status s = check(mpso_plan(inst, a, b, &p, in.u32(), null_progress ? nullptr : &pr));
        if (inst == nullptr) {
          require(s == MPSO_INVALID_PARAMETER, "NULL instance accepted");
          break;
        }
        require(s != MPSO_RUNNING, "mpso_plan returned MPSO_RUNNING");
        m.start = a;
        m.goal = b;
        m.changed = false;
        mpso_progress now{};
        require(mpso_get_progress(inst, &now) == MPSO_OK, "get_progress");
        if (now.status == s) {  // a search ran (not refused at start)
          after_search(inst, m, s);
        } else {
          m.running = false;
        }
        break;
      }
      case 14: {  // readers, any index
        const int n = mpso_best_point_count(inst);
        require(n >= 0 && n <= MPSO_C_MAX_PATH_POINTS, "point count out of range");
        mpso_point p;
        const int index = in.flag() ? static_cast<int>(in.i32()) : in.range(-1, MPSO_C_MAX_PATH_POINTS + 1);
        const mpso_status s = check(mpso_best_point(inst, index, &p));
        if (s == MPSO_OK) require(index >= 0 && index < n, "a point outside the count is readable");
        mpso_progress pr;
        const mpso_status g = check(mpso_get_progress(inst, in.flag() ? nullptr : &pr));
        if (inst == nullptr) require(g == MPSO_INVALID_PARAMETER && n == 0, "NULL instance has a path");
        break;
      }
      default: {  // status texts for any int
        const int v = in.flag() ? in.i32() : in.range(-3, static_cast<int>(MPSO_STATUS_COUNT) + 3);
        const char* msg = mpso_status_message(v);
        const char* name = mpso_status_name(v);
        require(msg != nullptr && name != nullptr && msg[0] != '\0' && name[0] != '\0', "a status text is empty");
        require(std::strchr(msg, '\n') == nullptr, "a status message is more than one line");
        break;
      }
    }
  }
  return 0;
}
