// Running the planners on one world: the grid references (A*, Theta*), the
// MPSO presets, plain PSO and the OMPL peers, each row into the Output.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "bench_config.hpp"
#include "bench_output.hpp"
#include "mpso_bench/world.hpp"
#include "mpso_host/scenario.hpp"

namespace mpso_bench {

// Which planners and tables a world gets.
struct WorldPlan {
  bool refs = true, mpso = true, plain = true, ompl = true, anytime = true, memory = false;
};

// Runs `w` on the smallest of the tools' grid capacities that holds it, as
// mpso-plan does; false when none does.
bool run_any(const World& w, const Config& cfg, std::uint32_t seed, const WorldPlan& plan, Output& out);

// Rows `picked` of a Moving AI map: the map's cells are filled into the grids
// once, each row brings start, goal and its listed optimum. False when the
// map fits none of the grids.
bool run_movingai(const mpso_host::Scenario& map, const std::vector<mpso_host::MovingAiRow>& rows,
                  const std::vector<std::size_t>& picked, const Config& cfg, Output& out, ProgressBar& bar);

}  // namespace mpso_bench
