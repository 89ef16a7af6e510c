// libFuzzer target for the mission readers (mpso_host::parse_qgc_plan, the
// QGroundControl .plan JSON, and mpso_host::parse_wpl, "QGC WPL 110"): any
// bytes in, never a crash, never an exception out, one line of error for
// whatever is refused (the output untouched), and whatever is accepted and
// has items in a frame the writers know (0 or 3) is written by the matching
// writer and reads back to the same mission (NaN params as NaN).
//
// Input: one byte, bit 0 picks the reader (0 .plan, 1 WPL), bit 1 set means
// "sniff it as load_mission_file does" instead; then the file's bytes.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_input.hpp"
#include "mpso_host/mission.hpp"

const char* const mpso_fuzz::kTargetName = "fuzz_mission";

namespace {

using mpso_fuzz::require;

bool same_number(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

bool same(const mpso_host::Mission& a, const mpso_host::Mission& b, bool with_plan_fields) {
  for (std::size_t k = 0; k < 3; ++k)
    if (!same_number(a.home[k], b.home[k])) return false;
  if (a.items.size() != b.items.size()) return false;
  for (std::size_t i = 0; i < a.items.size(); ++i) {
    const mpso_host::MissionItem& x = a.items[i];
    const mpso_host::MissionItem& y = b.items[i];
    if (x.command != y.command || x.frame != y.frame || x.autocontinue != y.autocontinue) return false;
    for (std::size_t k = 0; k < 7; ++k)
      if (!same_number(x.params[k], y.params[k])) return false;
  }
  return !with_plan_fields || (a.firmware_type == b.firmware_type && a.vehicle_type == b.vehicle_type &&
                               same_number(a.cruise_speed_mps, b.cruise_speed_mps) &&
                               same_number(a.hover_speed_mps, b.hover_speed_mps));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const unsigned flags = data[0];
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  const bool wpl = (flags & 2U) != 0U ? text.compare(0, 7, "QGC WPL") == 0 : (flags & 1U) != 0U;

  mpso_host::Mission m;
  m.items.resize(1);
  m.items[0].command = -12345;
  const std::string err = wpl ? mpso_host::parse_wpl(text, m) : mpso_host::parse_qgc_plan(text, m);
  if (!err.empty()) {
    require(m.items.size() == 1U && m.items[0].command == -12345, "a refused mission changed the output");
    require(err.find('\n') == std::string::npos && err.find('\r') == std::string::npos,
            "an error message is more than one line");
    require(err.rfind(wpl ? "wpl: " : "plan: ", 0) == 0, "an error message does not name its format");
    return 0;
  }
  if (wpl) {
    for (std::size_t k = 0; k < 3; ++k) require(std::isfinite(m.home[k]), "WPL home not finite");
    for (const mpso_host::MissionItem& it : m.items)
      for (double p : it.params) require(std::isfinite(p), "WPL accepted a non-finite number");
  }
  for (const mpso_host::MissionItem& it : m.items) {
    if (it.frame != mpso_host::kMavFrameGlobal && it.frame != mpso_host::kMavFrameGlobalRelativeAlt) return 0;
  }
  std::string again;
  const std::string we = wpl ? mpso_host::mission_to_wpl(m, again) : mpso_host::mission_to_qgc_plan(m, again);
  require(we.empty(), "an accepted mission cannot be written");
  mpso_host::Mission back;
  const std::string re = wpl ? mpso_host::parse_wpl(again, back) : mpso_host::parse_qgc_plan(again, back);
  require(re.empty(), "the writer's output does not read back");
  require(same(m, back, !wpl), "the writer's output reads back to another mission");
  return 0;
}
