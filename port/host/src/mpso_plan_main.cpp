// mpso-plan: reads a scenario, proves the goal reachable, runs the MPSO and
// reports the path (human summary, --json, --svg). Exit status 0 path,
// 1 an output could not be written, 2 bad input (or not enough memory for
// it), 3 no path. Every error reaches the user as one line on stderr, its
// control characters escaped (visible_text.hpp), as is the summary's name.
// The command line is cli_options.cpp (CLI11); "-" reads the scenario from
// standard input; the result JSON is result.hpp's (schema mpso-result/1).
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include "cli_options.hpp"
#include "cli_support.hpp"
#include "map_input.hpp"
#include "mpso/mpso.hpp"
#include "mpso_host/atomic_file.hpp"
#include "mpso_host/flight_profile.hpp"
#include "mpso_host/geodesy.hpp"
#include "mpso_host/mission.hpp"
#include "mpso_host/replan_events.hpp"
#include "mpso_host/result.hpp"
#include "mpso_host/scenario.hpp"
#include "mpso_host/svg.hpp"
#include "plan_run.hpp"
#include "mpso_host/visible_text.hpp"

namespace {

constexpr const char* kTool = "mpso-plan";
constexpr int kExitPath = mpso_host::cli::kExitOk;
constexpr int kExitOutputFailed = mpso_host::cli::kExitOutputFailed;
constexpr int kExitBadInput = mpso_host::cli::kExitBadInput;
constexpr int kExitNoPath = 3;

void warn(const std::string& message) { mpso_host::cli::print_error(kTool, message); }

int bad_input(const std::string& message) {
  warn(message);
  return kExitBadInput;
}

std::string cell_text(const mpso::Cell& c) {
  return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ", " + std::to_string(c.z) + ")";
}

// " (cell centre at (x, y, z) m)" for a scenario in metres, else nothing.
std::string metres_text(const mpso_host::Frame& f, const mpso::Cell& c) {
  if (!f.has_metres()) return {};
  const int cell[3] = {c.x, c.y, c.z};
  std::string s = " (cell centre at (";
  for (int a = 0; a < 3; ++a) {
    char buf[32];
    (void)std::snprintf(buf, sizeof buf, "%.9g", f.map_offset_m[a] + cell[a] * f.cell_size);  // 32 bytes hold any %.9g
    s += (a == 0 ? "" : ", ") + std::string(buf);
  }
  return s + ") m)";
}

// The command line accepts only the names of mpso::kNamedPresets.
mpso::Params preset_params(const std::string& name) {
  const mpso::NamedPreset* p = mpso::find_preset(name.c_str());
  return p != nullptr ? p->params : mpso::tuned_preset();
}

float straight_line(const mpso_host::Scenario& s) {
  const auto d = [](int a, int b) { return static_cast<float>(b - a); };
  const float dx = d(s.start.x, s.goal.x), dy = d(s.start.y, s.goal.y), dz = d(s.start.z, s.goal.z);
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

void print_summary(const mpso_host::CliOptions& opt, const mpso_host::Scenario& s, const mpso::Params& p,
                   const mpso_host::RunOutcome& o) {
  using mpso_host::format_float;
  std::printf("scenario    %s (%dx%dx%d, %zu boxes, %zu cells), grid capacity %s\n",
              mpso_host::visible(s.name).c_str(), s.extent[0], s.extent[1], s.extent[2], s.boxes.size(),
              s.cells.size(), o.capacity.c_str());
  std::printf("preset      %s, seed %u, %u particles, %u waypoints", opt.preset.c_str(), opt.seed,
              static_cast<unsigned>(p.particles), static_cast<unsigned>(p.waypoints));
  if (o.waypoints > p.waypoints) std::printf(" (%d for the guide route's turns)", o.waypoints);
  std::printf("\n");
  std::printf("start/goal  %s -> %s\n", cell_text(s.start).c_str(), cell_text(s.goal).c_str());
  if (s.frame.has_metres()) {
    const double* o0 = s.frame.map_offset_m;
    std::printf("frame       %.9g m per cell, cell (0, 0, 0) centred at (%.9g, %.9g, %.9g) m\n", s.frame.cell_size, o0[0],
                o0[1], o0[2]);
  }
  std::printf("status      %s (%s)\n", mpso::status_name(o.status), mpso::status_message(o.status));
  const float line = straight_line(s);
  if (o.status == mpso::Status::kOk) {
    std::printf("length      %s (straight line %s, +%.1f%%)\n", format_float(o.result.length).c_str(),
                format_float(line).c_str(), static_cast<double>((o.result.length / line - 1.0F) * 100.0F));
  } else {
    std::printf("length      - (straight line %s)\n", format_float(line).c_str());
  }
  const bool limited =
      p.max_climb_deg > 0.0F || p.max_descent_deg > 0.0F || p.max_turn_deg > 0.0F || p.min_turn_radius > 0.0F;
  if (limited) {
    const auto lim = [](float v, double off) {
      const double d = mpso_host::flight_limit_deg(v, off);
      return d > 0.0 ? mpso_host::format_float(static_cast<float>(d)) + " deg" : std::string("none");
    };
    std::printf("limits      climb %s, descent %s, turn %s, turn radius %s\n", lim(p.max_climb_deg, 90.0).c_str(),
                lim(p.max_descent_deg, 90.0).c_str(), lim(p.max_turn_deg, 180.0).c_str(),
                p.min_turn_radius > 0.0F ? (mpso_host::format_float(p.min_turn_radius) + " cells").c_str() : "none");
  }
  if (!o.result.waypoints.empty()) {
    const mpso_host::FlightProfile f =
        mpso_host::flight_profile(o.result, p.max_climb_deg, p.max_descent_deg, p.max_turn_deg);
    std::printf("flight      steepest climb %.1f deg, steepest descent %.1f deg, sharpest turn %.1f deg", f.steepest_climb(),
                f.steepest_descent(), f.sharpest_turn());
    if (f.tightest_radius >= 0.0) std::printf(", tightest turn radius %.2f cells", f.tightest_radius);
    std::printf("\n");
  }
  if (o.status != mpso::Status::kUnreachable) {
    std::printf("iterations  %u (%s), evaluations %u\n", o.result.iterations, mpso::stop_reason_message(o.stop),
                o.result.evaluations);
  }
  if (p.guide_first) {
    std::printf("time        %.2f ms planning (the guide wave is the reachability proof)\n", o.plan_ms);
  } else {
    std::printf("time        %.2f ms planning, %.2f ms reachability proof\n", o.plan_ms, o.reach_ms);
  }
  for (std::size_t k = 0; k < o.result.replans.size(); ++k) {
    const mpso_host::ReplanRecord& r = o.result.replans[k];
    std::printf("replan %-4zu at %.3g from (%d, %d, %d): %s", k + 1, r.at, r.from[0], r.from[1], r.from[2],
                r.status.c_str());
    if (r.status == "ok") {
      std::printf(" (%s), length %s, %zu points, %u evaluations, %.2f ms", r.kind.c_str(), format_float(r.length).c_str(),
                  r.waypoints.size(), r.evaluations, r.time_ms);
    }
    std::printf("\n");
  }
  if (!o.result.waypoints.empty()) {
    std::printf("waypoints   %zu:", o.result.waypoints.size());
    for (std::size_t i = 0; i < o.result.waypoints.size(); ++i) {
      const auto& w = o.result.waypoints[i];
      std::printf("%s(%s, %s, %s)", i % 4 == 0 ? "\n  " : " ", mpso_host::format_lattice(w[0]).c_str(),
                  mpso_host::format_lattice(w[1]).c_str(), mpso_host::format_lattice(w[2]).c_str());
    }
    std::printf("\n");
  }
}

int run(int argc, char** argv) {
  mpso_host::CliOptions opt;
  const std::string cli_error = mpso_host::parse_cli(argc, argv, opt);
  if (!cli_error.empty()) return bad_input(cli_error);
  if (!opt.print.empty()) {  // --help, --version; guarded_main checks that they arrived
    (void)std::fputs(opt.print.c_str(), stdout);
    return kExitPath;
  }
  const std::string input = mpso_host::input_name(opt.map);

  mpso_host::Scenario scenario;
  double optimal = 0.0;
  const std::string e = mpso_host::load_map(opt.map, /*need_endpoints=*/true, scenario, &optimal);
  if (!e.empty()) return bad_input(e);

  // Everything that can refuse the input does so before the search.
  mpso_host::Clearance clearance{static_cast<int>(opt.clearance), opt.clear_obstacles, opt.clear_ground,
                                 opt.clear_faces};
  if (opt.clearance_m >= 0.0) {
    if (!scenario.frame.has_metres()) {
      return bad_input("--clearance-m needs a scenario with a frame (a cell size in metres); --clearance K takes cells");
    }
    // Rounded up to whole cells; a hair of float error must not add a cell.
    const double cells = std::ceil(opt.clearance_m / scenario.frame.cell_size - 1e-9);
    if (cells > 4096.0) return bad_input("--clearance-m " + std::to_string(opt.clearance_m) + " is more than 4096 cells");
    clearance.cells = static_cast<int>(cells);
  }
  const bool mission = !opt.qgc_plan.empty() || !opt.wpl.empty();
  if (mission && !scenario.frame.has_geodetic) {
    return bad_input(std::string(opt.qgc_plan.empty() ? "--wpl" : "--qgc-plan") +
                     " needs a scenario frame with a geodetic_origin (see README: Frames); " + input +
                     " has none");
  }

  mpso::Params params = preset_params(opt.preset);
  params.max_climb_deg = static_cast<float>(opt.max_climb);
  params.max_descent_deg = static_cast<float>(opt.max_descent);
  params.max_turn_deg = static_cast<float>(opt.max_turn);
  params.min_turn_radius = static_cast<float>(opt.min_turn_radius);
  if (opt.min_turn_radius_m >= 0.0) {
    if (!scenario.frame.has_metres()) {
      return bad_input(
          "--min-turn-radius-m needs a scenario with a frame (a cell size in metres); --min-turn-radius R takes cells");
    }
    const double cells = opt.min_turn_radius_m / scenario.frame.cell_size;
    if (cells > static_cast<double>(mpso::kMaxTurnRadius)) {
      return bad_input("--min-turn-radius-m " + mpso_host::cli::number_text(opt.min_turn_radius_m) + " is more than " +
                       std::to_string(static_cast<int>(mpso::kMaxTurnRadius)) + " cells");
    }
    params.min_turn_radius = static_cast<float>(cells);
  }
  if (opt.particles > mpso_host::kMaxParticles) {
    return bad_input("--particles " + std::to_string(opt.particles) + " is above this build's capacity of " +
                     std::to_string(mpso_host::kMaxParticles));
  }
  if (opt.waypoints > mpso_host::kMaxWaypoints) {
    return bad_input("--waypoints " + std::to_string(opt.waypoints) + " is above this build's capacity of " +
                     std::to_string(mpso_host::kMaxWaypoints));
  }
  if (opt.particles > 0) params.particles = static_cast<std::uint16_t>(opt.particles);
  if (opt.waypoints > 0) params.waypoints = static_cast<std::uint16_t>(opt.waypoints);
  if (opt.max_iterations > 0) params.max_iterations = static_cast<std::uint16_t>(opt.max_iterations);

  std::vector<mpso_host::ReplanEvent> events;
  if (!opt.events.empty()) {
    std::string text;
    const std::string re = mpso_host::read_text_file(opt.events, text);
    if (!re.empty()) return bad_input(re);
    const std::string pe = mpso_host::parse_replan_events(text, opt.events, scenario.extent, events);
    if (!pe.empty()) return bad_input(pe);
  }
  const mpso_host::RunRequest req{&scenario, params, opt.seed, clearance, opt.events.empty() ? nullptr : &events};
  mpso_host::RunOutcome outcome;
  if (!mpso_host::run_smallest(req, outcome)) {
    return bad_input("grid " + std::to_string(scenario.extent[0]) + "x" + std::to_string(scenario.extent[1]) + "x" +
                     std::to_string(scenario.extent[2]) + " does not fit any grid this binary was built for (" +
                     mpso_host::capacity_list() + ")");
  }
  const mpso::Status st = outcome.status;
  mpso_host::PlanResult& result = outcome.result;
  result.status = mpso::status_name(st);
  result.stop_reason = mpso::stop_reason_name(outcome.stop);
  result.preset = opt.preset;
  result.particles = params.particles;
  result.waypoint_count = outcome.waypoints > 0 ? outcome.waypoints : params.waypoints;
  for (int a = 0; a < 3; ++a) result.grid[a] = scenario.extent[a];
  result.limits_deg[0] = static_cast<float>(mpso_host::flight_limit_deg(params.max_climb_deg, 90.0));
  result.limits_deg[1] = static_cast<float>(mpso_host::flight_limit_deg(params.max_descent_deg, 90.0));
  result.limits_deg[2] = static_cast<float>(mpso_host::flight_limit_deg(params.max_turn_deg, 180.0));
  result.min_turn_radius = params.min_turn_radius;
  if (!outcome.result.waypoints.empty()) {
    result.tightest_radius =
        mpso_host::flight_profile(outcome.result, params.max_climb_deg, params.max_descent_deg, params.max_turn_deg)
            .tightest_radius;
  }
  result.plan_ms = outcome.plan_ms;
  result.reach_ms = outcome.reach_ms;
  const bool searched = st == mpso::Status::kOk || st == mpso::Status::kNoPathFound ||
                        st == mpso::Status::kUnreachable || st == mpso::Status::kRouteOverCapacity ||
                        st == mpso::Status::kNotFlyable || st == mpso::Status::kFlyableUndecided;
  if (st == mpso::Status::kRouteOverCapacity) {
    warn(std::string(mpso::status_message(st)) + ": the guide route has " + std::to_string(outcome.guide_turns) +
         " turning points, this build holds " + std::to_string(mpso_host::kMaxWaypoints) + " waypoints");
  }
  if (!searched) {
    std::string m = mpso::status_message(st);
    if (!outcome.detail.empty()) m += ": " + outcome.detail;
    if (clearance.cells > 0 && (st == mpso::Status::kStartBlocked || st == mpso::Status::kGoalBlocked)) {
      m += " (after a clearance of " + std::to_string(clearance.cells) + " cells)";
    }
    if (st == mpso::Status::kStartOutsideGrid || st == mpso::Status::kStartBlocked ||
        st == mpso::Status::kStartEqualsGoal) {
      m += ": start " + cell_text(scenario.start) + metres_text(scenario.frame, scenario.start);
    } else if (st == mpso::Status::kGoalOutsideGrid || st == mpso::Status::kGoalBlocked) {
      m += ": goal " + cell_text(scenario.goal) + metres_text(scenario.frame, scenario.goal);
    }
    return bad_input(input + ": " + m);
  }
  // Metres (and latitude/longitude) of the waypoints, for a scenario with a frame.
  const std::string frame_error = mpso_host::apply_frame(scenario.frame, outcome.result);
  if (!frame_error.empty()) return bad_input(input + ": " + frame_error);

  if (st == mpso::Status::kNotFlyable || st == mpso::Status::kFlyableUndecided) {
    warn(std::string(mpso::status_message(st)) + " (limits: climb " + mpso_host::cli::number_text(opt.max_climb) +
         ", descent " + mpso_host::cli::number_text(opt.max_descent) + ", turn " +
         mpso_host::cli::number_text(opt.max_turn) + " degrees, turn radius " +
         mpso_host::cli::number_text(static_cast<double>(params.min_turn_radius)) + " cells; 0 = none)");
  }

  // Every output file is built first and written all or none.
  std::vector<std::pair<std::string, std::string>> files;
  if (!opt.svg.empty()) {
    // The boxes the events added are drawn as obstacles too.
    mpso_host::Scenario drawn = scenario;
    for (std::size_t k = 0; k < events.size() && k < outcome.result.replans.size(); ++k)
      for (const mpso::CellBox& b : events[k].add) drawn.boxes.push_back(b);
    mpso_host::SvgCaption caption{opt.preset, opt.seed, straight_line(scenario)};
    caption.max_climb_deg = params.max_climb_deg;
    caption.max_descent_deg = params.max_descent_deg;
    caption.max_turn_deg = params.max_turn_deg;
    caption.min_turn_radius = params.min_turn_radius;
    files.emplace_back(opt.svg, mpso_host::render_svg(events.empty() ? scenario : drawn, outcome.result, caption));
  }
  if (mission && st == mpso::Status::kOk) {
    mpso_host::MissionOptions mo;
    mo.qgc_plan_path = opt.qgc_plan;
    mo.wpl_path = opt.wpl;
    mo.altitude = opt.mission_relative ? mpso_host::MissionAltitude::kRelative : mpso_host::MissionAltitude::kAmsl;
    mo.takeoff = opt.takeoff;
    mo.land = opt.land;
    const std::string me = mpso_host::mission_files(mo, scenario.frame, outcome.result, files);
    if (!me.empty()) return bad_input(me);
  } else if (mission) {
    warn(std::string("no mission written: ") + mpso::status_name(st));
  }
  const std::string we = mpso_host::write_files_atomic(files);
  if (!we.empty()) {
    warn(we);
    return kExitOutputFailed;
  }
  // Standard output, summary or JSON, is checked by guarded_main at the end.
  if (opt.json) {
    (void)std::fputs(mpso_host::result_to_json(outcome.result).c_str(), stdout);
  } else {
    print_summary(opt, scenario, params, outcome);
    if (optimal > 0.0) std::printf("moving ai   optimal grid length %.8g\n", optimal);
  }
  // With events: a path only when every replan has one.
  bool replans_ok = outcome.result.replans.size() == events.size();
  for (const mpso_host::ReplanRecord& r : outcome.result.replans) replans_ok = replans_ok && r.status == "ok";
  return st == mpso::Status::kOk && replans_ok ? kExitPath : kExitNoPath;
}

}  // namespace

int main(int argc, char** argv) { return mpso_host::cli::guarded_main(kTool, run, argc, argv); }
