// mpso-bench: runs every planner on every scenario family and writes raw CSV
// (runs.csv, anytime.csv, memory.csv, scaling.csv) into --out; bench/report.py
// turns them into report.md and SVG plots. bench/run.sh does both.
//
// Every returned path is verified here, independently of the planner that
// produced it: it must start at S, end at D, lie on the 1/256 lattice and
// every segment must pass mpso::segment_free on the core's own grid
// (path_check.hpp).
//
// command_line.cpp: the options; families.cpp: the worlds; runners.cpp: the
// planners on a world; bench_output.cpp: the CSV files and the violations.
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "bench_output.hpp"
#include "cli_support.hpp"
#include "command_line.hpp"
#include "families.hpp"
#include "mpso_host/capacities.hpp"
#include "runners.hpp"
#include "mpso_host/visible_text.hpp"
#if MPSO_BENCH_HAVE_OMPL
#include "ompl_runner.hpp"
#endif

namespace mb = mpso_bench;

int bench_main(int argc, char** argv) {
  mb::Config cfg;
  const int parsed = mb::parse_command_line(argc, argv, cfg);
  if (parsed >= 0) return parsed;
#if MPSO_BENCH_HAVE_OMPL
  mb::ompl_seed(12345U);
#else
  cfg.ompl = false;
#endif
  mb::Output out;
  out.progress = cfg.progress;
  std::error_code ec;
  std::filesystem::create_directories(cfg.out, ec);
  if (ec) {
    mpso_host::cli::print_error("mpso-bench", "cannot make the output folder " + cfg.out + ": " + ec.message());
    return 2;
  }
  if (!out.open(cfg.out)) {
    mpso_host::cli::print_error("mpso-bench", "cannot write the CSV files in " + cfg.out);
    return 2;
  }

  // The work list, so the progress bar knows its length.
  const std::vector<mb::Job> jobs = mb::generated_jobs(cfg);
  mb::MovingAiSample a1;
  const std::string a1_error = mb::sample_movingai(cfg, a1);
  if (!a1_error.empty()) std::fprintf(stderr, "Moving AI family skipped: %s\n", mpso_host::visible(a1_error).c_str());

  mb::ProgressBar bar;
  bar.begin(jobs.size() + a1.picked.size(), cfg.progress);
  for (const mb::Job& j : jobs) {
    if (!mb::run_any(j.w, cfg, j.seed, j.plan, out))
      out.violation("WORLD DOES NOT FIT THE BENCH'S GRIDS", j.w.scenario.name);
    bar.tick(j.w.scenario.name);
  }
  if (!a1.picked.empty() && !mb::run_movingai(a1.map, a1.rows, a1.picked, cfg, out, bar)) {
    std::fprintf(stderr, "the Moving AI map does not fit the tools' grids (%s)\n", mpso_host::capacity_list().c_str());
    return 1;
  }
  if (!out.ok()) {
    mpso_host::cli::print_error("mpso-bench", "cannot write the CSV files in " + cfg.out + " (are they complete?)");
    return mpso_host::cli::kExitOutputFailed;
  }
  std::fprintf(stderr, "wrote %s/{runs,anytime,memory}.csv; %d violations\n", cfg.out.c_str(), out.violations());
  return out.violations() == 0 ? 0 : 1;
}

int main(int argc, char** argv) { return mpso_host::cli::guarded_main("mpso-bench", bench_main, argc, argv); }
