// The scenario JSON writer: the reader's schema (scenario_json_reader.cpp),
// laid out for people: one box a line, eight cells a line.
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "mpso_host/scenario.hpp"
#include "scenario_json_fields.hpp"

namespace mpso_host {
namespace {

using scenario_json::number_text;

void put_cell(std::ostringstream& o, const mpso::Cell& c) { o << '[' << c.x << ", " << c.y << ", " << c.z << ']'; }

}  // namespace

std::string scenario_to_json(const Scenario& s) {
  std::ostringstream o;
  o << "{\n  \"name\": " << nlohmann::json(s.name).dump() << ",\n";
  o << "  \"grid\": [" << s.extent[0] << ", " << s.extent[1] << ", " << s.extent[2] << "],\n";
  o << "  \"start\": ";
  put_cell(o, s.start);
  o << ",\n  \"goal\": ";
  put_cell(o, s.goal);
  o << ",\n  \"obstacles\": [";
  for (std::size_t i = 0; i < s.boxes.size(); ++i) {
    o << (i == 0 ? "\n    " : ",\n    ") << "{\"min\": ";
    put_cell(o, s.boxes[i].min);
    o << ", \"max\": ";
    put_cell(o, s.boxes[i].max);
    o << '}';
  }
  o << (s.boxes.empty() ? "]" : "\n  ]");
  if (!s.cells.empty()) {
    o << ",\n  \"cells\": [";
    for (std::size_t i = 0; i < s.cells.size(); ++i) {
      o << (i == 0 ? "\n    " : (i % 8 == 0 ? ",\n    " : ", "));
      put_cell(o, s.cells[i]);
    }
    o << "\n  ]";
  }
  if (s.frame.has_metres()) {
    o << ",\n  \"frame\": {\"cell_size\": " << number_text(s.frame.cell_size);
    if (s.frame.has_geodetic) {
      o << ", \"geodetic_origin\": [" << number_text(s.frame.origin_lat_deg) << ", "
        << number_text(s.frame.origin_lon_deg) << ", " << number_text(s.frame.origin_alt_m) << ']';
    }
    o << '}';
  }
  o << "\n}\n";
  return o.str();
}

}  // namespace mpso_host
