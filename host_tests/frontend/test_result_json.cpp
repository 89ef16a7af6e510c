// The result writer (schema mpso-result/1, result.hpp): the documented key
// order, floats in their shortest text, lattice values exact.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <nlohmann/json.hpp>

#include "mpso/xorshift.hpp"
#include "mpso_host/result.hpp"
#include "support/sample_result.hpp"

namespace {

// Significant digits of a decimal ("0.00125" and "125000" have 3).
int significant_digits(const std::string& s) {
  std::string digits;
  for (const char c : s) {
    if (c == 'e' || c == 'E') break;
    if (c >= '0' && c <= '9') digits += c;
  }
  const std::size_t first = digits.find_first_not_of('0');
  if (first == std::string::npos) return 1;
  return static_cast<int>(digits.find_last_not_of('0') - first + 1);
}

// n / 256 as its exact decimal, by integer arithmetic only: the fraction
// k / 256 is k * 390625 / 10^8.
std::string exact_lattice_text(long long n) {
  const bool negative = n < 0;
  const long long m = negative ? -n : n;
  std::string s = std::to_string(m / 256);
  const long long frac = (m % 256) * 390625;
  if (frac != 0) {
    std::string f = std::to_string(frac);
    f = std::string(8 - f.size(), '0') + f;
    f.erase(f.find_last_not_of('0') + 1);
    s += "." + f;
  }
  return (negative && m != 0 ? "-" : "") + s;
}

}  // namespace

TEST_CASE("format_float: the shortest decimal that reads back to the same float") {
  mpso::Xorshift32 rng(7U);
  for (int i = 0; i < 20000; ++i) {
    std::uint32_t bits = rng.next_u32();
    float v = 0.0F;
    std::memcpy(&v, &bits, sizeof v);
    if (!(v == v) || v - v != 0.0F) continue;  // NaN and infinities are never printed
    const std::string s = mpso_host::format_float(v);
    const float back = std::strtof(s.c_str(), nullptr);
    REQUIRE(back == v);
    if (v != 0.0F) REQUIRE(std::memcmp(&back, &v, sizeof v) == 0);
    const int digits = significant_digits(s);
    INFO("printed as " << s);
    REQUIRE(digits <= 9);
    // Nothing shorter reads back: one digit fewer, correctly rounded, is another float.
    if (digits > 1) {
      char shorter[400];  // any %g of a double
      (void)std::snprintf(shorter, sizeof shorter, "%.*g", digits - 1, static_cast<double>(v));
      CHECK(std::strtof(shorter, nullptr) != v);
    }
  }
  CHECK(mpso_host::format_float(2.0F) == "2");
  CHECK(mpso_host::format_float(37.25F) == "37.25");
  CHECK(mpso_host::format_float(0.1F) == "0.1");
  CHECK(mpso_host::format_float(100.0F) == "100");
  CHECK(mpso_host::format_float(38.2245522F) == "38.224552");
}

TEST_CASE("format_double: shortest round trip in nlohmann's notation, never longer than nlohmann's") {
  mpso::Xorshift32 rng(11U);
  int shorter_than_nlohmann = 0;
  for (int i = 0; i < 40000; ++i) {
    const std::uint64_t bits = (static_cast<std::uint64_t>(rng.next_u32()) << 32) | rng.next_u32();
    double v = 0.0;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) continue;
    if (i % 2 == 0) {  // half of them at magnitudes from 2^-20 to 2^60, where fixed notation is used
      int exponent = 0;
      v = std::ldexp(std::frexp(v, &exponent), i % 80 - 20);
    }
    const std::string mine = mpso_host::format_double(v);
    const std::string theirs = nlohmann::json(v).dump();
    REQUIRE(std::strtod(mine.c_str(), nullptr) == v);
    REQUIRE(significant_digits(mine) <= significant_digits(theirs));
    if (significant_digits(mine) == significant_digits(theirs)) {
      // The same notation; the last digit may differ where two decimals of
      // that length read back (printf takes the nearest, Grisu2 either).
      REQUIRE(mine.size() == theirs.size());
      REQUIRE(mine.find('.') == theirs.find('.'));
      const std::size_t e = mine.find('e');
      REQUIRE((e == std::string::npos ? std::string() : mine.substr(e)) ==
              (e == std::string::npos ? std::string() : theirs.substr(e)));
    } else {
      ++shorter_than_nlohmann;
    }
  }
  MESSAGE(shorter_than_nlohmann << " of 40000 doubles printed shorter than nlohmann's Grisu2");
  CHECK(mpso_host::format_double(4.0) == "4.0");
  CHECK(mpso_host::format_double(-0.0) == "-0.0");
  CHECK(mpso_host::format_double(0.25) == "0.25");
  CHECK(mpso_host::format_double(1e-5) == "1e-05");
  CHECK(mpso_host::format_double(47.39777797535712) == "47.39777797535712");
  CHECK(mpso_host::format_double(1.5072352e22) == "1.5072352e+22");  // nlohmann: 1.5072352000000001e+22
}

