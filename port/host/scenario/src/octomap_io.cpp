// OctoMap octrees in and out (octomap.hpp has the cell and metre conventions).
//
// OctoMap's own readers trust their input: a truncated .bt makes
// readBinaryNode() branch on bytes it never read, a forged header recurses
// past the deepest level, and every failure is reported on std::cerr or
// stderr. So the file is walked here first, exactly as OctoMap will walk it
// (header tokens as AbstractOcTree::readHeader reads them, then the node
// encoding of readBinaryNode() / readNodesRecurs()), and only a file that has
// the announced number of nodes, no inner node below depth 15 and no byte
// left over is handed to OcTree::readBinaryData() / readData(), with std::cerr
// captured while it runs.
#include "mpso_host/octomap.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <octomap/OcTree.h>

namespace mpso_host {
namespace {

constexpr int kTreeDepth = 16;                 // every OcTree: keys of 16 bits per axis
constexpr int kKeyOrigin = 32768;              // octomap's tree_max_val: key of the voxel [0, res) on an axis
constexpr int kKeyCount = 2 * kKeyOrigin;      // keys per axis
constexpr const char* kBinaryFirstLine = "# Octomap OcTree binary file";
constexpr const char* kFullFirstLine = "# Octomap OcTree file";

// OctoMap reports on std::cerr; while it works on our data, that goes into a
// string instead, so the user only ever sees our one line.
class CerrCapture {
 public:
  CerrCapture() : old_(std::cerr.rdbuf(sink_.rdbuf())) {}
  ~CerrCapture() { std::cerr.rdbuf(old_); }
  CerrCapture(const CerrCapture&) = delete;
  CerrCapture& operator=(const CerrCapture&) = delete;
  CerrCapture(CerrCapture&&) = delete;
  CerrCapture& operator=(CerrCapture&&) = delete;

