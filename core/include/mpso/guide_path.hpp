// A guide route for the swarm (walls with small windows, dense cities): a
// breadth-first wave from the goal over free cells, kept in 2 bits per cell
// (distance mod 3 + 1, Lee's trick, so the route can be traced back without
// stored distances), then traced from the start and pulled straight by
// line-of-sight checks.
//
// Two kinds of wave: face moves only (6 neighbours, city-block distance) or
// every move of the 3x3x3 neighbourhood whose bounding box is free (26
// neighbours, the Moving AI no-corner-cutting rule, chessboard distance).
// Neither metric is Euclidean: the first overrates diagonal travel, the
// second underrates it, so around a building they often pick different
// sides; the planner traces both and lets the swarm keep the shorter.
//
// Bit-parallel: a layer is computed a row word at a time (32 cells along x)
// from the label and occupancy words of the 3x3 neighbouring rows, with
// shifts for the x moves; see grow(). The labels also mark "reached", and the
// cells carrying the current layer's label are the only ones that can reach
// an unlabelled cell (older cells with the same label, three layers back,
// have no unlabelled neighbours left), so no frontier plane is needed.
//
// Only words near the last layer are computed: a bit per row word marks the
// words the last layer labelled cells in ("active"); a layer marks their
// neighbouring words (same row +-1 word, the rows around) as candidates and
// computes each candidate once. Lists of the mark words that are not 0 (one
// for the active marks, one for the candidates) lead every loop of a layer,
// so a layer never scans the span between its words: two fronts at the two
// ends of the grid cost what their words cost. A word is computed in every
// layer whose front passes through it: once when the front travels along y
// or z (all 32 cells at a time), up to 32 times when it travels along x (one
// cell a layer); each of its cells is labelled once, so it is active in at
// most 32 layers.
//
// Memory: the caller's GuideScratch, two bit planes of the grid's capacity
// plus two bits per row word (1/16 of a plane) and the two lists, one index
// per mark word each (16 bits up to 2^21 row words, 256^3 included: 1/32 of
// a plane for both lists; else 32 bits, 1/16), and the box the last wave
// could label (guide_scratch.hpp).
//
// A bound (guide_bound.hpp) keeps a wave to the cells a route of a given
// length, or a tube around the segment from the goal to the start, can use:
// the same layers, over fewer words, so E below becomes the words of the
// bound's box (label_box()). Every word the bound withholds is one that
// would have been computed anyway: it costs one comparison more.
//
// Work (A = the words the last layer labelled cells in, E = the extent's row
// words, or the bound's box's): begin() clears the box the last wave could
// label (the scratch's `dirty`, all of it when that wave was left half
// grown). One grow() (one layer, one unit of work) visits at most 15 A mark and row
// words for a face wave (A active mark words, 7 A candidate marks, 7 A
// candidate words computed from the label and occupancy words of the rows
// around them), 67 A for 26 moves (A + 3 A + 9 A through the three
// separable dilations, 27 A candidate marks, 27 A words computed): work()
// counts them. A whole wave: the sum of A over its layers is at most 32 E,
// so at most 480 E visits (faces) or 2,144 E (26 moves), whatever the
// world's shape; as many layers as the start's distance from the goal.
//
// The route (trace_step()): one step per call, each a downhill choice (26
// cells and labels read) and one line-of-sight check from the anchor (at most
// 8 (ex + ey + ez + 5) cells read, segment_walk.hpp), so one call reads at
// most 26 + 8 (ex + ey + ez + 5) cells. A route of D steps (D = layers()) is
// walked once when its turns fit the caller's capacity, twice when they do
// not (the second walk spreads the kept turns): at most 2 (D + 1) calls, so
// at most 2 (D + 1) (26 + 8 (ex + ey + ez + 5)) cells for a whole trace, D
// at most the free cells (a line-of-sight check is as long as its leg).
#pragma once

#include <cstddef>
#include <cstdint>

#include "mpso/bit_plane.hpp"
#include "mpso/cell.hpp"
#include "mpso/guide_bound.hpp"
#include "mpso/guide_scratch.hpp"
#include "mpso/lattice.hpp"
#include "mpso/neighbours.hpp"
#include "mpso/segment.hpp"
#include "mpso/status.hpp"
#include "mpso/vec3.hpp"

