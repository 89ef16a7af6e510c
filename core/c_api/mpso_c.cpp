// The C interface over fixed-size planner instances (see mpso/mpso_c.h).
#include "mpso/mpso_c.h"

#include <cstddef>
#include <cstdint>
#include <new>

#include "mpso/mpso.hpp"

namespace {

using Grid = mpso::OccupancyGrid<MPSO_C_GRID_X, MPSO_C_GRID_Y, MPSO_C_GRID_Z>;
using Planner = mpso::Planner<Grid, MPSO_C_MAX_PARTICLES, MPSO_C_MAX_WAYPOINTS>;

static_assert(static_cast<int>(MPSO_STATUS_COUNT) == mpso::kStatusCount, "mpso_status out of step with mpso::Status");
static_assert(static_cast<int>(MPSO_NO_PATH_FOUND) == static_cast<int>(mpso::Status::kNoPathFound), "status values");
static_assert(static_cast<int>(MPSO_UNREACHABLE) == static_cast<int>(mpso::Status::kUnreachable), "status values");
static_assert(static_cast<int>(MPSO_ROUTE_OVER_CAPACITY) == static_cast<int>(mpso::Status::kRouteOverCapacity),
              "status values");
static_assert(static_cast<int>(MPSO_NOT_FLYABLE) == static_cast<int>(mpso::Status::kNotFlyable), "status values");
static_assert(static_cast<int>(MPSO_GRID_CHANGED) == static_cast<int>(mpso::Status::kGridChanged), "status values");
static_assert(static_cast<int>(MPSO_FLYABLE_UNDECIDED) == static_cast<int>(mpso::Status::kFlyableUndecided),
              "status values");
static_assert(static_cast<int>(MPSO_NOT_STARTED) == static_cast<int>(mpso::Status::kNotStarted), "status values");
static_assert(static_cast<int>(MPSO_NO_EARLIER_SEARCH) == static_cast<int>(mpso::Status::kNoEarlierSearch),
              "status values");
static_assert(static_cast<int>(MPSO_STOP_PATH_STILL_FREE) == static_cast<int>(mpso::StopReason::kPathStillFree),
              "stop reason values");
static_assert(static_cast<int>(MPSO_STOP_PROVEN_NOT_FLYABLE) == static_cast<int>(mpso::StopReason::kProvenNotFlyable),
              "stop reason values");
static_assert(static_cast<int>(MPSO_STOP_PROVEN_UNREACHABLE) == static_cast<int>(mpso::StopReason::kProvenUnreachable),
              "stop reason values");

}  // namespace

struct mpso_instance {
  Grid grid;
  mpso::ReachScratch<Grid> scratch;  // reachability proof
  Planner::Scratch guide;       // guide routes, lent to every search
#if MPSO_C_FLYABLE_NODES > 0
  // The flight-limit lattice, lent to every search (3 bytes a cell, some 35 a state).
  mpso::FlyableScratch<MPSO_C_FLYABLE_NODES, MPSO_C_GRID_X * MPSO_C_GRID_Y * MPSO_C_GRID_Z> fly;
  mpso::FlyableStore* fly_store() { return fly.get(); }
#else
  mpso::FlyableStore* fly_store() { return nullptr; }
#endif
  Planner planner;  // notices a grid written after its start (the grid's change count)
};