 private:
  std::ostringstream sink_;
  std::streambuf* old_;
};

std::string number(double v) {
  char buf[40];
  (void)std::snprintf(buf, sizeof buf, "%.9g", v);  // 40 bytes hold any %.9g
  return buf;
}

// The shortest text that strtod() reads back to the same double.
std::string exact_number(double v) {
  char buf[40];
  for (int digits = 1; digits <= 17; ++digits) {
    (void)std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

std::string point_text(const double p[3]) {
  return "(" + number(p[0]) + ", " + number(p[1]) + ", " + number(p[2]) + ") m";
}

// --- the file's header ----------------------------------------------------------

struct Header {
  bool binary = true;
  std::string id;
  unsigned long long size = 0;  // nodes
  double resolution = 0.0;
  std::size_t data_offset = 0;
};

bool starts_with(const std::string& s, const char* head) { return s.compare(0, std::strlen(head), head) == 0; }

std::size_t end_of_line(const std::string& s, std::size_t pos) {
  const std::size_t nl = s.find('\n', pos);
  return nl == std::string::npos ? s.size() : nl + 1;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

std::string next_token(const std::string& s, std::size_t& pos) {
  while (pos < s.size() && is_space(s[pos])) ++pos;
  const std::size_t begin = pos;
  while (pos < s.size() && !is_space(s[pos])) ++pos;
  return s.substr(begin, pos - begin);
}

// The header as AbstractOcTree::readHeader reads it: whitespace-separated
// tokens, "#" comments to the end of the line, "id", "size", "res", and
// "data" ending the header at the end of its line. Unknown keywords are
// skipped to the end of their line, as OctoMap does.
std::string read_header(const std::string& b, Header& h) {
  if (b.empty()) return "empty file, not an OctoMap octree";
  if (starts_with(b, kBinaryFirstLine)) {
    h.binary = true;
  } else if (starts_with(b, kFullFirstLine)) {
    h.binary = false;
  } else {
    return std::string("not an OctoMap octree: the first line is neither \"") + kBinaryFirstLine + "\" (.bt) nor \"" +
           kFullFirstLine + "\" (.ot)";
  }
  std::size_t pos = end_of_line(b, 0);
  bool have_res = false, have_size = false;
  for (;;) {
    const std::size_t token_start = pos;
    const std::string token = next_token(b, pos);
    if (token.empty()) return "the octree header has no \"data\" line (truncated file?)";
    if (token == "data") {
      h.data_offset = end_of_line(b, pos);
      break;
    }
    if (token[0] == '#') {
      pos = end_of_line(b, token_start);
    } else if (token == "id") {
      h.id = next_token(b, pos);
    } else if (token == "res") {
      const std::string v = next_token(b, pos);
      char* end = nullptr;
      h.resolution = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !std::isfinite(h.resolution) || !(h.resolution > 0.0)) {
        return "the octree header's resolution \"" + v + "\" is not a positive number";
      }
      have_res = true;
    } else if (token == "size") {
      const std::string v = next_token(b, pos);
      if (v.empty() || v.size() > 12 || v.find_first_not_of("0123456789") != std::string::npos) {
        return "the octree header's size \"" + v + "\" is not a node count";
      }
      h.size = std::strtoull(v.c_str(), nullptr, 10);
      have_size = true;
    } else {
      pos = end_of_line(b, pos);
    }
  }
  if (h.id.empty()) return "the octree header has no \"id\"";
  if (!have_res) return "the octree header has no \"res\"";
  if (!have_size) return "the octree header has no \"size\"";
  // A .bt holds occupancy only, whatever tree wrote it; a .ot holds each
  // node's data, whose layout only an OcTree is known to have.
  if (!h.binary && h.id != "OcTree") return "a .ot file of \"" + h.id + "\" cannot be read (OcTree only)";
  if (h.size == 0) return "the octree is empty: it has no known voxels";
  return {};
}

// --- the node encoding ---------------------------------------------------------

struct Walk {
  int depth;
  unsigned children;  // .bt: two bits per child; .ot: one bit per child
  int next;           // next child to look at
};

// readBinaryNode(): two bytes per node read, two bits per child (00 none,
// 10 free leaf, 01 occupied leaf, 11 a node read next, depth first).
std::string scan_binary(const std::string& b, std::size_t pos, unsigned long long& nodes, std::size_t& end) {
  std::vector<Walk> stack;
  const auto read_node = [&](int depth) -> bool {
    if (b.size() - pos < 2U) return false;
    const unsigned bits = static_cast<unsigned char>(b[pos]) | (static_cast<unsigned>(static_cast<unsigned char>(b[pos + 1])) << 8U);
    pos += 2;
    for (int i = 0; i < 8; ++i) nodes += ((bits >> (2U * static_cast<unsigned>(i))) & 3U) != 0U ? 1U : 0U;
    stack.push_back(Walk{depth, bits, 0});
    return true;
  };
  nodes = 1;
  if (!read_node(0)) return "the tree data ends before its first node (truncated file)";
  while (!stack.empty()) {
    Walk& top = stack.back();
    int i = top.next;
    while (i < 8 && ((top.children >> (2U * static_cast<unsigned>(i))) & 3U) != 3U) ++i;
    if (i == 8) {
      stack.pop_back();
      continue;
    }
    top.next = i + 1;
    const int depth = top.depth + 1;
    if (depth >= kTreeDepth) return "the tree data has a node below the deepest level (" + std::to_string(kTreeDepth) + ")";
    if (!read_node(depth)) {
      return "the tree data ends after " + std::to_string(nodes) + " nodes (truncated file)";
    }
  }
  end = pos;
  return {};
}

// readNodesRecurs(): per node its value (a float: log-odds), then one byte
// with a bit per child; children follow depth first.
std::string scan_full(const std::string& b, std::size_t pos, unsigned long long& nodes, std::size_t& end) {
  constexpr std::size_t kNodeBytes = sizeof(float) + 1U;
  std::vector<Walk> stack;
  const auto read_node = [&](int depth) -> std::string {
    if (b.size() - pos < kNodeBytes) {
      return "the tree data ends after " + std::to_string(nodes) + " nodes (truncated file)";
    }
    float value = 0.0F;
    std::memcpy(&value, b.data() + pos, sizeof value);
    if (!std::isfinite(value)) return "node " + std::to_string(nodes) + " has a log-odds that is not a finite number";
    const unsigned bits = static_cast<unsigned char>(b[pos + sizeof(float)]);
    pos += kNodeBytes;
    ++nodes;
    if (bits != 0U && depth >= kTreeDepth) {
      return "the tree data has a node below the deepest level (" + std::to_string(kTreeDepth) + ")";
    }
    stack.push_back(Walk{depth, bits, 0});
    return {};
  };
  nodes = 0;
  std::string e = read_node(0);
  if (!e.empty()) return e;
  while (!stack.empty()) {
    Walk& top = stack.back();
    int i = top.next;
    while (i < 8 && ((top.children >> static_cast<unsigned>(i)) & 1U) == 0U) ++i;
    if (i == 8) {
      stack.pop_back();
      continue;
    }
    top.next = i + 1;
    if (!(e = read_node(top.depth + 1)).empty()) return e;
  }
  end = pos;
  return {};
}

// --- cells -------------------------------------------------------------------------

// One bit per cell of a box, x fastest, so a run along x is a run of bits
// and boxes are set, cleared and tested a word at a time (a map's box may
// hold 10^8 cells). Also a grid for fill_grid().
class Bits {
 public:
  static constexpr std::size_t kNone = ~std::size_t{0};

  mpso::Status reset(int nx, int ny, int nz) {
    n_[0] = nx;
    n_[1] = ny;
    n_[2] = nz;
    const std::size_t cells = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny) * static_cast<std::size_t>(nz);
    cells_ = cells;
    words_.assign((cells + 63U) / 64U, 0U);
    return mpso::Status::kOk;
  }
  void set_all() {
    if (cells_ > 0U) put_range(0U, cells_ - 1U, true);
  }
  int n(int axis) const { return n_[axis]; }
  std::size_t index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * static_cast<std::size_t>(n_[1]) + static_cast<std::size_t>(y)) *
               static_cast<std::size_t>(n_[0]) +
           static_cast<std::size_t>(x);
  }
  bool get(int x, int y, int z) const {
    const std::size_t i = index(x, y, z);
    return ((words_[i >> 6U] >> (i & 63U)) & 1U) != 0U;
  }
  void set(const mpso::Cell& c) { put_range(index(c.x, c.y, c.z), index(c.x, c.y, c.z), true); }
  void fill_box(const mpso::CellBox& b, bool v = true) {
    for (int z = b.min.z; z <= b.max.z; ++z)
      for (int y = b.min.y; y <= b.max.y; ++y) put_range(index(b.min.x, y, z), index(b.max.x, y, z), v);
  }
  // Are the bits first..last (inclusive) all set?
  bool all_set(std::size_t first, std::size_t last) const {
    for (std::size_t w = first >> 6U; w <= last >> 6U; ++w) {
      const std::uint64_t m = mask(w, first, last);
      if ((words_[w] & m) != m) return false;
    }
    return true;
  }
  // The first set bit at or after `from`, or kNone.
  std::size_t next_set(std::size_t from) const {
    for (std::size_t w = from >> 6U; w < words_.size(); ++w) {
      std::uint64_t bits = words_[w];
      if (w == from >> 6U) bits &= ~std::uint64_t{0} << (from & 63U);
      if (bits != 0U) {
        std::size_t i = w * 64U;
        while ((bits & 1U) == 0U) {
          bits >>= 1U;
          ++i;
        }
        return i < cells_ ? i : kNone;
      }
    }
    return kNone;
  }

