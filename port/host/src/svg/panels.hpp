// The panels the page lays out (document.cpp), one file each: each returns
// its SVG, a <g> with the panel's id, drawn into `area`.
#pragma once

#include <string>

#include "elements.hpp"
#include "mpso_host/result.hpp"
#include "mpso_host/scenario.hpp"
#include "mpso_host/svg.hpp"
#include "window.hpp"

namespace mpso_host::svg {

// view_3d.cpp: the obstacles' exposed faces and the path; the legend of its marks.
std::string view_3d(const Scenario& s, const Voxels& v, const PlanResult& r, const Rect& area);
std::string legend_3d(double x, double y);

// flat_views.cpp
std::string top_view(const Scenario& s, const Window& w, const PlanResult& r, const Rect& area,
                     const std::string& caption);
std::string side_view(const Scenario& s, const Window& w, const PlanResult& r, const Rect& area);
std::string overview(const Scenario& s, const Window& w, const PlanResult& r, const Rect& area);

// profile.cpp
std::string profile_panel(const Scenario& s, const PlanResult& r, const SvgCaption& cap, const Window& w,
                          const Rect& area);

// convergence.cpp
std::string convergence(const PlanResult& r, const SvgCaption& cap, const Rect& area);

}  // namespace mpso_host::svg
