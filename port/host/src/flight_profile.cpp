#include "mpso_host/flight_profile.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "mpso/flight_limits.hpp"
#include "mpso/vec3.hpp"

namespace mpso_host {
namespace {
constexpr double kDeg = 180.0 / 3.14159265358979323846;
}  // namespace

namespace {
// Corners and runs as FlightLimits::is_corner counts them (exactly collinear
// points are none), the radius that fits each in double.
double tightest_radius(const PlanResult& r) {
  std::vector<mpso::Vec3> dirs;  // the non-zero segments
  for (std::size_t i = 0; i + 1 < r.waypoints.size(); ++i) {
    const mpso::Vec3 d(r.waypoints[i + 1][0] - r.waypoints[i][0], r.waypoints[i + 1][1] - r.waypoints[i][1],
                       r.waypoints[i + 1][2] - r.waypoints[i][2]);
    if (d.x() != 0.0F || d.y() != 0.0F || d.z() != 0.0F) dirs.push_back(d);
  }
  const auto len = [](const mpso::Vec3& v) { return std::sqrt(static_cast<double>(v.squaredNorm())); };
  // Runs: lengths between corners; tangent factors tan(theta / 2) at the corners between runs.
  std::vector<double> runs, tans;
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    if (i == 0 || mpso::FlightLimits::is_corner(dirs[i - 1], dirs[i])) {
      if (i > 0) {
        const mpso::Vec3 u = dirs[i - 1], v = dirs[i];
        const double c = static_cast<double>(u.dot(v)) / (len(u) * len(v));
        const double theta = std::acos(std::max(-1.0, std::min(1.0, c)));
        tans.push_back(std::tan(theta / 2.0));
      }
      runs.push_back(len(dirs[i]));
    } else {
      runs.back() += len(dirs[i]);
    }
  }
  double best = -1.0;
  for (std::size_t k = 0; k < tans.size(); ++k) {
    const double fit = tans[k] > 0.0 ? std::min(runs[k], runs[k + 1]) / 2.0 / tans[k] : -1.0;
    if (fit >= 0.0 && (best < 0.0 || fit < best)) best = fit;
  }
  return best;
}
}  // namespace

double flight_limit_deg(float v, double off_from) {
  const auto d = static_cast<double>(v);
  return d > 0.0 && d < off_from ? d : 0.0;
}

FlightProfile flight_profile(const PlanResult& r, float max_climb_deg, float max_descent_deg, float max_turn_deg) {
  const mpso::FlightLimits limits(max_climb_deg, max_descent_deg, max_turn_deg);
  const auto vec = [&r](std::size_t i) { return mpso::Vec3(r.waypoints[i][0], r.waypoints[i][1], r.waypoints[i][2]); };
  FlightProfile p;
  double d = 0.0;
  for (std::size_t i = 0; i < r.waypoints.size(); ++i) {
    const auto& w = r.waypoints[i];
    if (i > 0) {
      const auto& q = r.waypoints[i - 1];
      const double dx = static_cast<double>(w[0]) - static_cast<double>(q[0]);
      const double dy = static_cast<double>(w[1]) - static_cast<double>(q[1]);
      const double dz = static_cast<double>(w[2]) - static_cast<double>(q[2]);
      const double h = std::hypot(dx, dy);
      d += h;
      p.climb.push_back(std::atan2(dz, h) * kDeg);
      p.seg_over.push_back(limits.segment_excess(vec(i - 1), vec(i)) > 0.0F);
    }
    p.dist.push_back(d);
    p.z.push_back(static_cast<double>(w[2]));
  }
  // A repeated waypoint has no direction: the turn is taken between the
  // segments on either side of it, at the waypoint where the next one starts.
  bool have_prev = false;
  mpso::Vec3 prev = mpso::Vec3::Zero();
  for (std::size_t i = 0; i + 1 < r.waypoints.size(); ++i) {
    const mpso::Vec3 dir = vec(i + 1) - vec(i);
    if (dir.x() == 0.0F && dir.y() == 0.0F && dir.z() == 0.0F) continue;
    if (have_prev) {
      const double uu = static_cast<double>(prev.squaredNorm()), vv = static_cast<double>(dir.squaredNorm());
      const double c = static_cast<double>(prev.dot(dir)) / std::sqrt(uu * vv);
      p.turns.push_back({i, std::acos(std::max(-1.0, std::min(1.0, c))) * kDeg, limits.turn_excess(prev, dir) > 0.0F});
    }
    prev = dir;
    have_prev = true;
  }
  p.tightest_radius = tightest_radius(r);
  return p;
}

double FlightProfile::steepest_climb() const {
  double m = 0.0;
  for (const double c : climb) m = std::max(m, c);
  return m;
}

double FlightProfile::steepest_descent() const {
  double m = 0.0;
  for (const double c : climb) m = std::max(m, -c);
  return m;
}

double FlightProfile::sharpest_turn() const {
  double m = 0.0;
  for (const Turn& t : turns) m = std::max(m, t.deg);
  return m;
}

}  // namespace mpso_host
