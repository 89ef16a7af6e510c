// Reading scenarios from disk: the JSON format, and the Moving AI 3D voxel
// benchmark (.3dmap: "voxel X Y Z" then one "x y z" line per blocked voxel;
// .3dscen: "version 1", the map name, then "sx sy sz gx gy gz optimal ratio").
// OctoMap files are read by octomap_io.cpp.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <new>

#include "mpso_host/capacities.hpp"
#include "mpso_host/octomap.hpp"
#include "mpso_host/scenario.hpp"
#include "mpso_host/visible_text.hpp"

namespace mpso_host {
namespace {



std::string base_name(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The Moving AI formats, read as strictly as the JSON reader. What is free is
// only what JSON leaves free, whitespace: fields are separated by runs of
// spaces or tabs, a line may start or end with them, a line may end in CRLF
// (one '\r' before the '\n'), and blank lines are skipped (they are not rows).
// Everything else is exact: the header's words and field count, the version,
// the number of fields on every line, and every number read whole (no sign
// but '-', no trailing characters, no overflow, no inf/nan).
class Lines {
 public:
  explicit Lines(const std::string& text) : text_(text) {}
  // The next non-blank line, split into fields; false at the end.
  bool next(std::vector<std::string_view>& fields) {
    while (pos_ < text_.size()) {
      std::size_t nl = text_.find('\n', pos_);
      if (nl == std::string::npos) nl = text_.size();
      std::string_view line(text_.data() + pos_, nl - pos_);
      pos_ = nl + 1;
      ++number_;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      fields.clear();
      std::size_t i = 0;
      while (i < line.size()) {
        if (line[i] == ' ' || line[i] == '\t') {
          ++i;
          continue;
        }
        std::size_t j = i;
        while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
        fields.push_back(line.substr(i, j - i));
        i = j;
      }
      if (!fields.empty()) return true;
    }
    return false;
  }
  long long number() const { return number_; }

 private:
  const std::string& text_;
  std::size_t pos_ = 0;
  long long number_ = 0;
};

// A field as text for a message, in quotes: its first 40 bytes (then "..."),
// escaped as every message of the tools is (visible_text.hpp).
std::string shown(std::string_view field) {
  const bool cut = field.size() > 40;
  return "\"" + visible(std::string(field.substr(0, 40))) + (cut ? "...\"" : "\"");
}

// An integer in [lo, hi], the whole field; "" or what is wrong with it.
std::string read_int(std::string_view field, long long lo, long long hi, int& out) {
  long long v = 0;
  const char* end = field.data() + field.size();
  const auto r = std::from_chars(field.data(), end, v);
  if (r.ec == std::errc::result_out_of_range || (r.ec == std::errc{} && r.ptr == end && (v < lo || v > hi))) {
    return shown(field) + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  }
  if (r.ec != std::errc{} || r.ptr != end) return shown(field) + " is not an integer";
  out = static_cast<int>(v);
  return {};
}

// A finite number >= 0, the whole field.
std::string read_length(std::string_view field, double& out) {
  double v = 0.0;
  const char* end = field.data() + field.size();
  const auto r = std::from_chars(field.data(), end, v, std::chars_format::general);
  if (r.ec != std::errc{} || r.ptr != end || !std::isfinite(v) || v < 0.0) {
    return shown(field) + " is not a finite number >= 0";
  }
  out = v;
  return {};
}

std::string at_line(const std::string& path, long long line) { return path + ":" + std::to_string(line) + ": "; }

std::string extent_text(const int e[3]) {
  return "[" + std::to_string(e[0]) + ", " + std::to_string(e[1]) + ", " + std::to_string(e[2]) + "]";
}

std::string joined(std::string head, const char* middle, const std::string& tail) {
  head += middle;
  return head += tail;
}

// "<what>x "9" is out of range [0, 3] (outside the map [4, 3, 2])"
std::string outside(std::string what, int axis, const std::string& error, const int extent[3]) {
  what += "xyz"[axis];
  what += ' ';
  what += error;
  what += " (outside the map ";
  what += extent_text(extent);
  return what += ")";
}

std::string parse_3dmap(const std::string& text, const std::string& path, Scenario& out) {
  Lines lines(text);
  std::vector<std::string_view> f;
  if (!lines.next(f)) return path + ": empty file, expected the header \"voxel X Y Z\"";
  if (lines.number() != 1 || f.size() != 4 || f[0] != "voxel") {
    return at_line(path, lines.number()) + "expected the header \"voxel X Y Z\" on the first line";
  }
  Scenario s;
  for (int a = 0; a < 3; ++a) {
    const std::string e = read_int(f[static_cast<std::size_t>(a) + 1U], 1, kMaxScenarioExtent, s.extent[a]);
    if (!e.empty()) return at_line(path, 1) + "map extent " + e;
  }
  s.name = base_name(path);
  while (lines.next(f)) {
    const std::string at = at_line(path, lines.number());
    if (f.size() != 3) return at + "expected \"x y z\", got " + std::to_string(f.size()) + " fields";
    int v[3] = {0, 0, 0};
    for (int a = 0; a < 3; ++a) {
      const std::string e = read_int(f[static_cast<std::size_t>(a)], 0, s.extent[a] - 1, v[a]);
      if (!e.empty()) return outside(at + "voxel ", a, e, s.extent);
    }
    s.cells.push_back(mpso::Cell{v[0], v[1], v[2]});
  }
  out = std::move(s);
  return {};
}

// Rows are "sx sy sz gx gy gz optimal ratio"; row numbers count rows only
// (blank lines are skipped), the messages give the file's line too. The
// second line names the map the rows belong to: its last path component
// (after '/' or '\') must equal the map file's name (case-sensitive), so that
// rows of another map are not planned on this one.
std::string parse_rows(const std::string& text, const std::string& scen_path, const std::string& map_path,
                       const int extent[3], std::vector<MovingAiRow>& rows) {
  Lines lines(text);
  std::vector<std::string_view> f;
  if (!lines.next(f) || lines.number() != 1 || f.size() != 2 || f[0] != "version" || f[1] != "1") {
    return scen_path + ":1: expected \"version 1\" on the first line";
  }
  if (!lines.next(f) || lines.number() != 2 || f.size() != 1) {
    return scen_path + ":2: expected the map's name (one field) on the second line";
  }
  const std::size_t sep = f[0].find_last_of("/\\");
  const std::string_view named = sep == std::string_view::npos ? f[0] : f[0].substr(sep + 1U);
  const std::string map_name = base_name(map_path);
  if (named != map_name) {
    return scen_path + ":2: the rows are for map " + shown(named) + ", not " + shown(map_name);
  }
  std::vector<MovingAiRow> got;
  long long row = -1;
  while (lines.next(f)) {
    ++row;
    const std::string at = at_line(scen_path, lines.number()) + "row " + std::to_string(row) + ": ";
    if (f.size() != 8) {
      return at + "expected 8 fields \"sx sy sz gx gy gz optimal ratio\", got " + std::to_string(f.size());
    }
    int v[6] = {0, 0, 0, 0, 0, 0};
    for (int a = 0; a < 6; ++a) {
      const std::string e = read_int(f[static_cast<std::size_t>(a)], 0, extent[a % 3] - 1, v[a]);
      if (!e.empty()) return outside(at + (a < 3 ? "start " : "goal "), a % 3, e, extent);
    }
    double optimal = 0.0, ratio = 0.0;
    std::string e = read_length(f[6], optimal);
    if (!e.empty()) return joined(at, "optimal length ", e);
    if (!(e = read_length(f[7], ratio)).empty()) return joined(at, "heuristic ratio ", e);
    got.push_back(MovingAiRow{mpso::Cell{v[0], v[1], v[2]}, mpso::Cell{v[3], v[4], v[5]}, optimal, ratio});
  }
  rows = std::move(got);
  return {};
}

std::string read_3dmap(const std::string& path, Scenario& out) {
  std::string text;
  const std::string e = read_text_file(path, InputKind::kMovingAiMap, text);  // its cap, whatever its name
  return e.empty() ? parse_3dmap(text, path, out) : e;
}

std::string read_rows(const std::string& scen_path, const std::string& map_path, const int extent[3],
                      std::vector<MovingAiRow>& rows) {
  std::string text;
  const std::string e = read_text_file(scen_path, InputKind::kMovingAiScen, text);
  return e.empty() ? parse_rows(text, scen_path, map_path, extent, rows) : e;
}

}  // namespace

bool has_suffix(const std::string& path, const std::string& suffix) {
  return path.size() >= suffix.size() && path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
}

MapKind map_kind(const std::string& path) {
  if (has_suffix(path, ".3dmap")) return MapKind::kMovingAi;
  if (has_suffix(path, ".bt") || has_suffix(path, ".ot")) return MapKind::kOctomap;
  return MapKind::kJson;
}

namespace {

constexpr unsigned long long kMiB = 1ULL << 20U;

// What listing every cell of the largest compiled capacity takes: `per_cell`
// bytes per cell besides its three coordinates' digits.
constexpr int decimal_digits(int v) {
  int d = 1;
  for (; v >= 10; v /= 10) ++d;
  return d;
}
constexpr unsigned long long every_cell_bytes(unsigned long long per_cell) {
  unsigned long long most = 0;
  for_each_capacity([&most, per_cell](auto shape) {
    const unsigned long long cells = static_cast<unsigned long long>(shape.x) * static_cast<unsigned long long>(shape.y) *
                                     static_cast<unsigned long long>(shape.z);
    const unsigned long long digits = static_cast<unsigned long long>(decimal_digits(shape.x - 1)) +
                                      static_cast<unsigned long long>(decimal_digits(shape.y - 1)) +
                                      static_cast<unsigned long long>(decimal_digits(shape.z - 1));
    if (cells * (digits + per_cell) > most) most = cells * (digits + per_cell);
  });
  return most;
}
// An octree with a leaf per cell of the largest capacity, the cells anywhere
// in key space (one more node per axis and level than when aligned):
// `per_inner` bytes per inner node, `per_leaf` per leaf.
constexpr unsigned long long octree_bytes(unsigned long long per_inner, unsigned long long per_leaf) {
  unsigned long long most = 0;
  for_each_capacity([&most, per_inner, per_leaf](auto shape) {
    unsigned long long inner = 0;
    for (unsigned level = 1; level <= 16U; ++level) {
      const unsigned long long side = 1ULL << level;
      inner += ((static_cast<unsigned long long>(shape.x) + side - 1U) / side + 1U) *
               ((static_cast<unsigned long long>(shape.y) + side - 1U) / side + 1U) *
               ((static_cast<unsigned long long>(shape.z) + side - 1U) / side + 1U);
    }
    const unsigned long long cells = static_cast<unsigned long long>(shape.x) * static_cast<unsigned long long>(shape.y) *
                                     static_cast<unsigned long long>(shape.z);
    if (inner * per_inner + cells * per_leaf > most) most = inner * per_inner + cells * per_leaf;
  });
  return most;
}

struct InputLimit {
  unsigned long long bytes;
  const char* name;
};
// Indexed by InputKind.
constexpr InputLimit kInputLimits[] = {
    {2048 * kMiB, "scenario JSON"}, {1536 * kMiB, "Moving AI map"}, {64 * kMiB, "Moving AI scenario file"},
    {256 * kMiB, "OctoMap file"},   {1024 * kMiB, "OctoMap file"},  {16 * kMiB, "input file"},
};
static_assert(sizeof kInputLimits / sizeof kInputLimits[0] == static_cast<std::size_t>(InputKind::kOther) + 1U,
              "one limit per InputKind");
// scenario_to_json's cells: "[x, y, z]" and ", " (8 bytes besides the digits).
static_assert(every_cell_bytes(8) + kMiB <= kInputLimits[0].bytes, "scenario JSON cap below the largest capacity");
// "x y z\r\n" (4 bytes besides the digits).
static_assert(every_cell_bytes(4) + kMiB <= kInputLimits[1].bytes, "Moving AI map cap below the largest capacity");
// .bt: 2 bytes of child bits per inner node; .ot: a float and a child byte per node.
static_assert(octree_bytes(2, 0) + kMiB <= kInputLimits[3].bytes, ".bt cap below the largest capacity");
static_assert(octree_bytes(5, 5) + kMiB <= kInputLimits[4].bytes, ".ot cap below the largest capacity");

const InputLimit& limit_of(InputKind kind) { return kInputLimits[static_cast<int>(kind)]; }

std::string too_large(const std::string& path, InputKind kind) {
  return path + ": " + limit_of(kind).name + " larger than " + std::to_string(limit_of(kind).bytes / kMiB) +
         " MiB; refused";
}

// Why a file of this mode is not read, or "" for a regular file.
const char* not_regular(mode_t mode) {
  if (S_ISREG(mode)) return "";
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

}  // namespace

InputKind input_kind(const std::string& path) {
  if (has_suffix(path, ".3dscen")) return InputKind::kMovingAiScen;
  if (has_suffix(path, ".3dmap")) return InputKind::kMovingAiMap;
  if (has_suffix(path, ".bt")) return InputKind::kOctomapBinary;
  if (has_suffix(path, ".ot")) return InputKind::kOctomapFull;
  return InputKind::kOther;
}

unsigned long long max_input_bytes(InputKind kind) { return limit_of(kind).bytes; }

const char* input_kind_name(InputKind kind) { return limit_of(kind).name; }

InputFile::~InputFile() {
  if (fd_ >= 0) (void)::close(fd_);
}

std::string InputFile::open(const std::string& path, InputKind kind) {
  if (fd_ >= 0) (void)::close(fd_);
  fd_ = -1;
  path_ = path;
  kind_ = kind;
  cap_ = max_input_bytes(kind);
  done_ = 0;
  error_.clear();
  // stat first: a device is refused without being opened (opening some has
  // effects), and O_NONBLOCK keeps a FIFO swapped in meanwhile from blocking
  // the open; fstat then decides on what was really opened.
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return "cannot open " + path + ": " + std::strerror(errno);
  const char* why = not_regular(st.st_mode);
  if (*why != '\0') return path + " is " + why + ", not a regular file; refused";
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) return "cannot open " + path + ": " + std::strerror(errno);
  if (::fstat(fd, &st) != 0 || *(why = not_regular(st.st_mode)) != '\0') {
    (void)::close(fd);
    return path + " is " + (*why != '\0' ? why : "not readable") + ", not a regular file; refused";
  }
  if (static_cast<unsigned long long>(st.st_size) > cap_) {
    (void)::close(fd);
    return too_large(path, kind);
  }
  fd_ = fd;
  size_ = static_cast<unsigned long long>(st.st_size);
  return {};
}

std::size_t InputFile::read(char* buf, std::size_t n) {
  if (fd_ < 0 || !error_.empty() || n == 0U) return 0;
  ssize_t got = 0;
  do {
    got = ::read(fd_, buf, n);
  } while (got < 0 && errno == EINTR);
  if (got < 0) {
    error_ = "cannot read " + path_ + ": " + std::strerror(errno);
    return 0;
  }
  done_ += static_cast<unsigned long long>(got);
  if (done_ > cap_) {  // it grew while being read
    error_ = too_large(path_, kind_);
    return 0;
  }
  return static_cast<std::size_t>(got);
}

std::string read_text_file(const std::string& path, InputKind kind, std::string& out) {
  InputFile in;
  std::string e = in.open(path, kind);
  if (!e.empty()) return e;
  try {
    std::string text(static_cast<std::size_t>(in.size()), '\0');
    std::size_t got = 0;
    while (got < text.size()) {
      const std::size_t n = in.read(&text[got], text.size() - got);
      if (n == 0U) break;
      got += n;
    }
    text.resize(got);
    // A file that grew after the open is read on to its end (or its cap).
    char more[4096];
    for (std::size_t n = 0; got == in.size() && (n = in.read(more, sizeof more)) > 0U;) text.append(more, n);
    if (!in.error().empty()) return in.error();
    out = std::move(text);
    return {};
  } catch (const std::bad_alloc&) {
    return path + ": not enough memory to read its " + std::to_string(in.size() / kMiB) + " MiB";
  }
}

std::string read_text_file(const std::string& path, std::string& out) {
  return read_text_file(path, input_kind(path), out);
}

std::string load_movingai_map(const std::string& map_path, Scenario& out) {
  try {
    return read_3dmap(map_path, out);
  } catch (const std::exception& ex) {
    return map_path + ": cannot be read: " + ex.what();
  }
}

std::string load_movingai_rows(const std::string& scen_path, const std::string& map_path, const int extent[3],
                               std::vector<MovingAiRow>& rows) {
  try {
    return read_rows(scen_path, map_path, extent, rows);
  } catch (const std::exception& ex) {
    return scen_path + ": cannot be read: " + ex.what();
  }
}

std::string parse_movingai_map(const std::string& text, const std::string& map_path, Scenario& out) {
  try {
    return parse_3dmap(text, map_path, out);
  } catch (const std::exception& ex) {
    return map_path + ": cannot be read: " + ex.what();
  }
}

std::string parse_movingai_rows(const std::string& text, const std::string& scen_path, const std::string& map_path,
                                const int extent[3], std::vector<MovingAiRow>& rows) {
  try {
    return parse_rows(text, scen_path, map_path, extent, rows);
  } catch (const std::exception& ex) {
    return scen_path + ": cannot be read: " + ex.what();
  }
}

std::string load_scenario_file(const std::string& path, Scenario& out) {
  try {
    const MapKind kind = map_kind(path);
    if (kind == MapKind::kMovingAi) return read_3dmap(path, out);
    if (kind == MapKind::kOctomap) return load_octomap(path, OctomapOptions{}, out);
    return load_scenario_json(path, out);
  } catch (const std::exception& ex) {
    return path + ": cannot be read: " + ex.what();
  }
}

std::string load_movingai(const std::string& map_path, const std::string& scen_path, int index, Scenario& out,
                          double* optimal_length) {
  try {
    if (index < 0) return "scenario index must be 0 or more";
    Scenario s;
    std::string e = read_3dmap(map_path, s);
    if (!e.empty()) return e;
    std::vector<MovingAiRow> rows;
    if (!(e = read_rows(scen_path, map_path, s.extent, rows)).empty()) return e;
    if (static_cast<std::size_t>(index) >= rows.size()) {
      return scen_path + ": has no row " + std::to_string(index) + " (rows: " + std::to_string(rows.size()) + ")";
    }
    const MovingAiRow& r = rows[static_cast<std::size_t>(index)];
    s.start = r.start;
    s.goal = r.goal;
    s.name += "#" + std::to_string(index);
    if (optimal_length != nullptr) *optimal_length = r.optimal;
    out = std::move(s);
    return {};
  } catch (const std::exception& ex) {
    return "Moving AI scenario cannot be read: " + std::string(ex.what());
  }
}

Scenario scenario_from_environment(const mpso::EnvironmentSpec& env) {
  Scenario s;
  s.name = env.name;
  s.extent[0] = env.extent.x;
  s.extent[1] = env.extent.y;
  s.extent[2] = env.extent.z;
  s.start = env.start;
  s.goal = env.goal;
  s.boxes.assign(env.boxes, env.boxes + env.box_count);
  return s;
}

}  // namespace mpso_host
