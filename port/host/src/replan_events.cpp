// mpso-plan --events (replan_events.hpp), read with nlohmann-json.
#include "mpso_host/replan_events.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <utility>

namespace mpso_host {
namespace {

using json = nlohmann::json;

// A box [x0, y0, z0, x1, y1, z1] inside the extent, or an error.
std::string read_box(const json& v, const int extent[3], mpso::CellBox& out) {
  if (!v.is_array() || v.size() != 6) return "a box is [x0, y0, z0, x1, y1, z1]";
  int c[6] = {};
  for (std::size_t i = 0; i < 6; ++i) {
    if (!v[i].is_number_integer()) return "box coordinates are integers";
    const long long x = v[i].get<long long>();
    const int axis = static_cast<int>(i % 3);
    if (x < 0 || x >= extent[axis]) return "a box corner is outside the grid";
    c[i] = static_cast<int>(x);
  }
  if (c[0] > c[3] || c[1] > c[4] || c[2] > c[5]) return "a box's min is above its max";
  out = mpso::CellBox{{c[0], c[1], c[2]}, {c[3], c[4], c[5]}};
  return {};
}

std::string read_boxes(const json& e, const char* key, const int extent[3], std::size_t& total,
                       std::vector<mpso::CellBox>& out) {
  if (!e.contains(key)) return {};
  const json& list = e[key];
  if (!list.is_array()) return std::string("\"") + key + "\" is a list of boxes";
  for (const json& b : list) {
    if (++total > kMaxEventBoxes) return "more than " + std::to_string(kMaxEventBoxes) + " boxes";
    mpso::CellBox box{};
    const std::string err = read_box(b, extent, box);
    if (!err.empty()) return std::string("\"") + key + "\": " + err;
    out.push_back(box);
  }
  return {};
}

}  // namespace

std::string parse_replan_events(const std::string& text, const std::string& name, const int extent[3],
                                std::vector<ReplanEvent>& out) {
  const json doc = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) return name + ": not valid JSON";
  const json* list = &doc;
  if (doc.is_object()) {
    if (!doc.contains("events") || doc.size() != 1) return name + ": an object holds one key, \"events\"";
    list = &doc["events"];
  }
  if (!list->is_array()) return name + ": events are a JSON array";
  if (list->size() > kMaxEvents) return name + ": more than " + std::to_string(kMaxEvents) + " events";
  std::size_t boxes = 0;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const json& e = (*list)[i];
    const std::string where = name + ": event " + std::to_string(i) + ": ";
    if (!e.is_object()) return where + "an event is an object";
    for (auto it = e.begin(); it != e.end(); ++it) {
      if (it.key() != "at" && it.key() != "add_boxes" && it.key() != "remove_boxes") {
        return where + "unknown key \"" + it.key() + "\"";
      }
    }
    ReplanEvent ev;
    if (!e.contains("at") || !e["at"].is_number()) return where + "\"at\" (a fraction 0..1 of the path) is missing";
    ev.at = e["at"].get<double>();
    if (!(ev.at >= 0.0 && ev.at <= 1.0)) return where + "\"at\" is not within 0..1";
    std::string err = read_boxes(e, "add_boxes", extent, boxes, ev.add);
    if (err.empty()) err = read_boxes(e, "remove_boxes", extent, boxes, ev.remove);
    if (!err.empty()) return where + err;
    out.push_back(std::move(ev));
  }
  return {};
}

}  // namespace mpso_host
