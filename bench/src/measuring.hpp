// How mpso-bench measures: wall and thread CPU time, medians of repeats, and
// the peak resident growth of a run in a child process.
#pragma once

#include <chrono>
#include <functional>
#include <vector>

namespace mpso_bench {

using Clock = std::chrono::steady_clock;

// Long runs are timed once: their noise is small.
constexpr double kLongRunMs = 200.0;

// CPU time of this thread: robust against the other jobs sharing the machine.
double cpu_ms();

double ms_since(Clock::time_point t0);

double median(std::vector<double> v);

// Runs f in a forked child and returns the growth of its peak resident set
// (VmHWM after f minus VmRSS before it, peak reset through clear_refs) in bytes.
long child_peak_growth(const std::function<void()>& f);

}  // namespace mpso_bench
