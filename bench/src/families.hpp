// The worlds of a bench run: the paper's two environments, the generated
// families (mpso_host::kWorldFamilies) per size, the scaling study, and the
// sampled rows of the Moving AI A1 map.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "bench_config.hpp"
#include "mpso_bench/world.hpp"
#include "mpso_host/scenario.hpp"
#include "runners.hpp"

namespace mpso_bench {

struct Job {
  World w;
  std::uint32_t seed = 1;
  WorldPlan plan;
};

// Every world but the Moving AI rows, in the order they run.
std::vector<Job> generated_jobs(const Config& cfg);

// The Moving AI map and the rows of it the run samples (--movingai-stride,
// -limit, -max-optimal); none when the family is not asked for. An error
// (the map or its scenario file missing or bad) is returned, "" when none.
struct MovingAiSample {
  mpso_host::Scenario map;
  std::vector<mpso_host::MovingAiRow> rows;
  std::vector<std::size_t> picked;
};
std::string sample_movingai(const Config& cfg, MovingAiSample& sample);

}  // namespace mpso_bench
