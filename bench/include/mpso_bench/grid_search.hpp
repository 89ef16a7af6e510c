// Exact grid references for the benchmark: A* on the 26-connected grid and
// Theta* (any-angle), both deciding every move and every line of sight with the
// core's exact segment test (mpso::segment_free between cell centres on the
// 1/256 lattice). A 26-connected move is allowed iff that segment is free,
// which is the Moving AI "no corner cutting" rule: the segment between two
// neighbouring centres touches exactly the cells of the move's bounding box.
//
// Host code: nodes live in growable arrays and an open-addressing hash map
// keyed by the cell index, so memory grows with the cells the search touches,
// not with the grid (the Moving AI A1 map has 89 M cells). Every structure's
// peak size is counted in GridSearchResult::peak_bytes.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <queue>
#include <vector>

#include "mpso/cell.hpp"
#include "mpso/lattice.hpp"
#include "mpso/segment.hpp"

namespace mpso_bench {

struct GridSearchResult {
  bool found = false;
  double length = 0.0;               // sum of Euclidean segment lengths between cell centres
  std::vector<mpso::Cell> path;      // start .. goal, cell centres (Theta*: only the turning points)
  std::uint64_t expansions = 0;      // nodes taken off the open list
  std::uint64_t segment_checks = 0;  // calls of the exact segment test
  std::size_t peak_bytes = 0;        // peak bytes of the search's own structures
};

namespace detail {

inline mpso::LatticePoint centre_lattice(const mpso::Cell& c) {
  return mpso::LatticePoint{c.x * mpso::kLatticeScale, c.y * mpso::kLatticeScale, c.z * mpso::kLatticeScale};
}

inline double euclid(const mpso::Cell& a, const mpso::Cell& b) {
  const double dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// 3D octile distance: the 26-connected grid length without obstacles.
inline double octile(const mpso::Cell& a, const mpso::Cell& b) {
  int d[3] = {std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)};
  std::sort(d, d + 3);  // d[0] <= d[1] <= d[2]
  return std::sqrt(3.0) * d[0] + std::sqrt(2.0) * (d[1] - d[0]) + (d[2] - d[1]);
}

// Node store: one record per touched cell, found through a linear-probing
// hash table of node ids (load factor <= 1/2).
class NodeStore {
 public:
  struct Node {
    std::uint64_t key;     // linear cell index
    mpso::Cell cell;
    std::uint32_t parent;  // node id
    double g;
    bool closed;
  };
  static constexpr std::uint32_t kNone = UINT32_MAX;

  NodeStore() { table_.assign(1U << 12U, kNone); }

  // Id of the node for `key`, creating it (g = +inf) when new.
  std::uint32_t get(std::uint64_t key, const mpso::Cell& c) {
    if (2 * (nodes_.size() + 1) > table_.size()) grow();
    std::size_t mask = table_.size() - 1;
    std::size_t h = hash(key) & mask;
    while (table_[h] != kNone) {
      if (nodes_[table_[h]].key == key) return table_[h];
      h = (h + 1) & mask;
    }
    const auto id = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back(Node{key, c, kNone, INFINITY, false});
    table_[h] = id;
    return id;
  }
  Node& operator[](std::uint32_t id) { return nodes_[id]; }
  std::size_t bytes() const { return nodes_.capacity() * sizeof(Node) + table_.capacity() * sizeof(std::uint32_t); }

