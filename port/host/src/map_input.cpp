#include "map_input.hpp"

#include <cstdio>
#include <exception>
#include <memory>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include "mpso_host/octomap.hpp"
#include "mpso_host/scenario.hpp"

namespace mpso_host {
namespace {

// All of standard input, refusing more than `cap` bytes (it stops reading
// there). Read in chunks that are joined only when the whole input fits, so
// a refused input costs one pass over its memory.
std::string read_stdin(std::size_t cap, std::string& out) {
  constexpr std::size_t kChunk = std::size_t{1} << 20;
  std::vector<std::unique_ptr<char[]>> chunks;  // raw bytes: a chunk is not zeroed before fread fills it
  std::size_t total = 0, last = kChunk;         // bytes in all chunks, in the last one
  while (true) {
    if (last == kChunk) {
      chunks.push_back(std::unique_ptr<char[]>(new char[kChunk]));
      last = 0;
    }
    const std::size_t n = std::fread(chunks.back().get() + last, 1, kChunk - last, stdin);
    last += n;
    total += n;
    if (total > cap) {
      return "standard input: more than " + std::to_string(cap >> 20) + " MiB; refused (give a file instead)";
    }
    if (n == 0 || std::feof(stdin) != 0 || std::ferror(stdin) != 0) break;
  }
  if (std::ferror(stdin) != 0) return "standard input: cannot be read";
  std::string text;
  text.reserve(total);
  for (std::size_t i = 0; i < chunks.size(); ++i) text.append(chunks[i].get(), i + 1 < chunks.size() ? kChunk : last);
  out = std::move(text);
  return {};
}

}  // namespace

std::string input_name(const MapOptions& m) { return m.path == "-" ? std::string("standard input") : m.path; }

namespace {

// load_map() without its last resort.
std::string load_map_throwing(const MapOptions& m, bool need_endpoints, Scenario& out, double* optimal_length) {
  const MapKind kind = map_kind(m.path);
  const bool octomap_options = m.has_start || m.has_goal || m.has_bbox || m.unknown_given;
  if (!m.scen.empty() && kind != MapKind::kMovingAi) return "--scen needs a Moving AI .3dmap as the scenario";
  if (octomap_options && kind != MapKind::kOctomap) {
    return "--start, --goal, --bbox and --unknown are for OctoMap maps (.bt, .ot); " + input_name(m) + " is not one";
  }
  switch (kind) {
    case MapKind::kMovingAi:
      if (!m.scen.empty()) return load_movingai(m.path, m.scen, static_cast<int>(m.index), out, optimal_length);
      if (need_endpoints) return m.path + ": a Moving AI map has no start and goal: add --scen FILE.3dscen --index K";
      return load_movingai_map(m.path, out);
    case MapKind::kOctomap: {
      if (need_endpoints && (!m.has_start || !m.has_goal)) {
        return m.path + ": an OctoMap map has no start and goal: add --start X,Y,Z --goal X,Y,Z (metres)";
      }
      OctomapOptions o;
      o.unknown_free = m.unknown_free;
      o.has_bbox = m.has_bbox;
      o.has_start = m.has_start;
      o.has_goal = m.has_goal;
      for (int a = 0; a < 3; ++a) {
        o.bbox_min_m[a] = m.bbox_min[a];
        o.bbox_max_m[a] = m.bbox_max[a];
        o.start_m[a] = m.start[a];
        o.goal_m[a] = m.goal[a];
      }
      return load_octomap(m.path, o, out);
    }
    case MapKind::kJson: break;
  }
  if (m.path == "-") {
    std::string text;
    std::string e = read_stdin(kMaxStdinBytes, text);
    if (!e.empty()) return e;
    e = parse_scenario_json(text, out);
    return e.empty() ? e : "standard input: " + e;
  }
  return load_scenario_json(m.path, out);
}

}  // namespace

std::string load_map(const MapOptions& m, bool need_endpoints, Scenario& out, double* optimal_length) {
  // The readers turn their own failures into lines; this catches what is
  // left (a chunk of standard input, a message string), so that running out
  // of memory is exit 2 with one line in every tool, never an abort.
  try {
    return load_map_throwing(m, need_endpoints, out, optimal_length);
  } catch (const std::bad_alloc&) {
    return input_name(m) + ": not enough memory to read it";
  } catch (const std::exception& ex) {
    return input_name(m) + ": cannot be read: " + ex.what();
  }
}

}  // namespace mpso_host
