/* C interface of the MPSO planner for flight software written in C.
 *
 * Fixed-size, statically allocated instances: MPSO_C_INSTANCES planners, each
 * with its own occupancy grid of MPSO_C_GRID_X x _Y x _Z cells, a reachability
 * scratch (one bit plane and 1/31 of a plane of marks) for the proof, the guide scratch (two bit planes, lent to every
 * search, as on the host), the flight-limit lattice's store (MPSO_C_FLYABLE_NODES states of 32 bytes
 * and 3 bytes a grid cell; 0, the default, lends none: then a search with flight limits that finds no
 * flyable path ends MPSO_FLYABLE_UNDECIDED, never MPSO_NOT_FLYABLE), MPSO_C_MAX_PARTICLES particles of up to
 * MPSO_C_MAX_WAYPOINTS waypoints. The capacities are macros an integrator may
 * define (the same values for mpso_c.cpp and every file that includes this
 * header; CMake: the MPSO_C_* cache variables). No heap, no exceptions, and no static
 * constructors (an instance is built in place on first use, so C start-up
 * code without C++ init arrays works). Not thread-safe: one task owns one
 * instance, and the first mpso_get_instance() of each index must not race. Every function returns an mpso_status (or a value documented
 * with it); mpso_status_message() has a one-line text for each.
 *
 * Flow: mpso_instance(i) -> mpso_grid_reset/fill_box/set (or
 * mpso_grid_load_paper) -> mpso_start -> mpso_step(budget) until it returns
 * something other than MPSO_RUNNING (or mpso_plan for both). The best path
 * so far is readable with mpso_best_point() while the search runs and after
 * MPSO_OK; after any other final status the readers return no points, so
 * flight code cannot fly a path that collides. Writing the grid of a started
 * instance (any mpso_grid_* call that writes cells or the extent, even the
 * values they had) ends its search, finished or not: MPSO_GRID_CHANGED, with
 * no points, until the next mpso_start. A refused edit (an error status) and a
 * box clipped to nothing write nothing and leave the search as it was. */
#ifndef MPSO_C_H
#define MPSO_C_H

#include <stdint.h>

#include "mpso/version.hpp" /* MPSO_VERSION_MAJOR/MINOR/PATCH, MPSO_VERSION_STRING, MPSO_VERSION_NUMBER */