 private:
  // The bits of word w that lie in first..last.
  static std::uint64_t mask(std::size_t w, std::size_t first, std::size_t last) {
    std::uint64_t m = ~std::uint64_t{0};
    if (w == first >> 6U) m &= ~std::uint64_t{0} << (first & 63U);
    if (w == last >> 6U) m &= ~std::uint64_t{0} >> (63U - (last & 63U));
    return m;
  }
  void put_range(std::size_t first, std::size_t last, bool v) {
    for (std::size_t w = first >> 6U; w <= last >> 6U; ++w) {
      const std::uint64_t m = mask(w, first, last);
      if (v) words_[w] |= m;
      else words_[w] &= ~m;
    }
  }
  int n_[3] = {0, 0, 0};
  std::size_t cells_ = 0;
  std::vector<std::uint64_t> words_;
};

// The set cells as few boxes as a greedy sweep finds (from the first set
// cell: its longest run along x, then as many such rows along y, then as many
// such layers along z); a lone cell goes into `cells`. The bits are consumed.
void to_boxes(Bits& bits, std::vector<mpso::CellBox>& boxes, std::vector<mpso::Cell>& cells) {
  const int nx = bits.n(0), ny = bits.n(1), nz = bits.n(2);
  const auto row_set = [&](int x0, int x1, int y, int z) { return bits.all_set(bits.index(x0, y, z), bits.index(x1, y, z)); };
  for (std::size_t i = bits.next_set(0U); i != Bits::kNone; i = bits.next_set(i)) {
    const std::size_t row = i / static_cast<std::size_t>(nx);
    const int x = static_cast<int>(i % static_cast<std::size_t>(nx));
    const int y = static_cast<int>(row % static_cast<std::size_t>(ny));
    const int z = static_cast<int>(row / static_cast<std::size_t>(ny));
    int x1 = x, y1 = y, z1 = z;
    while (x1 + 1 < nx && bits.get(x1 + 1, y, z)) ++x1;
    while (y1 + 1 < ny && row_set(x, x1, y1 + 1, z)) ++y1;
    for (;;) {
      if (z1 + 1 >= nz) break;
      bool layer = true;
      for (int yy = y; yy <= y1 && layer; ++yy) layer = row_set(x, x1, yy, z1 + 1);
      if (!layer) break;
      ++z1;
    }
    const mpso::CellBox b{{x, y, z}, {x1, y1, z1}};
    bits.fill_box(b, false);
    if (x1 == x && y1 == y && z1 == z) cells.push_back(b.min);
    else boxes.push_back(b);
  }
}

// Inclusive key ranges of the grid's box.
struct KeyBox {
  int lo[3] = {0, 0, 0};
  int hi[3] = {-1, -1, -1};
};

std::string box_text(const octomap::OcTree& t, const KeyBox& k) {
  const double r = t.getResolution();
  std::string s;
  const char* axis = "xyz";
  for (int a = 0; a < 3; ++a) {
    if (a != 0) s += ", ";
    s += axis[a];
    s += " [" + number((k.lo[a] - kKeyOrigin) * r) + ", " + number((k.hi[a] + 1 - kKeyOrigin) * r) + "]";
  }
  return s + " m";
}

// The cell of the voxel holding `p`, by the tree's own coordToKey.
std::string to_cell(const octomap::OcTree& t, const KeyBox& k, const double p[3], const char* what, mpso::Cell& out) {
  int c[3] = {0, 0, 0};
  for (int a = 0; a < 3; ++a) {
    if (!std::isfinite(p[a])) return std::string(what) + " " + point_text(p) + " is not a finite point";
    octomap::key_type key = 0;
    // coordToKeyChecked() converts to int before it checks: keep it in range.
    const bool ok = std::fabs(p[a] / t.getResolution()) < static_cast<double>(kKeyCount) && t.coordToKeyChecked(p[a], key);
    c[a] = static_cast<int>(key) - k.lo[a];
    if (!ok || c[a] < 0 || static_cast<int>(key) > k.hi[a]) {
      return std::string(what) + " " + point_text(p) + " is outside the map's box: " + box_text(t, k);
    }
  }
  out = mpso::Cell{c[0], c[1], c[2]};
  return {};
}

// The voxels whose centres lie in [min, max] metres on each axis.
std::string bbox_keys(const octomap::OcTree& t, const OctomapOptions& opt, KeyBox& k) {
  const double r = t.getResolution();
  for (int a = 0; a < 3; ++a) {
    const double lo = opt.bbox_min_m[a], hi = opt.bbox_max_m[a];
    if (!std::isfinite(lo) || !std::isfinite(hi)) return "the box is not finite";
    // Voxel i (key i + 32768) has its centre at (i + 0.5) r.
    const double first = std::ceil(lo / r - 0.5), last = std::floor(hi / r - 0.5);
    if (first > last) return "the box holds no voxel centre on the " + std::string(1, "xyz"[a]) + " axis";
    if (first < -kKeyOrigin || last >= kKeyOrigin) {
      return "the box reaches beyond the octree's range of +-" + number(kKeyOrigin * r) + " m";
    }
    k.lo[a] = static_cast<int>(first) + kKeyOrigin;
    k.hi[a] = static_cast<int>(last) + kKeyOrigin;
  }
  return {};
}

std::string base_name(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string parse_into(const std::string& b, const std::string& name, const OctomapOptions& opt, Scenario& out) {
  Header h;
  std::string e = read_header(b, h);
  if (!e.empty()) return e;
  unsigned long long nodes = 0;
  std::size_t end = 0;
  e = h.binary ? scan_binary(b, h.data_offset, nodes, end) : scan_full(b, h.data_offset, nodes, end);
  if (!e.empty()) return e;
  if (nodes != h.size) {
    return "the octree header announces " + std::to_string(h.size) + " nodes but the data holds " + std::to_string(nodes);
  }
  if (end != b.size()) return std::to_string(b.size() - end) + " bytes follow the tree data: not one octree";

  octomap::OcTree tree(h.resolution);
  {
    const CerrCapture quiet;
    std::istringstream data(b.substr(h.data_offset));
    if (h.binary) tree.readBinaryData(data);
    else tree.readData(data);
    if (!data || tree.size() != h.size) return "OctoMap could not read the tree data";
  }

  // The box: given, or the bounding box of every leaf (a leaf at depth d is a
  // cube of 2^(16 - d) voxels per side starting at its index key).
  KeyBox k;
  if (opt.has_bbox) {
    if (!(e = bbox_keys(tree, opt, k)).empty()) return e;
  } else {
    for (int a = 0; a < 3; ++a) {
      k.lo[a] = kKeyCount;
      k.hi[a] = -1;
    }
    for (auto it = tree.begin_leafs(), stop = tree.end_leafs(); it != stop; ++it) {
      const octomap::OcTreeKey lo = it.getIndexKey();
      const int side = 1 << (kTreeDepth - static_cast<int>(it.getDepth()));
      for (int a = 0; a < 3; ++a) {
        k.lo[a] = std::min(k.lo[a], static_cast<int>(lo[static_cast<unsigned>(a)]));
        k.hi[a] = std::max(k.hi[a], static_cast<int>(lo[static_cast<unsigned>(a)]) + side - 1);
      }
    }
  }
  int ext[3] = {0, 0, 0};
  long long cells = 1;
  for (int a = 0; a < 3; ++a) {
    ext[a] = k.hi[a] - k.lo[a] + 1;
    cells *= ext[a];
  }
  const std::string dims = std::to_string(ext[0]) + " x " + std::to_string(ext[1]) + " x " + std::to_string(ext[2]);
  if (ext[0] > kMaxScenarioExtent || ext[1] > kMaxScenarioExtent || ext[2] > kMaxScenarioExtent ||
      cells > kMaxOctomapCells) {
    return "the map's box is " + dims + " voxels (" + box_text(tree, k) + "), more than " +
           std::to_string(kMaxScenarioExtent) + " per axis or " + std::to_string(kMaxOctomapCells) +
           " in all: choose a smaller box (--bbox)";
  }

  Bits occupied;
  (void)occupied.reset(ext[0], ext[1], ext[2]);
  if (!opt.unknown_free) occupied.set_all();
  bool known = false;
  for (auto it = tree.begin_leafs(), stop = tree.end_leafs(); it != stop; ++it) {
    const octomap::OcTreeKey lo = it.getIndexKey();
    const int side = 1 << (kTreeDepth - static_cast<int>(it.getDepth()));
    int c0[3], c1[3];
    bool inside = true;
    for (int a = 0; a < 3; ++a) {
      const int l = static_cast<int>(lo[static_cast<unsigned>(a)]);
      c0[a] = std::max(l, k.lo[a]) - k.lo[a];
      c1[a] = std::min(l + side - 1, k.hi[a]) - k.lo[a];
      inside = inside && c0[a] <= c1[a];
    }
    if (!inside) continue;
    known = true;
    occupied.fill_box(mpso::CellBox{{c0[0], c0[1], c0[2]}, {c1[0], c1[1], c1[2]}}, tree.isNodeOccupied(*it));
  }
  if (!known) return "no known voxel inside the box " + box_text(tree, k);

  Scenario s;
  s.name = name;
  for (int a = 0; a < 3; ++a) s.extent[a] = ext[a];
  s.frame.cell_size = h.resolution;
  for (int a = 0; a < 3; ++a) s.frame.map_offset_m[a] = tree.keyToCoord(static_cast<octomap::key_type>(k.lo[a]));
  if (opt.has_start && !(e = to_cell(tree, k, opt.start_m, "start", s.start)).empty()) return e;
  if (opt.has_goal && !(e = to_cell(tree, k, opt.goal_m, "goal", s.goal)).empty()) return e;
  to_boxes(occupied, s.boxes, s.cells);
  out = std::move(s);
  return {};
}

// Errors start with `label` (the file's path or name).
std::string parse_labelled(const std::string& bytes, const std::string& name, const std::string& label,
                           const OctomapOptions& opt, Scenario& out) {
  try {
    const std::string e = parse_into(bytes, name, opt, out);
    return e.empty() ? e : label + ": " + e;
  } catch (const std::exception& ex) {  // std::bad_alloc on a huge tree
    return label + ": the octree cannot be read: " + ex.what();
  }
}

}  // namespace

std::string parse_octomap(const std::string& bytes, const std::string& name, const OctomapOptions& opt,
                          Scenario& out) {
  return parse_labelled(bytes, name, name, opt, out);
}

std::string load_octomap(const std::string& path, const OctomapOptions& opt, Scenario& out) {
  try {
    // Regular files only, at most the format's cap (scenario.hpp's InputFile).
    std::string bytes;
    const std::string e =
        read_text_file(path, has_suffix(path, ".ot") ? InputKind::kOctomapFull : InputKind::kOctomapBinary, bytes);
    return e.empty() ? parse_labelled(bytes, base_name(path), path, opt, out) : e;
  } catch (const std::exception& ex) {
    return path + ": cannot be read: " + ex.what();
  }
}

std::string scenario_to_octomap(const Scenario& s, double resolution, std::string& bt_bytes) {
  try {
    if (!std::isfinite(resolution) || !(resolution > 0.0)) {
      return "resolution " + number(resolution) + " is not a positive number of metres";
    }
    long long cells = 1;
    for (int a = 0; a < 3; ++a) {
      if (s.extent[a] < 1 || s.extent[a] > kMaxScenarioExtent) return "the scenario's grid is not 1.." + std::to_string(kMaxScenarioExtent) + " per axis";
      cells *= s.extent[a];
    }
    if (cells > kMaxOctomapCells) {
      return "the scenario has " + std::to_string(cells) + " cells, more than the " + std::to_string(kMaxOctomapCells) +
             " an octree is written for";
    }
    Bits occupied;
    (void)fill_grid(s, occupied);
    octomap::OcTree tree(resolution);
    const CerrCapture quiet;
    const float occupied_value = tree.getClampingThresMaxLog(), free_value = tree.getClampingThresMinLog();
    for (int z = 0; z < s.extent[2]; ++z) {
      for (int y = 0; y < s.extent[1]; ++y)
        for (int x = 0; x < s.extent[0]; ++x) {
          const octomap::OcTreeKey key(static_cast<octomap::key_type>(x + kKeyOrigin),
                                       static_cast<octomap::key_type>(y + kKeyOrigin),
                                       static_cast<octomap::key_type>(z + kKeyOrigin));
          tree.setNodeValue(key, occupied.get(x, y, z) ? occupied_value : free_value, /*lazy_eval=*/true);
        }
      // Every 8 layers (aligned in key space: 32768 is) the cubes below are
      // complete; pruning them keeps the tree near its final size, not one
      // node per cell (250 MB for 512 x 512 x 20 cells otherwise). prune()
      // compares leaves only, so the inner values lazy_eval left stale do not matter.
      if ((z + 1) % 8 == 0) tree.prune();
    }
    tree.updateInnerOccupancy();
    tree.toMaxLikelihood();
    tree.prune();
    // AbstractOccupancyOcTree::writeBinaryConst()'s header, but with the
    // resolution in full: it prints 6 digits, and 0.1234567 would read back
    // as another resolution.
    std::ostringstream o;
    o << kBinaryFirstLine << "\n# (feel free to add / change comments, but leave the first line as it is!)\n#\n";
    o << "id " << tree.getTreeType() << "\nsize " << tree.size() << "\nres " << exact_number(resolution) << "\ndata\n";
    tree.writeBinaryData(o);
    if (!o) return "the octree could not be written";
    bt_bytes = o.str();
    return {};
  } catch (const std::exception& ex) {
    return std::string("the octree cannot be built: ") + ex.what();
  }
}

}  // namespace mpso_host
