// A picture of one planning run as a self-contained SVG: a 3D view of the
// obstacles with the path (oblique projection, exposed voxel faces in exact
// painter's order), a top view, and the convergence of gbest over iterations.
// Worlds too large for faces get a height map instead of the 3D view.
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
};

std::string render_svg(const Scenario& scenario, const PlanResult& result, const SvgCaption& caption);

}  // namespace mpso_host
