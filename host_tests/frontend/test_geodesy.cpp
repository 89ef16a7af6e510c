// Cells, ENU metres and geodetic positions (issue 10). Known values come from
// GeographicLib's Geodesic (an independent solution of the geodesic problem),
// not from the LocalCartesian code under test.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <GeographicLib/Geodesic.hpp>
#include <nlohmann/json.hpp>

#include "mpso/xorshift.hpp"
#include "mpso_host/geodesy.hpp"
#include "mpso_host/result.hpp"
#include "support/sample_result.hpp"
#include "support/zurich_frame.hpp"

namespace {

using mpso_host::Frame;
using mpso_host::Vec3;
using mpso_test::dist3;
using mpso_test::zurich_frame;

// Ground distance between two geodetic points, metres.
double ground_distance(const Vec3& a, const Vec3& b) {
  double s12 = 0.0;
  GeographicLib::Geodesic::WGS84().Inverse(a[0], a[1], b[0], b[1], s12);
  return s12;
}

}  // namespace

TEST_CASE("geodesy: the centre of cell (0,0,0) is the geodetic origin") {
  const Frame f = zurich_frame();
  Vec3 enu{};
  REQUIRE(mpso_host::cells_to_enu(f, Vec3{0.0, 0.0, 0.0}, enu).empty());
  CHECK(enu == Vec3{0.0, 0.0, 0.0});
  Vec3 lla{};
  REQUIRE(mpso_host::enu_to_geodetic(f, enu, lla).empty());
  CHECK(lla[0] == doctest::Approx(47.397742).epsilon(1e-15));
  CHECK(lla[1] == doctest::Approx(8.545594).epsilon(1e-15));
  CHECK(std::fabs(lla[2] - 488.0) < 1e-9);
}

TEST_CASE("geodesy: cells are scaled by cell_size and shifted by map_offset_m") {
  Frame f;
  f.cell_size = 0.5;
  f.map_offset_m[0] = 10.0;
  f.map_offset_m[1] = -4.0;
  f.map_offset_m[2] = 0.25;
  Vec3 enu{};
  REQUIRE(mpso_host::cells_to_enu(f, Vec3{3.5, 2.0, -1.0}, enu).empty());
  CHECK(enu == Vec3{11.75, -3.0, -0.25});
  Vec3 back{};
  REQUIRE(mpso_host::enu_to_cells(f, enu, back).empty());
  CHECK(back == Vec3{3.5, 2.0, -1.0});
}

TEST_CASE("geodesy: 100 m east, north and up at 47.4 N agree with the geodesic solution") {
  // On the ellipsoid (altitude 0): at 488 m the same 100 m span 0.0076 m less
  // on the ground, (R / (R + h)).
  Frame f = zurich_frame();
  f.origin_lat_deg = 47.4;
  f.origin_lon_deg = 8.5;
  f.origin_alt_m = 0.0;
  const Vec3 origin{47.4, 8.5, 0.0};
  const GeographicLib::Geodesic& g = GeographicLib::Geodesic::WGS84();

  // A tangent-plane point 100 m away lies on the geodesic that starts in that
  // direction to within a few micrometres, and d^2 / 2R = 0.8 mm above the
  // ellipsoid.
  Vec3 east{};
  REQUIRE(mpso_host::enu_to_geodetic(f, Vec3{100.0, 0.0, 0.0}, east).empty());
  double lat2 = 0.0;
  double lon2 = 0.0;
  g.Direct(47.4, 8.5, 90.0, 100.0, lat2, lon2);
  CHECK(ground_distance(east, Vec3{lat2, lon2, 0.0}) < 1e-4);
  CHECK(ground_distance(east, origin) == doctest::Approx(100.0).epsilon(1e-8));
  // N = 6389736 m, the radius of curvature of the prime vertical at 47.4 N.
  CHECK(east[2] == doctest::Approx(100.0 * 100.0 / (2.0 * 6389736.0)).epsilon(0.01));
  // Small-offset reference: dlon = 100 / (N cos 47.4) rad.
  CHECK(east[1] - 8.5 == doctest::Approx(0.00132474).epsilon(1e-4));

  Vec3 north{};
  REQUIRE(mpso_host::enu_to_geodetic(f, Vec3{0.0, 100.0, 0.0}, north).empty());
  g.Direct(47.4, 8.5, 0.0, 100.0, lat2, lon2);
  CHECK(ground_distance(north, Vec3{lat2, lon2, 0.0}) < 1e-4);
  CHECK(north[1] == doctest::Approx(8.5).epsilon(1e-14));
  CHECK(north[0] - 47.4 == doctest::Approx(0.00089945).epsilon(1e-4));  // dlat = 100 / M, M = 6370067 m

  Vec3 up{};
  REQUIRE(mpso_host::enu_to_geodetic(f, Vec3{0.0, 0.0, 100.0}, up).empty());
  CHECK(up[0] == doctest::Approx(47.4).epsilon(1e-14));
  CHECK(up[1] == doctest::Approx(8.5).epsilon(1e-14));
  CHECK(std::fabs(up[2] - 100.0) < 1e-8);
}