TEST_CASE("format_lattice: every 1/256 lattice value of a grid up to 8192 cells is printed exactly") {
  // %.9g would print 11.8164062: the same float, not the same number.
  CHECK(mpso_host::format_lattice(11.81640625F) == "11.81640625");
  CHECK(mpso_host::format_lattice(4.65234375F) == "4.65234375");
  CHECK(mpso_host::format_lattice(2.0F) == "2");
  CHECK(mpso_host::format_lattice(8191.99609375F) == "8191.99609375");
  for (long long n = -2 * 256; n <= 8192LL * 256; ++n) {
    const float v = static_cast<float>(n) / 256.0F;  // exact: n < 2^24
    const std::string s = mpso_host::format_lattice(v);
    if (s != exact_lattice_text(n)) {
      FAIL_CHECK("lattice value " << n << "/256 printed as " << s << ", exactly " << exact_lattice_text(n));
      break;
    }
    REQUIRE(std::strtof(s.c_str(), nullptr) == v);
  }
}

namespace {

mpso_host::PlanResult sample_result() {
  mpso_host::PlanResult r = mpso_test::three_point_result({4.5F, 3.0F, 11.81640625F});
  r.stop_reason = "converged";
  r.preset = "tuned";
  r.particles = 10;
  r.waypoint_count = 1;
  r.grid[0] = r.grid[1] = r.grid[2] = 25;
  r.limits_deg[0] = 40.0F;
  r.limits_deg[2] = 75.5F;
  r.plan_ms = 1.23456;
  r.reach_ms = 0.0;
  return r;
}

}  // namespace

TEST_CASE("result JSON has the documented shape and key order") {
  mpso_host::PlanResult r = sample_result();
  const std::string tail =
      "\"iterations\": 120, \"evaluations\": 1210, \"seed\": 1, \"stop_reason\": \"converged\", \"preset\": \"tuned\", "
      "\"particles\": 10, \"waypoint_count\": 1, \"grid\": [25, 25, 25], "
      "\"limits\": {\"max_climb_deg\": 40, \"max_descent_deg\": null, \"max_turn_deg\": 75.5, \"min_turn_radius\": null}, "
      "\"tightest_turn_radius\": null, "
      "\"timings\": {\"plan_ms\": 1.235, \"reach_ms\": 0.0}}\n";
  CHECK(mpso_host::result_to_json(r) ==
        "{\"schema\": \"mpso-result/1\", \"status\": \"ok\", \"length\": 37.25, "
        "\"waypoints\": [[2, 2, 2], [4.5, 3, 11.81640625], [23, 23, 23]], " +
            tail);
  r.status = "no_path";
  CHECK(mpso_host::result_to_json(r) ==
        "{\"schema\": \"mpso-result/1\", \"status\": \"no_path\", \"length\": null, \"waypoints\": [], " + tail);
  // It is JSON, and nlohmann reads back the exact values.
  r.status = "ok";
  const nlohmann::json j = nlohmann::json::parse(mpso_host::result_to_json(r));
  CHECK(j["waypoints"][1][2].get<double>() == 11.81640625);
  CHECK(j["length"].get<float>() == 37.25F);
  CHECK(j["schema"] == mpso_host::kResultSchema);
}

TEST_CASE("result JSON: text that is not plain ASCII stays one valid line") {
  mpso_host::PlanResult r = sample_result();
  r.preset = "a\nb\xff";
  const std::string text = mpso_host::result_to_json(r);
  CHECK(text.find('\n') == text.size() - 1);
  CHECK(nlohmann::json::accept(text));
}
