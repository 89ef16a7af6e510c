// The scenario JSON reader's view of values, and the checks of each field
// with their messages (scenario_json_reader.cpp streams the values by).
//
// Values are summarised as they stream by (a triple's first three elements,
// an object's known keys), which is all the checks look at, so a hostile
// value costs no memory. Every check returns its message, "" when the value
// is good; the messages are the ones a document tree's checks gave.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "mpso_host/scenario.hpp"

namespace mpso_host::scenario_json {

// A value's JSON type; the three number kinds as nlohmann parses them
// (non-negative integers unsigned, negative ones signed, the rest float).
enum class Kind : unsigned char { kNone, kNull, kBoolean, kInteger, kUnsigned, kFloat, kString, kArray, kObject };

struct Scalar {
  Kind kind = Kind::kNone;
  long long i = 0;
  std::uint64_t u = 0;
  double d = 0.0;
};

// An array as the triple readers see it: its length and first three elements.
struct Triple {
  Kind kind = Kind::kNone;
  std::size_t size = 0;
  Scalar e[3];
};

// An object's keys as check_keys sees them: which known ones it has, and its
// first unknown key in sorted order (what iterating a std::map meets first).
struct Keys {
  unsigned present = 0;
  bool unknown = false;
  std::string first_unknown;
  void add_unknown(const std::string& k) {
    if (!unknown || k < first_unknown) first_unknown = k;
    unknown = true;
  }
};

struct Box {
  Kind kind = Kind::kNone;
  Keys keys;  // bit 0 "min", bit 1 "max"
  Triple min, max;
};

struct FrameValue {
  Kind kind = Kind::kNone;
  Keys keys;  // bit 0 "cell_size", bit 1 "geodetic_origin"
  Scalar cell_size;
  Triple origin;
};

inline constexpr const char* kBoxKeys[] = {"min", "max"};
inline constexpr const char* kFrameKeys[] = {"cell_size", "geodetic_origin"};
inline constexpr const char* kTopKeys[] = {"name", "grid", "start", "goal", "obstacles", "cells", "frame"};
enum TopKey { kName, kGrid, kStart, kGoal, kObstacles, kCells, kFrame, kTopKeyCount };

// A key as JSON text: control characters escaped, so a message stays one line.
std::string quoted(const std::string& key);

// `names` are the known keys, bit i for names[i]; `required` lists them in sorted order.
std::string check_keys(const Keys& k, const std::string& path, const char* const* names,
                       const std::vector<int>& required_sorted);

// One integer in [lo, hi]; JSON floats such as 2.0 are refused on purpose:
// cell indices are integers and a fraction would be a silent truncation.
std::string read_int(const Scalar& v, const std::string& path, long long lo, long long hi, int& out);

std::string read_triple(const Triple& v, const std::string& path, int out[3]);

// The common case without building a path: three integers that fit an int.
bool quick_triple(const Triple& v, int out[3]);

std::string cell_outside(const mpso::Cell& c, const std::string& path, const int extent[3]);

std::string read_cell(const Triple& v, const std::string& path, const int extent[3], mpso::Cell& out);

// An obstacle box, in two steps. What does not depend on the grid: the
// shape, the keys, integer corners.
std::string box_shape(const Box& v, std::size_t index, mpso::CellBox& out);
// What does: per axis, inverted first, then outside the grid.
std::string box_range(const mpso::CellBox& b, std::size_t index, const int extent[3]);

std::string read_frame(const FrameValue& v, Frame& out);

// A number as JSON writes it (messages, and the writer's frame).
std::string number_text(double v);

}  // namespace mpso_host::scenario_json