namespace {

// Raw static storage, built in place on first use: no static constructor.
alignas(mpso_instance) unsigned char g_storage[MPSO_C_INSTANCES][sizeof(mpso_instance)];
bool g_built[MPSO_C_INSTANCES];

mpso_status to_c(mpso::Status s) { return static_cast<mpso_status>(static_cast<int>(s)); }
mpso::Cell to_core(const mpso_cell& c) { return mpso::Cell{c.x, c.y, c.z}; }
mpso_cell to_c(const mpso::Cell& c) { return mpso_cell{c.x, c.y, c.z}; }

mpso::Params to_core(const mpso_params& p) {
  mpso::Params q = mpso::tuned_preset();  // fields the C struct lacks keep the default
  q.particles = p.particles;
  q.waypoints = p.waypoints;
  q.inertia = p.inertia;
  q.inertia_improved = p.inertia_improved;
  q.c1 = p.c1;
  q.c2 = p.c2;
  q.max_speed = p.max_speed;
  q.max_iterations = p.max_iterations;
  q.stall_iterations = p.stall_iterations;
  q.error_factor = p.error_factor;
  q.repair_radius = p.repair_radius;
  q.adaptive_inertia = p.adaptive_inertia != 0U;
  q.stop_on_error_factor = p.stop_on_error_factor != 0U;
  q.straight_line_particle = p.straight_line_particle != 0U;
  q.refine_gbest = p.refine_gbest != 0U;
  q.max_evaluations = p.max_evaluations;
  q.guide_after = p.guide_after;
  q.guide_first = p.guide_first != 0U;
  q.guide_diagonal = p.guide_diagonal != 0U;
  q.swarm_when_guided = p.swarm_when_guided != 0U;
  q.max_climb_deg = p.max_climb_deg;
  q.max_descent_deg = p.max_descent_deg;
  q.max_turn_deg = p.max_turn_deg;
  q.min_turn_radius = p.min_turn_radius;
  return q;
}

void to_c(const mpso::Params& q, mpso_params* p) {
  p->particles = q.particles;
  p->waypoints = q.waypoints;
  p->inertia = q.inertia;
  p->inertia_improved = q.inertia_improved;
  p->c1 = q.c1;
  p->c2 = q.c2;
  p->max_speed = q.max_speed;
  p->max_iterations = q.max_iterations;
  p->stall_iterations = q.stall_iterations;
  p->error_factor = q.error_factor;
  p->repair_radius = q.repair_radius;
  p->adaptive_inertia = q.adaptive_inertia ? 1U : 0U;
  p->stop_on_error_factor = q.stop_on_error_factor ? 1U : 0U;
  p->straight_line_particle = q.straight_line_particle ? 1U : 0U;
  p->refine_gbest = q.refine_gbest ? 1U : 0U;
  p->max_evaluations = q.max_evaluations;
  p->guide_after = q.guide_after;
  p->guide_first = q.guide_first ? 1U : 0U;
  p->guide_diagonal = q.guide_diagonal ? 1U : 0U;
  p->swarm_when_guided = q.swarm_when_guided ? 1U : 0U;
  p->max_climb_deg = q.max_climb_deg;
  p->max_descent_deg = q.max_descent_deg;
  p->max_turn_deg = q.max_turn_deg;
  p->min_turn_radius = q.min_turn_radius;
}

// The best path may be read while the search runs and once it found a free path.
bool path_readable(mpso::Status s) { return s == mpso::Status::kOk || s == mpso::Status::kRunning; }

void fill_progress(const mpso_instance& inst, mpso_progress* out) {
  if (out == nullptr) return;
  const mpso::Progress p = inst.planner.progress();
  out->status = to_c(p.status);
  out->iteration = p.iteration;
  out->evaluations = p.evaluations;
  // Only the path the readers hand out is described (mpso_c.h).
  const bool path = path_readable(p.status);
  out->blocked_cells = path ? p.best.blocked_cells : MPSO_NO_PATH_BLOCKED_CELLS;
  out->length = path ? p.best.length : 0.0F;
  out->stop_reason = static_cast<mpso_stop_reason>(static_cast<int>(p.stop_reason));
  out->waypoints = static_cast<uint16_t>(inst.planner.waypoints());
  out->guide_turns = static_cast<uint16_t>(inst.planner.guide_turns());
}

}  // namespace