namespace mpso {

// Where a route trace stands (GuideWave::trace_step), kept by the caller so
// that the walk can be cut into units of work. All zero bits by default (a
// static planner stays in .bss); begin_trace() sets it up.
struct GuideTrace {
  Cell start{0, 0, 0};
  Cell goal{0, 0, 0};
  Cell anchor{0, 0, 0};
  Cell here{0, 0, 0};
  Cell visible{0, 0, 0};
  std::uint32_t steps = 0;
  int seen = 0;
  int stored = 0;
  int turns = 0;   // in the second (spreading) walk: the route's turns
  int total = 0;   // when done: the route's turns, or -1 (the walk lost the wave)
  int points = 0;  // when done: the turning points stored, or -1
  bool count_only = false;
  bool second_walk = false;
  bool done = false;
};

enum class GuideMoves : std::uint8_t { kFaces, kAll };

template <class Grid>
class GuideWave {
  using Plane = typename Grid::Plane;
  using Word = typename Plane::Word;
  static constexpr int kWords = Plane::kWordsPerRow;
  static constexpr int kTop = Plane::kWordBits - 1;

 public:
  // Starts the wave at `goal`. With a `region` (clipped to the extent,
  // holding the goal), only its cells are labelled: a wave that stops
  // growing there proves nothing outside it. With a `bound`, only the cells
  // it allows (guide_bound.hpp): pruned() then says whether it withheld one.
  // The scratch is cleared where the last wave could have labelled cells
  // (all of it when a wave was left half grown).
  void begin(const Grid& grid, const Cell& goal, GuideScratch<Grid>& scratch, GuideMoves moves = GuideMoves::kFaces,
             const CellBox* region = nullptr, const WaveBound* bound = nullptr) {
    grid_ = &grid;
    s_ = &scratch;
    moves_ = moves;
    extent_ = grid.extent();
    const CellBox whole{{0, 0, 0}, {extent_.x - 1, extent_.y - 1, extent_.z - 1}};
    bounded_ = region != nullptr;
    const CellBox room = bounded_ ? box_intersection(*region, whole) : whole;
    lo_ = room.min;
    hi_ = room.max;
    has_bound_ = bound != nullptr;
    pruned_ = false;
    if (has_bound_) bound_.begin(*bound, goal, moves == GuideMoves::kAll);
    clear_scratch(has_bound_ ? box_intersection(room, bound_.label_box(Plane::kWordBits)) : room);
    const std::size_t g = Plane::bit_index(goal.x, goal.y, goal.z);
    set_label(g, 1);
    active_count_ = 0;
    first_word_ = lo_.x / Plane::kWordBits;
    last_word_ = hi_.x / Plane::kWordBits;
    last_mask_ = Plane::row_mask(last_word_, hi_.x + 1);
    first_mask_ = ~Plane::row_mask(first_word_, lo_.x) & (first_word_ == last_word_ ? last_mask_ : ~Word{0});
    span_ = Cell{last_word_ - first_word_, hi_.y - lo_.y, hi_.z - lo_.z};
    mark_active(g / Plane::kWordBits);
    layer_ = 0;
    work_ = 0;
    growing_ = true;
    reached_start_ = false;
  }