TEST_CASE("geodesy: geodetic -> ENU inverts ENU -> geodetic to well under a millimetre") {
  const Frame f = zurich_frame();
  mpso::Xorshift32 rng(11U);
  auto uniform = [&rng](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng.next_u32()) / 4294967295.0;
  };
  std::vector<Vec3> enu;
  for (int i = 0; i < 2000; ++i) enu.push_back({uniform(-5000, 5000), uniform(-5000, 5000), uniform(-100, 500)});
  std::vector<Vec3> lla;
  REQUIRE(mpso_host::enu_to_geodetic(f, enu, lla).empty());
  std::vector<Vec3> back;
  REQUIRE(mpso_host::geodetic_to_enu(f, lla, back).empty());
  REQUIRE(back.size() == enu.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < enu.size(); ++i) worst = std::max(worst, dist3(enu[i], back[i]));
  CHECK(worst < 1e-6);

  // And from cells through every step back to cells.
  const Vec3 cell{12.25, 7.5, 3.0};
  Vec3 m{};
  Vec3 g{};
  Vec3 m2{};
  Vec3 c2{};
  REQUIRE(mpso_host::cells_to_enu(f, cell, m).empty());
  REQUIRE(mpso_host::enu_to_geodetic(f, m, g).empty());
  REQUIRE(mpso_host::geodetic_to_enu(f, g, m2).empty());
  REQUIRE(mpso_host::enu_to_cells(f, m2, c2).empty());
  CHECK(dist3(cell, c2) * f.cell_size < 1e-6);
}

TEST_CASE("geodesy: a flat grid rises with Earth's curvature away from the origin") {
  const Frame f = zurich_frame();
  Vec3 far{};
  REQUIRE(mpso_host::enu_to_geodetic(f, Vec3{1000.0, 0.0, 0.0}, far).empty());
  CHECK(far[2] - 488.0 == doctest::Approx(0.07825).epsilon(0.01));  // d^2 / 2N
}