extern "C" {

mpso_instance* mpso_get_instance(unsigned index) {
  if (index >= MPSO_C_INSTANCES) return nullptr;
  if (!g_built[index]) {
    new (g_storage[index]) mpso_instance();  // placement new: no allocation
    g_built[index] = true;
  }
  return std::launder(reinterpret_cast<mpso_instance*>(g_storage[index]));
}

void mpso_params_paper(mpso_params* out) {
  if (out != nullptr) to_c(mpso::paper_preset(), out);
}
void mpso_params_tuned(mpso_params* out) {
  if (out != nullptr) to_c(mpso::tuned_preset(), out);
}

mpso_status mpso_grid_reset(mpso_instance* inst, int32_t ex, int32_t ey, int32_t ez) {
  if (inst == nullptr) return MPSO_INVALID_PARAMETER;
  return to_c(inst->grid.reset(ex, ey, ez));
}

mpso_status mpso_grid_set(mpso_instance* inst, mpso_cell cell, int occupied) {
  if (inst == nullptr) return MPSO_INVALID_PARAMETER;
  if (!inst->grid.contains(to_core(cell))) return MPSO_INVALID_PARAMETER;
  inst->grid.set(to_core(cell), occupied != 0);
  return MPSO_OK;
}

mpso_status mpso_grid_fill_box(mpso_instance* inst, const mpso_box* box, int occupied) {
  if (inst == nullptr || box == nullptr) return MPSO_INVALID_PARAMETER;
  inst->grid.fill_box(mpso::CellBox{to_core(box->min), to_core(box->max)}, occupied != 0);
  return MPSO_OK;
}

mpso_status mpso_grid_inflate(mpso_instance* inst, int clearance) {
  if (inst == nullptr) return MPSO_INVALID_PARAMETER;
  return to_c(inst->grid.inflate(clearance));
}

mpso_status mpso_grid_load_paper(mpso_instance* inst, int which, mpso_cell* start, mpso_cell* goal) {
  if (inst == nullptr || (which != 1 && which != 2)) return MPSO_INVALID_PARAMETER;
  const mpso::EnvironmentSpec& env = which == 1 ? mpso::kPaperEnv1 : mpso::kPaperEnv2;
  const mpso::Status s = mpso::load_environment(env, inst->grid);
  if (start != nullptr) *start = to_c(env.start);
  if (goal != nullptr) *goal = to_c(env.goal);
  return to_c(s);
}

int mpso_grid_blocked(const mpso_instance* inst, mpso_cell cell) {
  if (inst == nullptr) return -1;
  return inst->grid.blocked(to_core(cell)) ? 1 : 0;
}

mpso_status mpso_check_reachable(mpso_instance* inst, mpso_cell start, mpso_cell goal) {
  if (inst == nullptr) return MPSO_INVALID_PARAMETER;
  return to_c(mpso::check_reachable(inst->grid, to_core(start), to_core(goal), inst->scratch));
}

mpso_status mpso_start(mpso_instance* inst, mpso_cell start, mpso_cell goal, const mpso_params* params,
                       uint32_t seed) {
  if (inst == nullptr) return MPSO_INVALID_PARAMETER;
  if (params == nullptr) {
    // Refused like any other bad parameter: through the core's start(), so
    // the last search ends and its path is gone (all-zero Params are invalid).
    (void)inst->planner.start(inst->grid, to_core(start), to_core(goal), mpso::Params{}, seed, &inst->guide);
    return MPSO_INVALID_PARAMETER;
  }
  return to_c(inst->planner.start(inst->grid, to_core(start), to_core(goal), to_core(*params), seed, &inst->guide,
                                           inst->fly_store()));
}

mpso_status mpso_step(mpso_instance* inst, uint32_t budget, mpso_progress* progress) {
  if (inst == nullptr || budget == 0U) return MPSO_INVALID_PARAMETER;
  const mpso::Status s = inst->planner.step(budget);
  fill_progress(*inst, progress);
  return to_c(s);
}

namespace {
// mpso_step until the search ends (after a successful start or replan start).
mpso_status step_to_end(mpso_instance* inst, mpso_progress* progress) {
  mpso_status s = MPSO_RUNNING;
  while (s == MPSO_RUNNING) s = mpso_step(inst, UINT32_MAX, progress);
  return s;
}
}  // namespace

mpso_status mpso_plan(mpso_instance* inst, mpso_cell start, mpso_cell goal, const mpso_params* params,
                      uint32_t seed, mpso_progress* progress) {
  const mpso_status s = mpso_start(inst, start, goal, params, seed);
  return s == MPSO_OK ? step_to_end(inst, progress) : s;
}

mpso_status mpso_replan_start(mpso_instance* inst, mpso_cell from, uint32_t seed) {
  if (inst == nullptr) return MPSO_INVALID_PARAMETER;
  return to_c(inst->planner.replan_start(inst->grid, to_core(from), seed));
}

mpso_status mpso_replan(mpso_instance* inst, mpso_cell from, uint32_t seed, mpso_progress* progress) {
  const mpso_status s = mpso_replan_start(inst, from, seed);
  return s == MPSO_OK ? step_to_end(inst, progress) : s;
}

mpso_status mpso_get_progress(const mpso_instance* inst, mpso_progress* progress) {
  if (inst == nullptr || progress == nullptr) return MPSO_INVALID_PARAMETER;
  fill_progress(*inst, progress);
  return MPSO_OK;
}

int mpso_best_point_count(const mpso_instance* inst) {
  if (inst == nullptr || !path_readable(inst->planner.status())) return 0;
  return inst->planner.best_point_count();
}

mpso_status mpso_best_point(const mpso_instance* inst, int index, mpso_point* out) {
  if (inst == nullptr || out == nullptr) return MPSO_INVALID_PARAMETER;
  const mpso::Status s = inst->planner.status();
  if (!path_readable(s)) return to_c(s);
  if (index < 0 || index >= inst->planner.best_point_count()) return MPSO_INVALID_PARAMETER;
  const mpso::Vec3 p = inst->planner.best_point(index);
  out->x = p.x();
  out->y = p.y();
  out->z = p.z();
  return MPSO_OK;
}

const char* mpso_version() { return MPSO_VERSION_STRING; }

uint32_t mpso_version_number() { return static_cast<uint32_t>(MPSO_VERSION_NUMBER); }

// The core's int overloads: range-checked before any conversion to an enum.
const char* mpso_status_message(int status) { return mpso::status_message(status); }

const char* mpso_status_name(int status) { return mpso::status_name(status); }

}  // extern "C"