  // Grows the wave by one layer. Returns true while more layers are needed;
  // false once `start` is reached or the wave stopped growing (unreachable).
  bool grow(const Cell& start) {
    if (!growing_) return false;
    const unsigned from = layer_ % 3U + 1U;
    const unsigned to = (layer_ + 1U) % 3U + 1U;
    // Candidates: the words next to an active one (a dilation of the active
    // marks, bit-parallel over the mark words), then each computed once. The
    // active marks are rebuilt for the words this layer labels.
    std::uint64_t visits = 0U;
    const std::size_t candidates = candidates_around_active(visits);
    const Word lx = (from & 1U) != 0U ? Word{0} : ~Word{0};  // label `from` = (low ^ lx) & (high ^ hx)
    const Word hx = (from & 2U) != 0U ? Word{0} : ~Word{0};
    const std::int32_t reach = has_bound_ ? bound_.reach(layer_ + 1U) : 0;
    bool grew = false;
    // Labels written in this pass carry `to`, never `from`, so a word updated
    // before its neighbours does not change what they read as the last layer.
    for (std::size_t c = 0; c < candidates; ++c) {
      const std::size_t m = s_->candidate_list[c];
      Word bits = s_->candidate[m];
      s_->candidate[m] = 0U;
      ++visits;
      while (bits != 0U) {
        const std::size_t i = m * 32U + guide_detail::lowest_bit(bits);
        bits &= bits - 1U;
        if (i >= Plane::kWordCount) break;
        ++visits;
        const int w = static_cast<int>(i % kWords);
        const int y = static_cast<int>((i / kWords) % static_cast<std::size_t>(Grid::kCapacityY));
        const int z = static_cast<int>(i / (static_cast<std::size_t>(kWords) * Grid::kCapacityY));
        // A row of the capacity outside the extent (or the region), or a word
        // of a row past its last one (cells past the extent read as free:
        // they must stay unlabelled).
        Word window = ~Word{0};
        if (!bounded_) {
          if (y >= extent_.y || z >= extent_.z || w > last_word_) continue;
          if (w == last_word_) window = last_mask_;
        } else {
          if (outside(y - lo_.y, span_.y) || outside(z - lo_.z, span_.z) || outside(w - first_word_, span_.x)) continue;
          window = w == first_word_ ? first_mask_ : w == last_word_ ? last_mask_ : ~Word{0};
        }
        // A word with no free, unreached cell left cannot change: most words
        // behind the front are such.
        const Word open = ~reached(i) & ~grid_->plane().word(i) & window;
        if (open == 0U) continue;
        const Word fresh = (moves_ == GuideMoves::kFaces ? face_layer(i, w, y, z, lx, hx)
                                                         : box_layer(i, w, y, z, lx, hx)) & open;
        if (fresh == 0U) continue;
        if (has_bound_ && !bound_.admits(w * Plane::kWordBits, w * Plane::kWordBits + kTop, y, z, reach)) {
          pruned_ = true;
          continue;
        }
        if ((to & 1U) != 0U) s_->low.word(i) |= fresh;
        if ((to & 2U) != 0U) s_->high.word(i) |= fresh;
        mark_active(i);
        grew = true;
      }
    }
    work_ += visits;
    ++layer_;
    reached_start_ = label(Plane::bit_index(start.x, start.y, start.z)) != 0;
    growing_ = !reached_start_ && grew;
    if (!growing_) leave_tidy();
    return growing_;
  }

  bool reached_start() const { return reached_start_; }
  bool bounded() const { return bounded_; }
  // The bound withheld a cell the wave would have labelled: a wave that
  // stopped growing proves nothing then (begin again with a larger limit).
  bool pruned() const { return pruned_; }
  // The labels were grown from `goal` in `scratch` over `grid`'s extent, and
  // reached their start: they still lead to the goal from the cells they
  // labelled, on the grid as it is now (the trace reads its occupancy).
  bool holds(const Grid& grid, const Cell& goal, const GuideScratch<Grid>& scratch) const {
    return reached_start_ && !bounded_ && s_ == &scratch && extent_ == grid.extent() && label_at(goal) == 1;
  }
  // Traces on `grid` from now on (the same extent, edited since the wave).
  void rebind(const Grid& grid) { grid_ = &grid; }
  // Layers grown so far: once the start is reached, its distance from the
  // goal in moves of the wave's kind.
  std::uint32_t layers() const { return layer_; }
  // Mark and row words visited by the layers since begin() (at most 15 or 67
  // per active word a layer, see above): for the bounded-work tests.
  std::uint64_t work() const { return work_; }

  // Number of turning points of the traced route (start and goal excluded),
  // or -1 when the wave did not reach the start.
  int turn_count(const Cell& start, const Cell& goal) const {
    if (!reached_start_) return -1;
    GuideTrace t{};
    begin_trace(t, start, goal, /*count_only=*/true);
    while (trace_step(t, 0, [](int, const Vec3&) {})) {
    }
    return t.total;
  }