 private:
  static std::size_t hash(std::uint64_t k) {
    k ^= k >> 33U;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33U;
    return static_cast<std::size_t>(k);
  }
  void grow() {
    std::vector<std::uint32_t> bigger(table_.size() * 2, kNone);
    const std::size_t mask = bigger.size() - 1;
    for (std::uint32_t id = 0; id < nodes_.size(); ++id) {
      std::size_t h = hash(nodes_[id].key) & mask;
      while (bigger[h] != kNone) h = (h + 1) & mask;
      bigger[h] = id;
    }
    table_.swap(bigger);
  }
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> table_;
};

struct OpenEntry {
  double f;
  double g;
  std::uint32_t id;
};
// Min-heap on f; ties go to the larger g (deeper node), then the lower id (deterministic).
struct OpenOrder {
  bool operator()(const OpenEntry& a, const OpenEntry& b) const {
    if (a.f != b.f) return a.f > b.f;
    if (a.g != b.g) return a.g < b.g;
    return a.id > b.id;
  }
};

template <class Grid>
std::uint64_t linear(const Grid& grid, const mpso::Cell& c) {
  const mpso::Cell e = grid.extent();
  return (static_cast<std::uint64_t>(c.z) * static_cast<std::uint64_t>(e.y) + static_cast<std::uint64_t>(c.y)) *
             static_cast<std::uint64_t>(e.x) +
         static_cast<std::uint64_t>(c.x);
}

// A* (theta = false) or Theta* (theta = true) from start to goal.
template <class Grid>
GridSearchResult search(const Grid& grid, const mpso::Cell& start, const mpso::Cell& goal, bool theta) {
  GridSearchResult r;
  if (grid.blocked(start) || grid.blocked(goal)) return r;
  NodeStore nodes;
  std::vector<OpenEntry> heap_storage;
  heap_storage.reserve(1024);
  std::priority_queue<OpenEntry, std::vector<OpenEntry>, OpenOrder> open(OpenOrder{}, std::move(heap_storage));
  std::size_t open_peak = 0;
  const auto h = [&](const mpso::Cell& c) { return theta ? euclid(c, goal) : octile(c, goal); };
  const auto free_between = [&](const mpso::Cell& a, const mpso::Cell& b) {
    ++r.segment_checks;
    return mpso::segment_free(grid, centre_lattice(a), centre_lattice(b));
  };

  const std::uint32_t s = nodes.get(linear(grid, start), start);
  nodes[s].g = 0.0;
  nodes[s].parent = s;
  open.push(OpenEntry{h(start), 0.0, s});
  const std::uint64_t goal_key = linear(grid, goal);
  std::uint32_t goal_id = NodeStore::kNone;

  while (!open.empty()) {
    open_peak = std::max(open_peak, open.size());
    const OpenEntry top = open.top();
    open.pop();
    if (nodes[top.id].closed || top.g > nodes[top.id].g) continue;  // stale entry
    nodes[top.id].closed = true;
    ++r.expansions;
    const mpso::Cell c = nodes[top.id].cell;
    if (nodes[top.id].key == goal_key) {
      goal_id = top.id;
      break;
    }
    const double gc = nodes[top.id].g;
    const std::uint32_t pc = nodes[top.id].parent;
    const mpso::Cell pcell = nodes[pc].cell;
    const double gp = nodes[pc].g;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0 && dz == 0) continue;
          const mpso::Cell n{c.x + dx, c.y + dy, c.z + dz};
          if (grid.blocked(n)) continue;  // cheap pre-test: a blocked end cell always blocks the segment
          const std::uint32_t id = nodes.get(linear(grid, n), n);
          if (nodes[id].closed) continue;
          double cand = 0.0;
          std::uint32_t parent = top.id;
          // Theta*: a line of sight from c's parent wins outright (g(c) = g(pc) + |pc c|,
          // so by the triangle inequality it is never longer), and then the move c-n
          // need not be tested.
          if (theta && pc != top.id && free_between(pcell, n)) {
            cand = gp + euclid(pcell, n);
            parent = pc;
          } else {
            if (!free_between(c, n)) continue;
            cand = gc + euclid(c, n);
          }
          if (cand < nodes[id].g) {
            nodes[id].g = cand;
            nodes[id].parent = parent;
            open.push(OpenEntry{cand + h(n), cand, id});
          }
        }
  }
  // Heap storage: the priority queue keeps its vector; count its peak.
  r.peak_bytes = nodes.bytes() + open_peak * sizeof(OpenEntry);
  if (goal_id == NodeStore::kNone) return r;
  r.found = true;
  r.length = nodes[goal_id].g;
  for (std::uint32_t id = goal_id;; id = nodes[id].parent) {
    r.path.push_back(nodes[id].cell);
    if (nodes[id].parent == id) break;
  }
  std::reverse(r.path.begin(), r.path.end());
  // Re-sum the length along the path in one fixed order.
  double len = 0.0;
  for (std::size_t i = 1; i < r.path.size(); ++i) len += euclid(r.path[i - 1], r.path[i]);
  r.length = len;
  return r;
}

}  // namespace detail

template <class Grid>
GridSearchResult astar(const Grid& grid, const mpso::Cell& start, const mpso::Cell& goal) {
  return detail::search(grid, start, goal, false);
}

template <class Grid>
GridSearchResult theta_star(const Grid& grid, const mpso::Cell& start, const mpso::Cell& goal) {
  return detail::search(grid, start, goal, true);
}

}  // namespace mpso_bench
