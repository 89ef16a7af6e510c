// Search parameters and the named presets.
#pragma once

#include <cstdint>

namespace mpso {

struct Params {
  std::uint16_t particles;          // swarm size, 1..MaxParticles
  std::uint16_t waypoints;          // intermediate waypoints P1..Pn-1 per particle, 1..MaxWaypoints
  float inertia;                    // w: after a move that did not improve pbest (always, if not adaptive)
  float inertia_improved;           // w after a move that improved pbest (adaptive inertia only)
  float c1;                         // cognitive factor (pull to pbest)
  float c2;                         // social factor (pull to gbest)
  float max_speed;                  // velocity clamp per coordinate, cells per iteration
  std::uint16_t max_iterations;     // hard stop, 1..65535 (twice that with the flight-limit lattice's route polished)
  std::uint16_t stall_iterations;   // error-factor window: iterations without progress before stopping
  float error_factor;               // progress = gbest length drops by more than this fraction
  std::uint8_t repair_radius;       // cells searched around a waypoint inside an obstacle (0 = no repair)
  bool adaptive_inertia;            // paper: improved particles keep momentum, failed ones lose it
  bool stop_on_error_factor;        // paper: stop when gbest stops improving
  bool straight_line_particle;      // seed particle 0 on the straight line S-D
  bool refine_gbest;                // string-pull gbest once per iteration (local search)
  std::uint32_t max_evaluations;    // hard cap on fitness evaluations, 0 = none beyond the iteration cap
  std::uint16_t guide_after;        // iterations without a free path before a guide route is sought (0 = never)
  bool guide_first;                 // trace the guide route before the swarm and start one particle on it
  bool guide_diagonal;              // also trace a wave of all 26 moves: a second route, another particle
  bool swarm_when_guided;           // particles keep moving once a guide route made gbest collision-free
  // Flight limits (flight_limits.hpp), degrees; 0 = none. Constraints, not
  // preferences: kOk only for a path within all of them (else kNotFlyable).
  float max_climb_deg;              // climb of a segment, atan2(dz, horizontal length), 0..90
  float max_descent_deg;            // descent of a segment, atan2(-dz, horizontal length), 0..90
  float max_turn_deg;               // angle between consecutive segment directions, 0..180
  // Fixed-wing turns, cells; 0 = none: at every corner of turn angle theta,
  // R tan(theta / 2) fits within half of each straight run beside it (a
  // fillet of radius R fits, and two fillets never overlap), 0..16384.
  float min_turn_radius;
};

// Limits enforced by Planner::start; they keep every loop's bound small and visible.
constexpr float kMaxCoefficient = 8.0F;    // inertia, c1, c2 in [0, 8]
constexpr float kMaxSpeedLimit = 8192.0F;  // cells per iteration
constexpr std::uint8_t kMaxRepairRadius = 16;
constexpr float kMaxTurnRadius = 16384.0F;  // cells, the lattice's coordinate range

// The paper as printed: 10 particles, w = 0.02, c1 = c2 = 2, adaptive inertia,
// repair, error factor. The paper does not give the waypoint count, the
// improved-particle inertia, the velocity clamp or the stopping window: the
// values here are this project's choices (see the README).
constexpr Params paper_preset() {
  return Params{
      10,      // particles
      8,       // waypoints
      0.02F,   // inertia (paper)
      0.9F,    // inertia_improved
      2.0F,    // c1 (paper)
      2.0F,    // c2 (paper)
      4.0F,    // max_speed
      200,     // max_iterations
      20,      // stall_iterations
      0.001F,  // error_factor
      4,       // repair_radius
      true,    // adaptive_inertia
      true,    // stop_on_error_factor
      false,   // straight_line_particle
      false,   // refine_gbest
      0,       // max_evaluations
      0,       // guide_after
      false,   // guide_first
      false,   // guide_diagonal
      true,    // swarm_when_guided
      0.0F,    // max_climb_deg: no limit
      0.0F,    // max_descent_deg: no limit
      0.0F,    // max_turn_deg: no limit
    0.0F,    // min_turn_radius: no limit
  };
}

// The project's default: the paper's algorithm plus a straight-line seed
// particle and local refinement of gbest (string-pulling and pattern moves).
// When the caller lends scratch memory (Planner::Scratch: two bit planes and
// the wave's marks), two guide routes (guide_path.hpp: a face-move wave and a
// 26-move wave) are traced first and seed the second and third particles; the
// first wave also proves an unreachable goal. Once a guide route has made
// gbest collision-free, the iterations refine gbest only: measured on 438
// generated and Moving AI worlds, the particle moves never changed the
// result then (README). Stall window 10: on the same worlds no path got more
// than 0.23 % longer than with 20, at 30 % fewer evaluations. Without scratch
// the swarm runs alone.
constexpr Params tuned_preset() {
  Params p = paper_preset();
  p.straight_line_particle = true;
  p.refine_gbest = true;
  p.guide_after = 5;
  p.guide_first = true;
  p.guide_diagonal = true;
  p.swarm_when_guided = false;
  p.stall_iterations = 10;
  return p;
}

// Plain PSO, the paper's baseline: constant inertia, no repair, no adaptive
// weight, no error factor (runs all iterations).
constexpr Params plain_pso_preset() {
  Params p = paper_preset();
  p.inertia = 0.7F;
  p.adaptive_inertia = false;
  p.repair_radius = 0;
  p.stop_on_error_factor = false;
  return p;
}

// The named presets, one table for every front end (mpso-plan --preset, the
// bench's columns, the qemu benchmarks).
struct NamedPreset {
  const char* name;
  Params params;
};
inline constexpr NamedPreset kNamedPresets[] = {
    {"paper", paper_preset()},
    {"tuned", tuned_preset()},
    {"plain-pso", plain_pso_preset()},
};
inline constexpr int kNamedPresetCount = static_cast<int>(sizeof(kNamedPresets) / sizeof(kNamedPresets[0]));

// The preset called `name`, or nullptr (no <cstring> on bare targets).
constexpr const NamedPreset* find_preset(const char* name) {
  for (const NamedPreset& p : kNamedPresets) {
    int i = 0;
    while (p.name[i] != '\0' && p.name[i] == name[i]) ++i;
    if (p.name[i] == name[i]) return &p;
  }
  return nullptr;
}

}  // namespace mpso