  // Traces the route from start to goal and keeps only its turning points:
  // from each anchor, the farthest route cell still in line of sight.
  // Writes at most `capacity` interior points (start and goal excluded) and
  // returns their count, or -1 when the wave did not reach the start. All of
  // them (turn_count()) give a collision-free path. A route with more turns
  // than `capacity` keeps `capacity` of them, evenly spread: no longer
  // collision-free where a turn was dropped, but in the right corridor.
  // `total`, when given, receives turn_count().
  int turning_points(const Cell& start, const Cell& goal, Vec3* out, int capacity, int* total = nullptr) const {
    if (!reached_start_ || capacity < 1) return -1;
    GuideTrace t{};
    begin_trace(t, start, goal);
    while (trace_step(t, capacity, [out](int k, const Vec3& p) { out[k] = p; })) {
    }
    if (total != nullptr) *total = t.total;
    return t.total < 0 ? -1 : t.points;
  }

  // The same, a step at a time: begin_trace(), then trace_step() until it
  // returns false; t.points and t.total then hold what turning_points()
  // returns and reports as `total`. `store(k, point)` receives the k-th kept
  // turning point (k < capacity); a point may be stored again by the second
  // walk, which runs only when the turns do not fit. Needs reached_start().
  void begin_trace(GuideTrace& t, const Cell& start, const Cell& goal, bool count_only = false) const {
    t.start = start;
    t.goal = goal;
    t.count_only = count_only;
    t.second_walk = false;
    t.turns = 0;
    t.total = -1;
    t.points = -1;
    t.done = false;
    restart_walk(t);
  }

  // One step of the walk (at most 26 + 8 (ex + ey + ez + 5) cells read).
  // True while more steps are needed.
  template <class Store>
  bool trace_step(GuideTrace& t, int capacity, Store&& store) const {
    if (t.done) return false;
    if (walking(t)) {
      const Cell next = downhill(t.here, t.goal);
      if (next == t.here) {
        t.steps = layer_ + 1;  // stuck (a retrace over labels the grid has changed under): no route
        end_walk(t, capacity);
        return false;
      }
      if (segment_free(*grid_, centre(t.anchor), centre(next))) {
        t.visible = next;
      } else {
        ++t.seen;
        // The first walk keeps the first `capacity` turns: all of them when
        // they fit. The second spreads `capacity` of them over the route.
        const bool keep = !t.second_walk || t.turns <= capacity ||
                          (static_cast<std::int64_t>(t.seen) * capacity) / t.turns >
                              (static_cast<std::int64_t>(t.seen - 1) * capacity) / t.turns;
        if (!t.count_only && keep && t.stored < capacity) store(t.stored++, cell_centre(t.visible));
        t.anchor = t.visible;
        t.visible = next;
      }
      t.here = next;
      ++t.steps;
    }
    if (!walking(t)) end_walk(t, capacity);
    return !t.done;
  }

 private:
  // --- one row word of a layer ---------------------------------------------

  Word reached(std::size_t i) const { return s_->low.word(i) | s_->high.word(i); }
  // Bit x of the result is bit x - 1 (up) or x + 1 (down) of the row whose
  // words w - 1, w, w + 1 are v[0], v[1], v[2]: a move of +1 or -1 along x.
  static Word up(const Word v[3]) { return (v[1] << 1U) | (v[0] >> kTop); }
  static Word down(const Word v[3]) { return (v[1] >> 1U) | (v[2] << kTop); }

  // Face moves: the cells next to a labelled cell along x, y or z (the
  // caller keeps the free, unreached ones of the extent).
  Word face_layer(std::size_t i, int w, int y, int z, Word lx, Word hx) const {
    constexpr std::size_t kRow = kWords;
    constexpr std::size_t kPlane = kRow * static_cast<std::size_t>(Grid::kCapacityY);
    const auto last = [&](std::size_t j) { return (s_->low.word(j) ^ lx) & (s_->high.word(j) ^ hx); };
    const Word f = last(i);
    Word near = (f << 1U) | (f >> 1U);
    if (kWords > 1) {
      if (w > 0) near |= last(i - 1U) >> kTop;
      if (w + 1 < kWords) near |= last(i + 1U) << kTop;
    }
    if (y > 0) near |= last(i - kRow);
    if (y + 1 < extent_.y) near |= last(i + kRow);
    if (z > 0) near |= last(i - kPlane);
    if (z + 1 < extent_.z) near |= last(i + kPlane);
    return near;
  }

