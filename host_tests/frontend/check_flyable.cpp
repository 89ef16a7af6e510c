// check_flyable SCENARIO.json RESULT.json --limits CLIMB,DESCENT,TURN [--block K] [--no-length]
//
// Judges one mpso-plan --json answer under flight limits against the
// exhaustive lattice search of support/flyable_reference.hpp (written apart
// from the core: its own world, its own exact segment test, double angles):
//  - the reference finds a flyable lattice path: the planner must answer
//    "ok", with a path no longer than the reference's (unless --no-length);
//  - the reference proves that none exists: the planner must not answer "ok"
//    (its path would be checked by validate_result anyway) and may answer
//    "not_flyable" (its proof agrees).
// "not_flyable" where the reference finds a path is a false proof: the worst
// failure. Prints one line with both answers and both times. Exit 0 when
// the answer agrees, 1 otherwise, 2 on bad input.
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/flyable_reference.hpp"

namespace {

using nlohmann::json;

[[noreturn]] void bad(const std::string& why) {
  std::fprintf(stderr, "check_flyable: %s\n", why.c_str());
  std::exit(2);
}

json read(const char* path) {
  std::ifstream in(path);
  if (!in) bad(std::string("cannot read ") + path);
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return json::parse(ss.str());
  } catch (const json::exception& e) {
    bad(std::string(path) + ": " + e.what());
  }
}

std::array<int, 3> triple(const json& j) { return {j.at(0).get<int>(), j.at(1).get<int>(), j.at(2).get<int>()}; }

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) bad("usage: check_flyable SCENARIO.json RESULT.json --limits C,D,T [--block K] [--no-length]");
  mpso_ref::RefLimits lim;
  int block = 2;
  bool check_length = true;
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--limits" && i + 1 < argc) {
      if (std::sscanf(argv[++i], "%lf,%lf,%lf", &lim.max_climb_deg, &lim.max_descent_deg, &lim.max_turn_deg) != 3)
        bad("--limits takes CLIMB,DESCENT,TURN");
    } else if (a == "--block" && i + 1 < argc) {
      block = std::atoi(argv[++i]);
    } else if (a == "--no-length") {
      check_length = false;
    } else {
      bad("unknown argument " + a);
    }
  }
  const json s = read(argv[1]);
  const json r = read(argv[2]);
  const std::array<int, 3> g = triple(s.at("grid"));
  std::vector<std::uint8_t> occ(static_cast<std::size_t>(g[0]) * static_cast<std::size_t>(g[1]) *
                                static_cast<std::size_t>(g[2]));
  const auto mark = [&](int x, int y, int z) {
    if (x < 0 || y < 0 || z < 0 || x >= g[0] || y >= g[1] || z >= g[2]) return;
    occ[static_cast<std::size_t>(x) +
        static_cast<std::size_t>(g[0]) * (static_cast<std::size_t>(y) + static_cast<std::size_t>(g[1]) * static_cast<std::size_t>(z))] = 1;
  };
  if (s.contains("obstacles"))
    for (const json& b : s["obstacles"]) {
      const auto lo = triple(b.at("min"));
      const auto hi = triple(b.at("max"));
      for (int z = lo[2]; z <= hi[2]; ++z)
        for (int y = lo[1]; y <= hi[1]; ++y)
          for (int x = lo[0]; x <= hi[0]; ++x) mark(x, y, z);
    }
  if (s.contains("cells"))
    for (const json& c : s["cells"]) {
      const auto p = triple(c);
      mark(p[0], p[1], p[2]);
    }
  const auto t0 = std::chrono::steady_clock::now();
  const mpso_ref::RefResult ref =
      mpso_ref::flyable_reference(occ, g[0], g[1], g[2], triple(s.at("start")), triple(s.at("goal")), lim, block);
  const double ref_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string status = r.at("status").get<std::string>();
  const double length = r.contains("length") && r["length"].is_number() ? r["length"].get<double>() : 0.0;
  double plan_ms = 0.0;
  if (r.contains("timings") && r["timings"].contains("plan_ms")) plan_ms = r["timings"]["plan_ms"].get<double>();
  std::printf("reference: %s %.4f (%zu states, %.3f s); planner: %s %.4f (%.1f ms, %.3fx the reference's time)\n",
              ref.found ? "found" : "none", ref.length, ref.expanded, ref_s, status.c_str(), length, plan_ms,
              ref_s > 0.0 ? plan_ms / 1000.0 / ref_s : 0.0);
  if (ref.found && status != "ok") {
    std::printf("FAIL: a flyable lattice path exists, the planner answered %s\n", status.c_str());
    return 1;
  }
  if (!ref.found && status == "ok") {
    std::printf("FAIL: the reference proves no flyable lattice path, the planner answered ok\n");
    return 1;
  }
  if (ref.found && check_length && length > ref.length + 1e-3) {
    std::printf("FAIL: the planner's path (%.4f) is longer than the lattice path (%.4f)\n", length, ref.length);
    return 1;
  }
  return 0;
}
