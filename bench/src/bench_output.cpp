#include "bench_output.hpp"

#include <cmath>
#include <cstdio>

namespace mpso_bench {

Row row_for(const World& w, int edge, const std::string& planner, const Refs& refs) {
  Row r;
  r.family = w.family;
  r.world = w.scenario.name;
  r.edge = edge;
  r.planner = planner;
  r.theta = refs.theta;
  r.astar = refs.astar;
  r.optimum = w.listed_optimum;
  return r;
}

bool Output::open(const std::string& folder) {
  return runs_.open(
             folder + "/runs.csv",
             "family,world,edge,planner,budget_ms,returned,valid,length,theta,astar,optimum,evals,time_ms,mem_bytes,"
             "mem_kind,iterations,stop,cpu_ms") &&
         anytime.open(folder + "/anytime.csv",
                      "family,world,edge,planner,ompl_best,ompl_best_planner,mpso_final,mpso_final_ms,"
                      "mpso_time_to_ompl_best_ms,ompl_raw_best,ompl_raw_best_planner,mpso_time_to_ompl_raw_best_ms") &&
         memory.open(folder + "/memory.csv", "family,edge,planner,rss_growth_bytes,static_bytes");
}

void Output::violation(const std::string& what, const std::string& detail) {
  ++violations_;
  std::fprintf(stderr, "%s%s: %s\n", progress ? "\n" : "", what.c_str(), detail.c_str());
}

void Output::emit(const Row& r) {
  runs_.row(r.family, r.world, r.edge, r.planner, r.budget_ms, r.returned ? 1 : 0, r.valid ? 1 : 0, r.length, r.theta,
            r.astar, r.optimum, r.evals, r.time_ms, r.mem_bytes, r.mem_kind, r.iterations, r.stop, r.cpu_ms);
  const std::string on = r.planner + " on " + r.world;
  if (r.returned && !r.valid) violation("INVALID PATH", on);
  if (!expect_path && r.returned) violation("PATH RETURNED FOR A SEALED GOAL", on);
  const bool reference = r.planner == "astar" || r.planner == "thetastar";
  if (reference && expect_path && !r.valid) violation("GRID REFERENCE FOUND NO PATH", on);
  if (r.planner == "astar" && r.optimum > 0.0 && r.valid && std::fabs(r.length - r.optimum) > 1e-6 * r.optimum)
    violation("A* DIFFERS FROM THE LISTED OPTIMUM", on);
}

void ProgressBar::begin(std::size_t total, bool on) {
  total_ = total;
  done_ = 0;
  on_ = on;
  t0_ = Clock::now();
}

void ProgressBar::tick(const std::string& label) {
  ++done_;
  if (!on_) return;
  const int width = 30;
  const int fill = total_ == 0 ? width : static_cast<int>(width * done_ / total_);
  const double el = std::chrono::duration<double>(Clock::now() - t0_).count();
  std::fprintf(stderr, "\r[%-*s] %zu/%zu %5.0fs %-28s", width, std::string(static_cast<std::size_t>(fill), '#').c_str(),
               done_, total_, el, label.c_str());
  if (done_ == total_) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

}  // namespace mpso_bench
