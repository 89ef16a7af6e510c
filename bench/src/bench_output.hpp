// mpso-bench's raw output: a Row per run in runs.csv, the anytime and memory
// tables, the count of violations (a returned path that fails the independent
// check, a sealed goal with a path, ...) and the progress line on stderr.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "mpso_bench/world.hpp"

namespace mpso_bench {

// The grid references' lengths on one world (0: no path).
struct Refs {
  double theta = 0.0, astar = 0.0;
};

struct Row {
  std::string family, world, planner;
  int edge = 0;
  double budget_ms = 0.0;  // 0 = runs to its own end
  bool returned = false;   // the planner said it has a path
  bool valid = false;      // ... and the path passed the independent check
  double length = 0.0, theta = 0.0, astar = 0.0, optimum = 0.0;
  std::uint64_t evals = 0;
  double time_ms = 0.0;
  double cpu_ms = 0.0;
  std::size_t mem_bytes = 0;
  std::string mem_kind;
  int iterations = 0;
  std::string stop;
};

// A row of `planner` on world `w` of edge `edge`, with the world's references
// filled in: what every run's row starts from.
Row row_for(const World& w, int edge, const std::string& planner, const Refs& refs);

class Csv {
 public:
  bool open(const std::string& path, const std::string& header) {
    f_.open(path);
    f_ << header << "\n";
    return static_cast<bool>(f_);
  }
  template <class... T>
  void row(const T&... v) {
    bool first = true;
    ((f_ << (first ? "" : ",") << v, first = false), ...);
    f_ << "\n";
    f_.flush();
  }
  // False once a write failed (a full disk): the run goes on, its exit status says so.
  bool ok() const { return static_cast<bool>(f_); }

 private:
  std::ofstream f_;
};

class Output {
 public:
  // runs.csv, anytime.csv and memory.csv in `folder`, with their headers.
  bool open(const std::string& folder);
  bool ok() const { return runs_.ok() && anytime.ok() && memory.ok(); }

  // A row of runs.csv, checked against what the world expects.
  void emit(const Row& r);
  // One line on stderr ("WHAT: DETAIL"), counted.
  void violation(const std::string& what, const std::string& detail);
  int violations() const { return violations_; }

  Csv anytime, memory;
  bool progress = false;     // a \r progress line is on stderr
  bool expect_path = true;   // of the world being run

 private:
  Csv runs_;
  int violations_ = 0;
};

class ProgressBar {
 public:
  void begin(std::size_t total, bool on);
  void tick(const std::string& label);

 private:
  using Clock = std::chrono::steady_clock;
  std::size_t total_ = 0, done_ = 0;
  bool on_ = true;
  Clock::time_point t0_;
};

}  // namespace mpso_bench
