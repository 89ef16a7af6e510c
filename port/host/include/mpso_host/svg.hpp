// A picture of one planning run as a self-contained SVG: a 3D view of the
// obstacles with the path (oblique projection, exposed voxel faces in exact
// painter's order), a top view, the convergence of gbest over iterations, and
// the path's profile: altitude, climb angle per segment and turn angle per
// waypoint against distance, with the flight limits when they are set.
// Worlds too large for faces get a height map instead of the 3D view. On a map
// much larger than the path, the 3D and top views show the path's
// neighbourhood only and a small overview shows where that is on the map.
#pragma once

#include <cstdint>
#include <string>

#include "mpso_host/result.hpp"
#include "mpso_host/scenario.hpp"

namespace mpso_host {

struct SvgCaption {
  std::string preset;
  std::uint32_t seed = 0;
  float straight_line = 0.0F;  // |goal - start|, the lower bound drawn in the plot
  // Flight limits drawn in the profile, degrees; 0 = no limit. Climb and
  // descent are atan2(dz, horizontal length) of a segment, turn the angle
  // between consecutive segment directions at a waypoint.
  float max_climb_deg = 0.0F;
  float max_descent_deg = 0.0F;  // a positive number: the steepest descent allowed
  float max_turn_deg = 0.0F;
  float min_turn_radius = 0.0F;  // cells; 0 = none (the profile names it and the path's tightest radius)
};

std::string render_svg(const Scenario& scenario, const PlanResult& result, const SvgCaption& caption);

}  // namespace mpso_host