TEST_CASE("geodesy: bad frames and bad points are errors, outputs untouched") {
  const Vec3 p{1.0, 2.0, 3.0};
  Vec3 out{7.0, 7.0, 7.0};
  const Vec3 untouched{7.0, 7.0, 7.0};

  Frame none;
  CHECK(mpso_host::validate_frame(none).empty());  // no frame is valid, it just has no metres
  CHECK(mpso_host::cells_to_enu(none, p, out).find("no frame") != std::string::npos);
  CHECK(out == untouched);

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double size : {-1.0, nan, inf}) {
    Frame f = zurich_frame();
    f.cell_size = size;
    CHECK(mpso_host::validate_frame(f).find("cell_size") != std::string::npos);
    CHECK_FALSE(mpso_host::cells_to_enu(f, p, out).empty());
    CHECK_FALSE(mpso_host::enu_to_geodetic(f, p, out).empty());
    CHECK(out == untouched);
  }
  for (double lat : {90.5, -91.0, nan}) {
    Frame f = zurich_frame();
    f.origin_lat_deg = lat;
    CHECK(mpso_host::validate_frame(f).find("latitude") != std::string::npos);
    CHECK_FALSE(mpso_host::enu_to_geodetic(f, p, out).empty());
    CHECK_FALSE(mpso_host::geodetic_to_enu(f, Vec3{47.0, 8.0, 400.0}, out).empty());
  }
  for (double lon : {180.5, -200.0, inf}) {
    Frame f = zurich_frame();
    f.origin_lon_deg = lon;
    CHECK(mpso_host::validate_frame(f).find("longitude") != std::string::npos);
  }
  {
    Frame f = zurich_frame();
    f.origin_alt_m = nan;
    CHECK(mpso_host::validate_frame(f).find("altitude") != std::string::npos);
  }
  {
    Frame f = zurich_frame();
    f.map_offset_m[1] = inf;
    CHECK(mpso_host::validate_frame(f).find("map_offset_m") != std::string::npos);
  }
  {
    Frame f = zurich_frame();
    f.cell_size = 0.0;  // geodetic origin but no metres
    CHECK_FALSE(mpso_host::validate_frame(f).empty());
  }
  {
    Frame metres_only;
    metres_only.cell_size = 1.0;
    CHECK(mpso_host::enu_to_geodetic(metres_only, p, out).find("geodetic_origin") != std::string::npos);
  }
  // The poles and the antimeridian are valid origins.
  for (const Vec3& o : {Vec3{90.0, 0.0, 0.0}, Vec3{-90.0, 180.0, 10.0}, Vec3{0.0, -180.0, 0.0}}) {
    Frame f = zurich_frame();
    f.origin_lat_deg = o[0];
    f.origin_lon_deg = o[1];
    f.origin_alt_m = o[2];
    CHECK(mpso_host::validate_frame(f).empty());
    Vec3 g{};
    Vec3 back{};
    REQUIRE(mpso_host::enu_to_geodetic(f, Vec3{30.0, -40.0, 5.0}, g).empty());
    REQUIRE(mpso_host::geodetic_to_enu(f, g, back).empty());
    CHECK(dist3(back, Vec3{30.0, -40.0, 5.0}) < 1e-6);
  }
  // Bad points.
  const Frame f = zurich_frame();
  CHECK_FALSE(mpso_host::cells_to_enu(f, Vec3{nan, 0.0, 0.0}, out).empty());
  CHECK_FALSE(mpso_host::enu_to_geodetic(f, Vec3{0.0, inf, 0.0}, out).empty());
  CHECK(mpso_host::geodetic_to_enu(f, Vec3{95.0, 8.0, 0.0}, out).find("latitude") != std::string::npos);
  CHECK(mpso_host::geodetic_to_enu(f, Vec3{47.0, 190.0, 0.0}, out).find("longitude") != std::string::npos);
  CHECK(out == untouched);
}

