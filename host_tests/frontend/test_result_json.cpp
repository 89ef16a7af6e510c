// The result writer: key order of issue 2, floats that read back to the bit.
#include <doctest/doctest.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "mpso/xorshift.hpp"
#include "mpso_host/result.hpp"

TEST_CASE("9 significant digits give back every float exactly") {
  mpso::Xorshift32 rng(7U);
  for (int i = 0; i < 20000; ++i) {
    std::uint32_t bits = rng.next_u32();
    float v = 0.0F;
    std::memcpy(&v, &bits, sizeof v);
    if (!(v == v) || v - v != 0.0F) continue;  // NaN and infinities are never printed
    const std::string s = mpso_host::format_float(v);
    const float back = std::strtof(s.c_str(), nullptr);
    REQUIRE(std::memcmp(&back, &v, sizeof v) == 0);
  }
  CHECK(mpso_host::format_float(2.0F) == "2");
  CHECK(mpso_host::format_float(4.65234375F) == "4.65234375");
}

TEST_CASE("result JSON has the documented shape") {
  mpso_host::PlanResult r;
  r.status = "ok";
  r.length = 37.25F;
  r.waypoints = {{2.0F, 2.0F, 2.0F}, {4.5F, 3.0F, 2.0F}, {23.0F, 23.0F, 23.0F}};
  r.iterations = 120;
  r.evaluations = 1210;
  r.seed = 1;
  CHECK(mpso_host::result_to_json(r) ==
        "{\"status\": \"ok\", \"length\": 37.25, \"waypoints\": [[2, 2, 2], [4.5, 3, 2], [23, 23, 23]], "
        "\"iterations\": 120, \"evaluations\": 1210, \"seed\": 1}\n");
  r.status = "no_path";
  CHECK(mpso_host::result_to_json(r) ==
        "{\"status\": \"no_path\", \"length\": null, \"waypoints\": [], \"iterations\": 120, \"evaluations\": 1210, "
        "\"seed\": 1}\n");
}