  // All 26 moves with a free bounding box. For a move (dx, dy, dz) into row
  // t = (y, z) from row s = (y - dy, z - dz), the box's rows are R = {t,
  // (y - dy, z), (y, z - dz), s}; with A = the cells free in every row of R,
  // the move lands on bit x exactly when A holds x and x - dx and s is
  // labelled at x - dx. Over the three dx at once: A & spread_x(F_s & A).
  // Rows and words outside the extent read as 0; the cells of a row's last
  // word beyond the extent read as free but carry no label, and the caller
  // masks the result to the extent (`open` in grow()).
  Word box_layer(std::size_t i, int w, int y, int z, Word lx, Word hx) const {
    constexpr std::ptrdiff_t kRow = kWords;
    constexpr std::ptrdiff_t kPlane = kRow * Grid::kCapacityY;
    constexpr int k_first = kWords > 1 ? 0 : 1;  // one-word rows have no word w +- 1
    constexpr int k_last = kWords > 1 ? 2 : 1;
    const bool row_ok[2][3] = {{y > 0, true, y + 1 < extent_.y}, {z > 0, true, z + 1 < extent_.z}};
    const bool word_ok[3] = {w > 0, true, w + 1 < kWords};
    Word fr[3][3][3];  // [dz + 1][dy + 1][dw + 1]: free cells of word w + dw of row (y + dy, z + dz)
    Word la[3][3][3];  // the same word's cells labelled by the last layer (or 3, 6, ... back)
    for (int dz = 0; dz < 3; ++dz) {
      for (int dy = 0; dy < 3; ++dy) {
        const bool inside = row_ok[0][dy] && row_ok[1][dz];
        const std::ptrdiff_t row = (dz - 1) * kPlane + (dy - 1) * kRow;
        for (int k = k_first; k <= k_last; ++k) {
          if (!inside || !word_ok[k]) {
            fr[dz][dy][k] = 0U;
            la[dz][dy][k] = 0U;
            continue;
          }
          const auto j = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(i) + row + (k - 1));
          fr[dz][dy][k] = ~grid_->plane().word(j);
          la[dz][dy][k] = (s_->low.word(j) ^ lx) & (s_->high.word(j) ^ hx);
        }
      }
    }
    Word out = 0U;
    for (int sz = 0; sz < 3; ++sz) {    // source row offset -dz + 1
      for (int sy = 0; sy < 3; ++sy) {  // source row offset -dy + 1
        Word g[3] = {0U, 0U, 0U};
        Word a_here = 0U;
        for (int k = k_first; k <= k_last; ++k) {
          const Word all_free = fr[1][1][k] & fr[1][sy][k] & fr[sz][1][k] & fr[sz][sy][k];
          g[k] = la[sz][sy][k] & all_free;
          if (k == 1) a_here = all_free;
        }
        out |= a_here & (g[1] | up(g) | down(g));
      }
    }
    return out;
  }

  // --- the scratch ----------------------------------------------------------

  // Clears what the last wave may have left, then notes where this one may
  // label (`next`) and that its marks are in use.
  void clear_scratch(const CellBox& next) {
    if (s_->growing == 0U) {
      const CellBox& d = s_->dirty;
      for (int z = d.min.z; z <= d.max.z; ++z) {
        for (int y = d.min.y; y <= d.max.y; ++y) {
          const std::size_t row = Plane::row_word(y, z);
          for (int w = d.min.x / Plane::kWordBits; w <= d.max.x / Plane::kWordBits; ++w) {
            s_->low.word(row + static_cast<std::size_t>(w)) = 0U;
            s_->high.word(row + static_cast<std::size_t>(w)) = 0U;
          }
        }
      }
    } else {
      s_->low.clear();
      s_->high.clear();
      for (std::size_t i = 0; i < kMarkWords; ++i) {
        s_->active[i] = 0U;
        s_->candidate[i] = 0U;
      }
    }
    s_->dirty = next;
    s_->growing = 1U;
  }