#ifdef __cplusplus
extern "C" {
#endif

#ifndef MPSO_C_GRID
#define MPSO_C_GRID 25 /* default grid capacity per axis, cells */
#endif
#ifndef MPSO_C_GRID_X
#define MPSO_C_GRID_X MPSO_C_GRID
#endif
#ifndef MPSO_C_GRID_Y
#define MPSO_C_GRID_Y MPSO_C_GRID
#endif
#ifndef MPSO_C_GRID_Z
#define MPSO_C_GRID_Z MPSO_C_GRID
#endif
#ifndef MPSO_C_MAX_PARTICLES
#define MPSO_C_MAX_PARTICLES 10
#endif
#ifndef MPSO_C_MAX_WAYPOINTS
#define MPSO_C_MAX_WAYPOINTS 8 /* intermediate waypoints; a path has up to MPSO_C_MAX_WAYPOINTS + 2 points */
#endif
#define MPSO_C_MAX_PATH_POINTS (MPSO_C_MAX_WAYPOINTS + 2)
#ifndef MPSO_C_FLYABLE_NODES
#define MPSO_C_FLYABLE_NODES 0 /* lattice states (32 bytes each), 0 = no lattice; the CMake build: 4096 on the host, 0 on targets */
#endif
#ifndef MPSO_C_INSTANCES
#define MPSO_C_INSTANCES 2
#endif

/* Same values as mpso::Status. */
typedef enum mpso_status {
  MPSO_OK = 0,              /* a collision-free path within the flight limits is available */
  MPSO_RUNNING = 1,         /* mpso_step: the search goes on, call again */
  MPSO_INVALID_EXTENT = 2,  /* grid extent is zero or larger than MPSO_C_GRID */
  MPSO_START_OUTSIDE_GRID = 3,
  MPSO_GOAL_OUTSIDE_GRID = 4,
  MPSO_START_BLOCKED = 5,
  MPSO_GOAL_BLOCKED = 6,
  MPSO_START_EQUALS_GOAL = 7,
  MPSO_INVALID_PARAMETER = 8, /* also: a NULL pointer or a bad index */
  MPSO_NOT_STARTED = 9,
  MPSO_UNREACHABLE = 10,    /* proven: no free route joins start and goal */
  MPSO_NO_PATH_FOUND = 11,  /* the search ended without a collision-free path */
  MPSO_ROUTE_OVER_CAPACITY = 12, /* no free path; the guide route needs more than MPSO_C_MAX_WAYPOINTS */
  MPSO_NOT_FLYABLE = 13,    /* proven: no path of the flight-limit lattice joins start and goal within the limits */
  MPSO_GRID_CHANGED = 14,   /* the grid was written after mpso_start: the search ended, no path */
  MPSO_FLYABLE_UNDECIDED = 15, /* no path within the flight limits found, none proven impossible */
  MPSO_NO_EARLIER_SEARCH = 16, /* mpso_replan before a search that left a path (or after a refused one) */
  MPSO_STATUS_COUNT = 17    /* new values are added before it: every status keeps its number */
} mpso_status;

typedef enum mpso_stop_reason {
  MPSO_STOP_NONE = 0,
  MPSO_STOP_CONVERGED = 1,
  MPSO_STOP_ITERATION_LIMIT = 2,
  MPSO_STOP_EVALUATION_LIMIT = 3,
  MPSO_STOP_PROVEN_UNREACHABLE = 4,
  MPSO_STOP_PROVEN_NOT_FLYABLE = 5, /* the flight-limit lattice holds no path (MPSO_NOT_FLYABLE) */
  MPSO_STOP_PATH_STILL_FREE = 6     /* a replan kept the last path ahead of the vehicle: still free */
} mpso_stop_reason;

typedef struct mpso_cell {
  int32_t x, y, z;
} mpso_cell;

typedef struct mpso_box { /* inclusive */
  mpso_cell min, max;
} mpso_box;

typedef struct mpso_point { /* cell units; cell (x, y, z) is centred on (x, y, z) */
  float x, y, z;
} mpso_point;

/* Search parameters: the fields of mpso::Params (see params.hpp). */
typedef struct mpso_params {
  uint16_t particles;        /* 1..MPSO_C_MAX_PARTICLES */
  uint16_t waypoints;        /* 1..MPSO_C_MAX_WAYPOINTS */
  float inertia;
  float inertia_improved;
  float c1;
  float c2;
  float max_speed;
  uint16_t max_iterations;
  uint16_t stall_iterations;
  float error_factor;
  uint8_t repair_radius;
  uint8_t adaptive_inertia;       /* 0 or 1 */
  uint8_t stop_on_error_factor;   /* 0 or 1 */
  uint8_t straight_line_particle; /* 0 or 1 */
  uint8_t refine_gbest;           /* 0 or 1 */
  uint32_t max_evaluations;       /* 0 = no cap beyond max_iterations */
  uint16_t guide_after;           /* 0 = never */
  uint8_t guide_first;            /* 0 or 1: trace the guide routes before the swarm */
  uint8_t guide_diagonal;         /* 0 or 1: a second route over all 26 moves */
  uint8_t swarm_when_guided;      /* 0 or 1: particles keep moving once a guide route is collision-free */
  float max_climb_deg;            /* 0..90, 0 = no limit: atan2(dz, horizontal length) of a segment */
  float max_descent_deg;          /* 0..90, 0 = no limit: atan2(-dz, horizontal length) */
  float max_turn_deg;             /* 0..180, 0 = no limit: angle between consecutive segment directions */
  float min_turn_radius;          /* cells, 0..16384, 0 = none: at a corner of angle t, R tan(t/2) <= half of each
                                     straight run beside it (a fixed wing's fillet fits) */
} mpso_params;

/* blocked_cells of a progress without a path: worse than any path. */
#define MPSO_NO_PATH_BLOCKED_CELLS UINT32_MAX

/* The path fields (blocked_cells, length) describe the path that
 * mpso_best_point() reads: while MPSO_RUNNING and after MPSO_OK. With any
 * other status there is no path and they are MPSO_NO_PATH_BLOCKED_CELLS and 0
 * (as while running before the first evaluation), never a stale path's
 * values; so blocked_cells == 0 always means a readable collision-free path.
 * The other fields describe the search: zero before the first successful
 * mpso_start and after a refused one, the ended search's values after a final
 * status (MPSO_GRID_CHANGED included). */
typedef struct mpso_progress {
  mpso_status status;       /* MPSO_RUNNING while the search goes on */
  uint16_t iteration;       /* completed swarm iterations */
  uint32_t evaluations;     /* fitness evaluations so far */
  uint32_t blocked_cells;   /* of the best path so far; 0 = collision-free; see above without a path */
  float length;             /* of the best path so far, cells; 0 without a path */
  mpso_stop_reason stop_reason;
  uint16_t waypoints;       /* intermediate waypoints of this search (more than asked for a guide route) */
  uint16_t guide_turns;     /* most turning points of a guide route; > MPSO_C_MAX_WAYPOINTS: did not fit */
} mpso_progress;

typedef struct mpso_instance mpso_instance; /* opaque, statically allocated */

/* Instance `index` (0..MPSO_C_INSTANCES-1), or NULL. Its grid starts empty
 * with the full capacity as extent. */
mpso_instance* mpso_get_instance(unsigned index);

/* Presets: the paper's parameters, and the project's tuned default. */
void mpso_params_paper(mpso_params* out);
void mpso_params_tuned(mpso_params* out);

/* Grid editing: a call that writes the grid ends a started search (MPSO_GRID_CHANGED). */
mpso_status mpso_grid_reset(mpso_instance* inst, int32_t ex, int32_t ey, int32_t ez);
mpso_status mpso_grid_set(mpso_instance* inst, mpso_cell cell, int occupied);
mpso_status mpso_grid_fill_box(mpso_instance* inst, const mpso_box* box, int occupied);
mpso_status mpso_grid_inflate(mpso_instance* inst, int clearance);
/* Loads the paper's environment 1 or 2 and returns its start and goal. */
mpso_status mpso_grid_load_paper(mpso_instance* inst, int which, mpso_cell* start, mpso_cell* goal);
/* 1 when the cell is occupied or outside the extent, 0 when free, -1 for NULL. */
int mpso_grid_blocked(const mpso_instance* inst, mpso_cell cell);

/* MPSO_OK when a free route exists, MPSO_UNREACHABLE when proven not. */
mpso_status mpso_check_reachable(mpso_instance* inst, mpso_cell start, mpso_cell goal);

/* Validates and sets up the search; no evaluation happens yet. */
mpso_status mpso_start(mpso_instance* inst, mpso_cell start, mpso_cell goal, const mpso_params* params,
                       uint32_t seed);
/* At most `budget` (>= 1) fitness evaluations of work, then MPSO_RUNNING or the
 * final status. `progress` may be NULL. */
mpso_status mpso_step(mpso_instance* inst, uint32_t budget, mpso_progress* progress);
/* mpso_start and mpso_step to the end. */
mpso_status mpso_plan(mpso_instance* inst, mpso_cell start, mpso_cell goal, const mpso_params* params,
                      uint32_t seed, mpso_progress* progress);
mpso_status mpso_get_progress(const mpso_instance* inst, mpso_progress* progress);

/* Replanning after the map changed: edit the instance's grid (mpso_grid_set,
 * mpso_grid_fill_box), then plan again to the last search's goal from the
 * vehicle's cell `from`, with the last search's params, reusing its path:
 * kept when the part ahead of `from` is still free (MPSO_STOP_PATH_STILL_FREE),
 * else repaired by a detour around the cut, else a full plan from `from`.
 * Refused with MPSO_NO_EARLIER_SEARCH (no search yet, or the last start or
 * replan was refused), MPSO_START_OUTSIDE_GRID / MPSO_START_BLOCKED for
 * `from`, MPSO_GOAL_BLOCKED when the goal was built over, MPSO_START_EQUALS_GOAL;
 * a refused replan exposes no path. mpso_replan_start then mpso_step, or
 * mpso_replan to the end (`progress` may be NULL). */
mpso_status mpso_replan_start(mpso_instance* inst, mpso_cell from, uint32_t seed);
mpso_status mpso_replan(mpso_instance* inst, mpso_cell from, uint32_t seed, mpso_progress* progress);

/* Best path so far: point 0 is the start, point count-1 the goal. While
 * MPSO_RUNNING it may still collide (progress.blocked_cells > 0); after a final
 * status other than MPSO_OK the count is 0 and mpso_best_point returns that
 * status. */
int mpso_best_point_count(const mpso_instance* inst);
mpso_status mpso_best_point(const mpso_instance* inst, int index, mpso_point* out);

/* The version the library was built as: MPSO_VERSION_STRING ("0.3.0") and
 * MPSO_VERSION_NUMBER (major * 1000000 + minor * 1000 + patch) of its
 * mpso/version.hpp. Compare them with the macros to catch a header that does
 * not belong to the linked library. */
const char* mpso_version(void); /* never NULL */
uint32_t mpso_version_number(void);

/* Any int is accepted (an mpso_status converts to it): a value that is not a
 * status gives "unknown status" / "unknown", so a number from a log or another
 * language needs no cast to mpso_status (a C++ caller's cast of an out-of-range
 * value to the enum would be undefined behaviour). */
const char* mpso_status_message(int status); /* never NULL */
const char* mpso_status_name(int status);    /* short name, never NULL */

#ifdef __cplusplus
}
#endif

#endif /* MPSO_C_H */