TEST_CASE("apply_frame fills metres and geodetic points as the frame allows") {
  mpso_host::PlanResult r;
  r.status = "ok";
  r.waypoints = {{2.0F, 2.0F, 2.0F}, {4.5F, 3.0F, 2.0F}, {23.0F, 23.0F, 23.0F}};

  Frame none;
  REQUIRE(mpso_host::apply_frame(none, r).empty());
  CHECK_FALSE(r.has_waypoints_m);
  CHECK_FALSE(r.has_waypoints_geodetic);
  CHECK(r.waypoints_m.empty());

  Frame metres;
  metres.cell_size = 2.0;
  REQUIRE(mpso_host::apply_frame(metres, r).empty());
  CHECK(r.has_waypoints_m);
  CHECK_FALSE(r.has_waypoints_geodetic);
  REQUIRE(r.waypoints_m.size() == 3);
  CHECK(r.waypoints_m[1] == Vec3{9.0, 6.0, 4.0});
  CHECK(r.waypoints_geodetic.empty());

  REQUIRE(mpso_host::apply_frame(zurich_frame(), r).empty());
  CHECK(r.has_waypoints_geodetic);
  REQUIRE(r.waypoints_geodetic.size() == 3);
  std::vector<Vec3> back;
  REQUIRE(mpso_host::geodetic_to_enu(zurich_frame(), r.waypoints_geodetic, back).empty());
  for (std::size_t i = 0; i < 3; ++i) CHECK(dist3(back[i], r.waypoints_m[i]) < 1e-6);

  Frame bad = zurich_frame();
  bad.origin_lat_deg = 100.0;
  CHECK_FALSE(mpso_host::apply_frame(bad, r).empty());
  CHECK_FALSE(r.has_waypoints_m);
  CHECK(r.waypoints_m.empty());
  CHECK(r.waypoints_geodetic.empty());
}

TEST_CASE("result JSON: metres and geodetic keys after waypoints, exact doubles") {
  // What follows the points, for a result with the other keys left at their defaults.
  const std::string kTail =
      "\"iterations\": 120, \"evaluations\": 1210, \"seed\": 1, \"stop_reason\": \"none\", \"preset\": \"\", "
      "\"particles\": 0, \"waypoint_count\": 0, \"grid\": [0, 0, 0], "
      "\"limits\": {\"max_climb_deg\": null, \"max_descent_deg\": null, \"max_turn_deg\": null, \"min_turn_radius\": null}, "
      "\"tightest_turn_radius\": null, "
      "\"timings\": {\"plan_ms\": 0.0, \"reach_ms\": 0.0}}\n";
  mpso_host::PlanResult r = mpso_test::three_point_result({4.5F, 3.0F, 2.0F});
  Frame metres;
  metres.cell_size = 2.0;
  REQUIRE(mpso_host::apply_frame(metres, r).empty());
  CHECK(mpso_host::result_to_json(r) ==
        "{\"schema\": \"mpso-result/1\", \"status\": \"ok\", \"length\": 37.25, "
        "\"waypoints\": [[2, 2, 2], [4.5, 3, 2], [23, 23, 23]], "
        "\"waypoints_m\": [[4.0, 4.0, 4.0], [9.0, 6.0, 4.0], [46.0, 46.0, 46.0]], " +
            kTail);

  REQUIRE(mpso_host::apply_frame(zurich_frame(), r).empty());
  const std::string text = mpso_host::result_to_json(r);
  const nlohmann::json j = nlohmann::json::parse(text);
  // nlohmann sorts keys; the order is checked on the text.
  const std::size_t at_wp = text.find("\"waypoints\":");
  const std::size_t at_m = text.find("\"waypoints_m\":");
  const std::size_t at_g = text.find("\"waypoints_geodetic\":");
  const std::size_t at_it = text.find("\"iterations\":");
  CHECK(at_wp < at_m);
  CHECK(at_m < at_g);
  CHECK(at_g < at_it);
  REQUIRE(j["waypoints_geodetic"].size() == 3);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t k = 0; k < 3; ++k) {
      CHECK(j["waypoints_geodetic"][i][k].get<double>() == r.waypoints_geodetic[i][k]);  // bit-exact round trip
      CHECK(j["waypoints_m"][i][k].get<double>() == r.waypoints_m[i][k]);
    }

  // The keys depend on the scenario, not on the outcome.
  r.status = "no_path";
  CHECK(mpso_host::result_to_json(r) ==
        "{\"schema\": \"mpso-result/1\", \"status\": \"no_path\", \"length\": null, \"waypoints\": [], "
        "\"waypoints_m\": [], \"waypoints_geodetic\": [], " +
            kTail);
}
