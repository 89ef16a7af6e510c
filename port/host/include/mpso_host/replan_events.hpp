// mpso-plan --events: map changes the vehicle learns in flight, each followed
// by a replan (Planner::replan_start). The file is a JSON array of events, or
// an object {"events": [...]}; each event is
//   {"at": F, "add_boxes": [[x0, y0, z0, x1, y1, z1], ...], "remove_boxes": [...]}
// F in [0, 1]: the fraction of the current path's length (the last plan's or
// replan's) where the vehicle is when the change becomes known; the vehicle's
// cell is the cell holding that point. Boxes are inclusive cell ranges inside
// the scenario's extent, min <= max; both lists may be missing or empty.
#pragma once

#include <string>
#include <vector>

#include "mpso/cell.hpp"

namespace mpso_host {

struct ReplanEvent {
  double at = 0.0;
  std::vector<mpso::CellBox> add;
  std::vector<mpso::CellBox> remove;
};

// Hostile-input bounds: more is refused.
constexpr std::size_t kMaxEvents = 1000;
constexpr std::size_t kMaxEventBoxes = 100000;  // over all events

// Parses `text` (the file `name`) for a grid of `extent`; an empty string on
// success, else one line saying what is wrong and where.
std::string parse_replan_events(const std::string& text, const std::string& name, const int extent[3],
                                std::vector<ReplanEvent>& out);

}  // namespace mpso_host
