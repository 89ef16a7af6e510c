#include "measuring.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

namespace mpso_bench {

double cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

namespace {

long proc_status_kb(const char* key) {
  std::ifstream f("/proc/self/status");
  std::string line;
  const std::size_t n = std::strlen(key);
  while (std::getline(f, line))
    if (line.compare(0, n, key) == 0) return std::atol(line.c_str() + n + 1);
  return -1;
}

}  // namespace

long child_peak_growth(const std::function<void()>& f) {
  int fd[2];
  if (pipe(fd) != 0) return -1;
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    { std::ofstream c("/proc/self/clear_refs"); c << "5"; }
    const long base = proc_status_kb("VmRSS:");
    f();
    const long peak = proc_status_kb("VmHWM:");
    const long growth = (peak - base) * 1024L;
    ssize_t w = write(fd[1], &growth, sizeof growth);
    (void)w;
    _exit(0);
  }
  close(fd[1]);
  long growth = -1;
  if (read(fd[0], &growth, sizeof growth) != static_cast<ssize_t>(sizeof growth)) growth = -1;
  close(fd[0]);
  int st = 0;
  waitpid(pid, &st, 0);
  return growth;
}

}  // namespace mpso_bench