  // The wave stopped growing: its last layer's marks are cleared (every
  // candidate mark already is), so the next wave need not clear them.
  void leave_tidy() {
    for (std::size_t k = 0; k < active_count_; ++k) s_->active[s_->active_list[k]] = 0U;
    active_count_ = 0;
    s_->growing = 0U;
  }

  // --- active and candidate words ------------------------------------------

  static constexpr std::size_t kMarkWords = GuideScratch<Grid>::kMarkWords;
  using MarkIndex = typename GuideScratch<Grid>::MarkIndex;

  void mark_active(std::size_t i) {
    const std::size_t m = i / 32U;
    if (s_->active[m] == 0U) s_->active_list[active_count_++] = static_cast<MarkIndex>(m);
    s_->active[m] |= Word{1} << (i % 32U);
  }

  // candidate = the words a move from an active word can label: +-1 word in
  // the same row, the rows +-1 in y and z (a face wave: those four rows
  // only), and for 26 moves their diagonals: the active marks dilated by bit
  // shifts of +-1, +-kWords (a row) and +-kWords NY (a plane), separably for
  // the 26 moves (active is the scratch between the passes). A shift may
  // also mark a word across a row's end: such a candidate computes nothing
  // new (it is computed from its true neighbours), so it costs only time.
  // Clears `active` and its list; returns the length of the candidate list.
  std::size_t candidates_around_active(std::uint64_t& visits) {
    constexpr std::size_t kRow = kWords;
    constexpr std::size_t kPlane = kRow * static_cast<std::size_t>(Grid::kCapacityY);
    Word* active = s_->active;
    Word* cand = s_->candidate;
    MarkIndex* a_list = s_->active_list;
    MarkIndex* c_list = s_->candidate_list;
    const std::size_t n = active_count_;
    active_count_ = 0;
    visits += n;
    using guide_detail::dilate_marks;
    constexpr std::size_t kX = kWords > 1 ? 1U : 0U;
    // The passes alternate source and destination by design (hence the
    // NOLINTs of clang-tidy's readability-suspicious-call-argument).
    if (moves_ == GuideMoves::kFaces) {
      // NOLINTNEXTLINE(readability-suspicious-call-argument)
      return dilate_marks(active, a_list, n, cand, c_list, kMarkWords, kX, kRow, kPlane);
    }
    // NOLINTNEXTLINE(readability-suspicious-call-argument)
    const std::size_t nx = dilate_marks(active, a_list, n, cand, c_list, kMarkWords, kX, 0U, 0U);  // along x
    visits += nx;
    const std::size_t ny = dilate_marks(cand, c_list, nx, active, a_list, kMarkWords, kRow, 0U, 0U);  // then y
    visits += ny;
    // NOLINTNEXTLINE(readability-suspicious-call-argument)
    return dilate_marks(active, a_list, ny, cand, c_list, kMarkWords, kPlane, 0U, 0U);  // then z
  }

  // --- the route ----------------------------------------------------------

  // A traced step always lowers the distance by one: layer_ + 1 steps at most.
  bool walking(const GuideTrace& t) const { return t.steps <= layer_ && t.here != t.goal; }
  static void restart_walk(GuideTrace& t) {
    t.anchor = t.here = t.visible = t.start;
    t.steps = 0;
    t.seen = 0;
    t.stored = 0;
  }
  void end_walk(GuideTrace& t, int capacity) const {
    if (t.here != t.goal) {  // off the wave: no route
      t.done = true;
      return;
    }
    if (!t.second_walk) {
      t.total = t.seen;
      if (t.count_only || t.seen <= capacity) {
        t.points = t.count_only ? 0 : t.stored;
        t.done = true;
        return;
      }
      t.second_walk = true;  // too many turns: walk again, keeping `capacity` of them spread out
      t.turns = t.seen;
      restart_walk(t);
      return;
    }
    t.points = t.stored;
    t.done = true;
  }

