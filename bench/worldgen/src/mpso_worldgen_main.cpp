// mpso-worldgen urban|walls|sealed EDGE SEED > world.json
#include <cstdio>
#include <cstdlib>
#include <string>

#include "mpso_host/scenario.hpp"
#include "mpso_worldgen/worldgen.hpp"

namespace {

bool parse_number(const char* text, unsigned long long max, unsigned long long& out) {
  const std::string s = text;
  if (s.empty() || s.size() > 19) return false;
  for (const char c : s) {
    if (c < '0' || c > '9') return false;
  }
  out = std::strtoull(s.c_str(), nullptr, 10);
  return out <= max;
}

}  // namespace

int main(int argc, char** argv) {
  const char* usage = "usage: mpso-worldgen urban|walls|sealed EDGE SEED > world.json\n";
  if (argc != 4) {
    (void)std::fputs(usage, stderr);
    return 2;
  }
  const std::string kind = argv[1];
  unsigned long long edge = 0, seed = 0;
  if (!parse_number(argv[2], static_cast<unsigned long long>(mpso_worldgen::kMaxEdge), edge) ||
      edge < static_cast<unsigned long long>(mpso_worldgen::kMinEdge)) {
    (void)std::fprintf(stderr, "mpso-worldgen: EDGE must be an integer in [%d, %d]\n", mpso_worldgen::kMinEdge,
                 mpso_worldgen::kMaxEdge);
    return 2;
  }
  if (!parse_number(argv[3], 4294967295ULL, seed)) {
    (void)std::fputs("mpso-worldgen: SEED must be an integer in [0, 4294967295]\n", stderr);
    return 2;
  }
  const int e = static_cast<int>(edge);
  const auto s = static_cast<std::uint32_t>(seed);
  mpso_host::Scenario world;
  if (kind == "urban") world = mpso_worldgen::generate_urban(e, s);
  else if (kind == "walls") world = mpso_worldgen::generate_walls(e, s);
  else if (kind == "sealed") world = mpso_worldgen::generate_sealed(e, s);
  else {
    (void)std::fprintf(stderr, "mpso-worldgen: unknown kind \"%s\"\n%s", kind.c_str(), usage);
    return 2;
  }
  // A world that did not reach the file must not look like success.
  if (std::fputs(mpso_host::scenario_to_json(world).c_str(), stdout) < 0 || std::fflush(stdout) != 0) return 1;
  return 0;
}
