#include "command_line.hpp"

#include <cstdio>
#include <string>
#include <vector>

#include <unistd.h>

#include "cli_support.hpp"
#include "mpso_host/capacities.hpp"
#include "mpso_host/worldgen.hpp"

namespace mpso_bench {

int parse_command_line(int argc, char** argv, Config& cfg) {
  namespace cli = mpso_host::cli;
  CLI::App app{
      "mpso-bench: every planner on every scenario family, raw CSV into --out (bench/run.sh also writes "
      "the report)",
      "mpso-bench"};
  app.set_version_flag("--version", cli::version_line("mpso-bench"), "Print the version and exit");
  app.set_help_flag("-h,--help", "Print this help and exit");
  char share[160];
  (void)std::snprintf(share, sizeof share,
                      "OMPL planners run raw and simplified (\"+simplify\": solve() for F of each budget, default "
                      "%.2f, then OMPL's PathSimplifier for the rest of the same budget).\n",
                      kPlanShare);
  app.footer(mpso_host::capacity_help_line() + share +
             "Exit status: 0 done, 1 a violation (a path that fails the independent check, a world that fits no\n"
             "grid) or a CSV file that could not be written, 2 bad options, no output folder or not enough memory.\n");
  std::vector<std::string> families;
  for (const char* f : kFamilies) families.emplace_back(f);
  // Every option shows its default; these take one whole number in [lo, hi],
  // a real in [lo, hi] or a checked list (kept as text, read after parsing).
  const auto integer = [&app](const char* name, int& field, const char* help, const char* type, long long lo,
                              long long hi) {
    return app.add_option(name, field, help)->type_name(type)->transform(cli::Integer(lo, hi))->capture_default_str();
  };
  const auto count = [&integer](const char* name, int& field, const char* help, const char* type, long long hi) {
    return integer(name, field, help, type, 0, hi);
  };
  const auto real = [&app](const char* name, double& field, const char* help, const char* type, double lo, double hi,
                           const char* unit) {
    return app.add_option(name, field, help)
        ->type_name(type)
        ->transform(cli::Real(lo, hi, unit))
        ->capture_default_str();
  };
  const auto checked = [&app](const char* name, std::string& field, const std::string& help, const char* type,
                              const CLI::Validator& check) {
    return app.add_option(name, field, help)->type_name(type)->check(check)->capture_default_str();
  };
  std::string sizes = "25,64,128", scaling_sizes = "25,32,48,64,96,128,192,256", budgets = "1,10,100";
  CLI::Option* quick = app.add_flag("--quick", cfg.quick, "smoke run: a few small worlds per family, seconds");
  checked("--out", cfg.out, "folder for runs.csv, anytime.csv, memory.csv (made if missing)", "DIR", cli::FileName());
  checked("--families", cfg.families, "families to run: " + cli::join(families), "LIST", cli::WordList(families));
  CLI::Option* o_sizes = checked("--sizes", sizes, "edges of the generated worlds", "LIST",
                                 cli::IntegerList(mpso_host::kWorldMinEdge, 256));
  CLI::Option* o_urban = count("--urban", cfg.urban, "urban worlds per size", "N", 100000);
  CLI::Option* o_walls = count("--walls", cfg.walls, "walls-with-windows worlds per size", "N", 100000);
  CLI::Option* o_sealed = count("--sealed", cfg.sealed, "sealed-goal worlds per size", "N", 100000);
  CLI::Option* o_slabs = count("--slabs", cfg.slabs, "floating-slab worlds per size", "N", 100000);
  count("--first", cfg.first, "seed of the first generated world per family and size", "SEED", 1000000000);
  CLI::Option* o_repeats = integer("--repeats", cfg.repeats, "timed repeats per run (median)", "R", 1, 1000);
  count("--walls-max-edge", cfg.walls_max_edge, "largest edge for walls worlds", "E", 1024);
  count("--sealed-max-edge", cfg.sealed_max_edge, "largest edge for sealed worlds", "E", 1024);
  CLI::Option* o_stride =
      count("--movingai-stride", cfg.movingai_stride, "every K-th A1 row, 0 = none", "K", 1000000000);
  count("--movingai-first", cfg.movingai_first, "the first A1 row sampled (then every K-th)", "ROW", 1000000000);
  CLI::Option* o_limit =
      count("--movingai-limit", cfg.movingai_limit, "at most N A1 rows, 0 = all sampled", "N", 1000000000);
  CLI::Option* o_optimal = real("--movingai-max-optimal", cfg.movingai_max_optimal,
                                "only A1 rows up to this optimal length, 0 = all", "L", 0.0, 1e9, "cells");
  checked("--movingai-dir", cfg.movingai_dir, "folder with A1.3dmap and A1.3dmap.3dscen", "DIR", cli::FileName());
  CLI::Option* o_scaling = count("--scaling", cfg.scaling, "urban worlds per scaling edge", "N", 1000);
  CLI::Option* o_scaling_sizes = checked("--scaling-sizes", scaling_sizes, "edges of the scaling study", "LIST",
                                         cli::IntegerList(mpso_host::kWorldMinEdge, 256));
  CLI::Option* o_budgets = checked("--budgets", budgets, "wall-time budgets, ms (OMPL, anytime MPSO)", "LIST",
                                   cli::RealList(0.001, 1e6, "milliseconds"));
  real("--ompl-plan-share", cfg.ompl_plan_share, "share of each budget for OMPL's solve() (+simplify)", "F", 0.0, 1.0,
       "");
  real("--guide-max-cells", cfg.guide_max_cells, "lend the guide scratch only up to this many cells, 0 = always", "C",
       0.0, 1e12, "cells");
  bool no_ompl = false, no_progress = false;
  app.add_flag("--no-ompl", no_ompl, "leave the OMPL peers out")->disable_flag_override();
  app.add_flag("--no-progress", no_progress, "no progress line (there is none when stderr is not a terminal)")
      ->disable_flag_override();
  quick->disable_flag_override();

  const cli::Parsed p = cli::parse(app, argc, argv, "argument");
  if (p.stop && p.exit_code == 0) return std::fputs(p.text.c_str(), stdout) < 0 ? 1 : 0;  // and guarded_main's check
  if (p.stop) {
    (void)std::fprintf(stderr, "mpso-bench: %s\n", p.text.c_str());
    return 2;
  }
  const auto ints = [](const std::string& text) {
    std::vector<int> v;
    for (const long long x : cli::integer_list(text)) v.push_back(static_cast<int>(x));
    return v;
  };
  cfg.sizes = ints(sizes);
  cfg.scaling_sizes = ints(scaling_sizes);
  cfg.budgets_ms = cli::real_list(budgets);
  if (cfg.quick) {
    const auto unless_given = [](CLI::Option* o, auto& field, auto value) {
      if (o->count() == 0) field = value;
    };
    unless_given(o_sizes, cfg.sizes, std::vector<int>{25});
    unless_given(o_urban, cfg.urban, 2);
    unless_given(o_walls, cfg.walls, 2);
    unless_given(o_sealed, cfg.sealed, 2);
    unless_given(o_slabs, cfg.slabs, 2);
    unless_given(o_stride, cfg.movingai_stride, 97);
    unless_given(o_limit, cfg.movingai_limit, 3);
    unless_given(o_optimal, cfg.movingai_max_optimal, 60.0);
    unless_given(o_scaling_sizes, cfg.scaling_sizes, std::vector<int>{25, 32});
    unless_given(o_scaling, cfg.scaling, 1);
    unless_given(o_repeats, cfg.repeats, 1);
    unless_given(o_budgets, cfg.budgets_ms, std::vector<double>{1.0, 5.0});
  }
  cfg.ompl = !no_ompl;
  cfg.progress = !no_progress && isatty(STDERR_FILENO) == 1;
  return -1;
}

}  // namespace mpso_bench