  // Bit d set when neighbour d is inside the extent and free.
  std::uint32_t free_around(const Cell& c) const {
    std::uint32_t free = 0;
    for (int d = 0; d < kNeighbourCount; ++d) {
      const Offset o = neighbour_offset(d);
      if (d != kSelf && !grid_->blocked(c.x + o.dx, c.y + o.dy, c.z + o.dz)) free |= 1U << d;
    }
    return free;
  }

  bool allowed(int d, std::uint32_t free) const {
    const std::uint32_t box = kMoveBoxes.bits[d];
    return (moves_ == GuideMoves::kAll || neighbour_offset(d).axes == 1) && (free & box) == box;
  }

  // A neighbour one layer closer to the goal (labels differ by one mod 3).
  // Of the many shortest routes, prefer the step that points most nearly at
  // the goal, so the route stays near the straight line to it, as the
  // Euclidean shortest path tends to.
  Cell downhill(const Cell& c, const Cell& goal) const {
    const int l = label(Plane::bit_index(c.x, c.y, c.z));
    const int want = l == 1 ? 3 : l - 1;
    const float r[3] = {static_cast<float>(goal.x - c.x), static_cast<float>(goal.y - c.y),
                        static_cast<float>(goal.z - c.z)};
    const std::uint32_t free = free_around(c);
    Cell best = c;
    float best_score = 0.0F;
    bool found = false;
    for (const int d : kMoveOrder) {
      if (!allowed(d, free)) continue;
      const Offset o = neighbour_offset(d);
      const Cell n{c.x + o.dx, c.y + o.dy, c.z + o.dz};
      if (label(Plane::bit_index(n.x, n.y, n.z)) != want) continue;
      // Exact float constants: the score, and so the route, has the same bits on every target.
      const float inv_norm = o.axes == 1 ? 1.0F : o.axes == 2 ? 0.70710678F : 0.57735027F;
      float dot = static_cast<float>(o.dx) * r[0];
      dot = dot + static_cast<float>(o.dy) * r[1];
      dot = dot + static_cast<float>(o.dz) * r[2];
      const float score = dot * inv_norm;
      if (!found || score > best_score) {
        found = true;
        best_score = score;
        best = n;
      }
    }
    return best;  // c itself only off the wave; the caller's step bound ends the loop
  }

  int label_at(const Cell& c) const { return label(Plane::bit_index(c.x, c.y, c.z)); }
  int label(std::size_t i) const { return (s_->low.get(i) ? 1 : 0) | (s_->high.get(i) ? 2 : 0); }
  void set_label(std::size_t i, int v) {
    if ((v & 1) != 0) s_->low.set(i);
    if ((v & 2) != 0) s_->high.set(i);
  }
  // `offset` is not in [0, span] (one unsigned comparison).
  static bool outside(int offset, int span) { return static_cast<unsigned>(offset) > static_cast<unsigned>(span); }

  static LatticePoint centre(const Cell& c) {
    return LatticePoint{c.x * kLatticeScale, c.y * kLatticeScale, c.z * kLatticeScale};
  }

  const Grid* grid_ = nullptr;
  GuideScratch<Grid>* s_ = nullptr;
  Cell extent_{0, 0, 0};
  std::size_t active_count_ = 0;  // length of the active list
  std::uint64_t work_ = 0;
  Cell lo_{0, 0, 0};  // the cells the wave may label: the extent, or begin()'s region in it
  Cell hi_{0, 0, 0};
  Cell span_{0, 0, 0};  // its words of a row and its rows, less one: last_word_ - first_word_, hi_ - lo_
  bool bounded_ = false;
  bool has_bound_ = false;
  bool pruned_ = false;
  BoundTest bound_{};
  int first_word_ = 0;  // the first and last word of a row it may label, and their cells
  Word first_mask_ = 0U;
  int last_word_ = 0;
  Word last_mask_ = 0U;
  std::uint32_t layer_ = 0;
  GuideMoves moves_ = GuideMoves::kFaces;
  bool growing_ = false;  // between begin() and the last layer
  bool reached_start_ = false;
};

}  // namespace mpso
