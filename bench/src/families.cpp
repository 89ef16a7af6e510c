#include "families.hpp"

#include "mpso/mpso.hpp"
#include "mpso_host/worldgen.hpp"

namespace mpso_bench {
namespace {

// A generated world of one of mpso_host::kWorldFamilies.
World generated(const std::string& family, int edge, std::uint32_t seed) {
  World w;
  (void)mpso_host::generate_world(family, edge, seed, w.scenario);  // the families are the generator's own
  w.family = family;
  w.expect_path = family != "sealed";
  return w;
}

World paper_world(const mpso::EnvironmentSpec& e) {
  World w;
  w.scenario = mpso_host::scenario_from_environment(e);
  w.family = "paper";
  return w;
}

}  // namespace

std::vector<Job> generated_jobs(const Config& cfg) {
  std::vector<Job> jobs;
  if (cfg.has("paper")) {
    jobs.push_back({paper_world(mpso::kPaperEnv1), 1U, {}});
    jobs.push_back({paper_world(mpso::kPaperEnv2), 2U, {}});
  }
  for (const int n : cfg.sizes) {
    for (const std::string fam : {"urban", "walls", "sealed", "slabs"}) {
      if (!cfg.has(fam)) continue;
      if (fam == "walls" && n > cfg.walls_max_edge) continue;
      if (fam == "sealed" && n > cfg.sealed_max_edge) continue;
      const int count = fam == "urban" ? cfg.urban : fam == "walls" ? cfg.walls : fam == "sealed" ? cfg.sealed : cfg.slabs;
      for (int k = cfg.first; k < cfg.first + count; ++k) {
        Job j;
        j.w = generated(fam, n, static_cast<std::uint32_t>(k));
        j.seed = static_cast<std::uint32_t>(k + 1);
        j.plan.memory = fam == "urban" && k == 0;
        j.plan.anytime = fam != "sealed";
        jobs.push_back(j);
      }
    }
  }
  if (cfg.has("scaling"))
    for (const int n : cfg.scaling_sizes)
      for (int k = 0; k < cfg.scaling; ++k) {
        Job j;
        j.w = generated("urban", n, static_cast<std::uint32_t>(1000 + k));
        j.w.family = "scaling";
        j.seed = static_cast<std::uint32_t>(k + 1);
        j.plan.plain = false;
        j.plan.ompl = false;
        j.plan.anytime = false;
        j.plan.memory = k == 0;
        jobs.push_back(j);
      }
  return jobs;
}

std::string sample_movingai(const Config& cfg, MovingAiSample& sample) {
  if (!cfg.has("movingai") || cfg.movingai_stride <= 0) return {};
  // Moving AI rows share one map, read by the same strict reader as mpso-plan's.
  const std::string map = cfg.movingai_dir + "/A1.3dmap";
  std::string e = mpso_host::load_movingai_map(map, sample.map);
  if (e.empty()) e = mpso_host::load_movingai_rows(map + ".3dscen", map, sample.map.extent, sample.rows);
  if (!e.empty()) return e;
  const std::vector<mpso_host::MovingAiRow>& rows = sample.rows;
  for (std::size_t i = static_cast<std::size_t>(cfg.movingai_first); i < rows.size();
       i += static_cast<std::size_t>(cfg.movingai_stride)) {
    if (cfg.movingai_limit > 0 && sample.picked.size() >= static_cast<std::size_t>(cfg.movingai_limit)) break;
    if (cfg.movingai_max_optimal > 0.0 && rows[i].optimal > cfg.movingai_max_optimal) continue;
    sample.picked.push_back(i);
  }
  return {};
}

}  // namespace mpso_bench
