// The page: the title and the line under it, the style sheet, and where each
// panel goes. Worlds too large for faces get a height map and a side view
// instead of the 3D view; a zoomed picture shares the bottom row between the
// profile and the overview.
#include <cstddef>
#include <string>

#include "camera.hpp"
#include "elements.hpp"
#include "faces.hpp"
#include "mpso_host/svg.hpp"
#include "panels.hpp"
#include "window.hpp"

namespace mpso_host {
namespace {

constexpr double kWidth = 1500.0;
constexpr double kHeight = 1276.0;
// Worlds above this many cells, or with more exposed faces, get a height map.
constexpr std::size_t kMaxVoxelCells = std::size_t{256} * 256U * 256U;
constexpr std::size_t kMaxFaces = 120000U;

constexpr const char* kStyle =
    "<style>\n"
    "text{font-family:'DejaVu Sans',Helvetica,Arial,sans-serif;fill:#1d2733}\n"
    ".title{font-size:24px;font-weight:bold}.sub{font-size:15px;fill:#4a5868}\n"
    ".cap{font-size:15px;font-weight:bold;fill:#34414f}.tick{font-size:11px;fill:#56606b}\n"
    ".axl{font-size:14px;font-style:italic;fill:#34414f}.axs{font-size:12px;font-style:italic;fill:#34414f}\n"
    ".note{font-size:12px;fill:#6a5a48}\n"
    ".mark{font-size:11px;font-weight:bold;fill:#fff}\n"
    ".panel{fill:#fff;stroke:#d5d9de;stroke-width:1}.frame{fill:none;stroke:#7d8894;stroke-width:1}\n"
    ".ground{fill:#f7f5f0}.plot{fill:#fbfbfa;stroke:#7d8894;stroke-width:1}\n"
    ".floor{fill:#f1eee6;stroke:#a29c90;stroke-width:1}.grid{stroke:#d9d4c8;stroke-width:0.8;fill:none}\n"
    ".axis{stroke:#7d8894;stroke-width:1;fill:none}\n"
    ".fz{fill:#dfe6ee;stroke:#dfe6ee;stroke-width:1}.fx{fill:#a9b9cb;stroke:#a9b9cb;stroke-width:1}\n"
    ".fy{fill:#7d92aa;stroke:#7d92aa;stroke-width:1}\n"
    ".drop{stroke:#8c8577;stroke-width:1;stroke-dasharray:1 3;fill:none}\n"
    ".ed{stroke:#33475c;stroke-width:0.9;stroke-linecap:round;fill:none}\n"
    ".path{stroke:#d7301f;stroke-width:3.2;stroke-linecap:round;stroke-linejoin:round;fill:none}\n"
    ".halo{stroke:#fff;stroke-width:6;stroke-linecap:round;stroke-linejoin:round;fill:none;opacity:0.85}\n"
    ".ghost{stroke:#d7301f;stroke-width:1.4;stroke-dasharray:5 4;fill:none;opacity:0.75}\n"
    ".shadow{stroke:#8c8577;stroke-width:2;stroke-dasharray:2 3;fill:none;opacity:0.8}\n"
    ".paththin{stroke:#d7301f;stroke-width:2;stroke-linejoin:round;fill:none}\n"
    ".zoombox{fill:none;stroke:#1d2733;stroke-width:1.6}.zoomcase{fill:none;stroke:#fff;stroke-width:4.5}\n"
    ".zlabel{font-size:12px;font-weight:bold;fill:#1d2733;paint-order:stroke;stroke:#fff;stroke-width:3px;stroke-linejoin:round}\n"
    ".wp{fill:#111;stroke:#fff;stroke-width:1.2}\n"
    ".ghostmark{fill:none;stroke:#555;stroke-width:1;stroke-dasharray:2 2;opacity:0.7}\n"
    ".start{fill:#1a9641;stroke:#fff;stroke-width:2}.goal{fill:#7b3294;stroke:#fff;stroke-width:2}\n"
    ".legend{fill:#fff;stroke:#d5d9de;stroke-width:1;opacity:0.92}\n"
    ".infeasible{fill:#f6dcd7;opacity:0.7}.bound{stroke:#2b83ba;stroke-width:1.2;stroke-dasharray:6 4}\n"
    ".conv{stroke:#d7301f;stroke-width:2.2;fill:none}.convend{fill:#d7301f}\n"
    ".gnd{fill:#c3ccd6;stroke:none}.alt{stroke:#d7301f;stroke-width:2.4;stroke-linejoin:round;fill:none}\n"
    ".step{stroke:#34414f;stroke-width:1.8;fill:none}.stem{stroke:#34414f;stroke-width:1.4}\n"
    ".turn{fill:#34414f;stroke:#fff;stroke-width:1}\n"
    ".limit{stroke:#b35806;stroke-width:1.3;stroke-dasharray:6 4}.overlim{fill:#fbe6d4;opacity:0.8}\n"
    ".warnband{stroke:#f1a340;stroke-width:9;stroke-linecap:round;fill:none;opacity:0.8}\n"
    "path.climbwarn{stroke:#e66101;stroke-width:3.6;fill:none}circle.climbwarn,.turnwarn{fill:#e66101;stroke:#fff;stroke-width:1}\n"
    "</style>\n";

// Only in a picture with replans, so that every other picture stays the same bytes.
constexpr const char* kReplanStyle =
    "<style>\n"
    ".flown{stroke:#333;stroke-width:5;stroke-linecap:round;stroke-linejoin:round;fill:none;opacity:0.55}\n"
    ".replan{stroke:#2166ac;stroke-width:2.6;stroke-linecap:round;stroke-linejoin:round;fill:none}\n"
    ".vehicle{fill:#2166ac;stroke:#fff;stroke-width:1.5}\n"
    "</style>\n";

}  // namespace

std::string render_svg(const Scenario& s, const PlanResult& r, const SvgCaption& cap) {
  using namespace svg;  // the page is drawn with the panels' pieces
  std::string o = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(kWidth) + "\" height=\"" + num(kHeight) +
                  "\" viewBox=\"0 0 " + num(kWidth) + " " + num(kHeight) + "\">\n";
  o += kStyle;
  if (!r.replans.empty()) o += kReplanStyle;
  o += "<rect width=\"100%\" height=\"100%\" fill=\"#f3f4f6\"/>\n";
  std::string headline = s.name + " \u2014 MPSO, preset " + cap.preset + ", seed " + std::to_string(cap.seed);
  headline += r.status == "ok" ? " \u2014 length " + num(static_cast<double>(r.length), 3) : " \u2014 " + r.status;
  o += text(24.0, 38.0, headline, "title");
  std::string sub = "grid " + std::to_string(s.extent[0]) + "\u00d7" + std::to_string(s.extent[1]) + "\u00d7" +
                    std::to_string(s.extent[2]) + ", start (" + std::to_string(s.start.x) + "," +
                    std::to_string(s.start.y) + "," + std::to_string(s.start.z) + ") \u2192 goal (" +
                    std::to_string(s.goal.x) + "," + std::to_string(s.goal.y) + "," + std::to_string(s.goal.z) +
                    "), straight line " + num(static_cast<double>(cap.straight_line), 3) + ", " + std::to_string(r.iterations) +
                    " iterations, " + std::to_string(r.evaluations) + " evaluations";
  if (r.waypoints.size() >= 2) sub += ", " + std::to_string(r.waypoints.size() - 2) + " intermediate waypoints";
  o += text(24.0, 62.0, sub, "sub");

  const Rect main_area{16.0, 80.0, 900.0, 804.0};
  const Rect right_top{932.0, 80.0, 552.0, 470.0};
  const Rect right_bottom{932.0, 562.0, 552.0, 322.0};
  const Rect bottom_left{16.0, 896.0, 900.0, 364.0};
  const Rect bottom_right{932.0, 896.0, 552.0, 364.0};
  const Rect bottom_row{16.0, 896.0, 1468.0, 364.0};

  bool zoomed = false;
  const Window win = path_window(s, r, zoomed);
  bool voxel_view = win.cells() <= kMaxVoxelCells;
  Voxels v;
  if (voxel_view) {
    v = rasterize(s, win);
    // Count exposed faces cheaply first: a city of a million faces is no picture.
    voxel_view = count_faces(v, view_3d_camera(), kMaxFaces) <= kMaxFaces;
  }
  if (voxel_view) {
    o += "<g id=\"view3d\">\n";
    o += panel(main_area, zoomed ? "3D view (oblique projection), zoomed to " + range_text(win)
                                 : std::string("3D view (oblique projection)"));
    o += view_3d(s, v, r, main_area);
    o += legend_3d(main_area.x + main_area.w - 210.0, main_area.y + 44.0);
    o += "</g>\n";
    o += top_view(s, win, r, right_top, std::string(zoomed ? "Top view (x-y), zoomed" : "Top view (x-y)") + ", shaded by obstacle height");
  } else {
    o += top_view(s, win, r, main_area, std::string(zoomed ? "Top view (x-y), zoomed" : "Top view (x-y)") + ": height map of the obstacles, path projected");
    o += side_view(s, win, r, right_top);
  }
  o += convergence(r, cap, right_bottom);
  if (zoomed) {
    o += profile_panel(s, r, cap, win, bottom_left);
    o += overview(s, win, r, bottom_right);
  } else {
    o += profile_panel(s, r, cap, win, bottom_row);
  }
  o += "</svg>\n";
  return o;
}

}  // namespace mpso_host
