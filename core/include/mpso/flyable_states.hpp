// FlyableSearch, the states: the table of (cell, heading) nodes (open
// addressing in the store's slots) and the open list (a binary heap of node
// numbers on (f, -g, number), so the order of expansion is the same bits on
// every target). flyable_search.hpp includes this file at its end (include
// flyable_search.hpp, not this file).
#pragma once

#include <cstdint>

#include "mpso/flyable_store.hpp"

namespace mpso {

// --- the state table: open addressing on (cell, heading) -----------------
// The table holds table_mask_ + 1 slots of the store's, doubled (and
// every state re-entered) when 5/8 full: each state is entered at most
// log2(capacity / 4096) + 1 times, each doubling clears its new table.
template <class Grid>
inline std::uint32_t FlyableSearch<Grid>::slot_of(std::uint32_t cell, std::uint16_t heading) const {
  std::uint32_t h = cell * 0x9E3779B1U ^ (static_cast<std::uint32_t>(heading) * 0x85EBCA77U);
  h ^= h >> 15;
  return h & table_mask_;
}

template <class Grid>
inline std::uint32_t FlyableSearch<Grid>::find(std::uint32_t cell, std::uint16_t heading) const {
  for (std::uint32_t s = slot_of(cell, heading);; s = (s + 1U) & table_mask_) {
    const std::uint32_t v = store_->slots[s];
    if (v == 0U) return kNoNode;
    const FlyableNode& n = store_->nodes[v - 1U];
    if (n.cell == cell && n.heading == heading) return v - 1U;
  }
}

template <class Grid>
inline void FlyableSearch<Grid>::enter(std::uint32_t number) {
  const FlyableNode& n = store_->nodes[number];
  std::uint32_t s = slot_of(n.cell, n.heading);
  while (store_->slots[s] != 0U) s = (s + 1U) & table_mask_;
  store_->slots[s] = number + 1U;
}

template <class Grid>
inline void FlyableSearch<Grid>::reset_table(std::uint32_t slots) {
  table_mask_ = slots - 1U;
  for (std::uint32_t i = 0; i < slots; ++i) store_->slots[i] = 0U;
  for (std::uint32_t i = 0; i < store_->used; ++i) enter(i);
}

template <class Grid>
inline std::uint32_t FlyableSearch<Grid>::add(std::uint32_t cell, std::uint16_t heading, std::uint32_t parent,
                                              float g) {
  if (8ULL * (store_->used + 1U) > 5ULL * (table_mask_ + 1U) && table_mask_ < store_->slot_mask)
    reset_table(2U * (table_mask_ + 1U));
  const std::uint32_t number = store_->used++;
  FlyableNode& n = store_->nodes[number];
  n.cell = cell;
  n.heading = heading;
  n.parent = parent;
  n.g = g;
  n.h = heuristic(cell);
  n.heap = kNoNode;
  n.unused = 0U;
  enter(number);
  return number;
}

// --- the open list: a binary heap of node numbers -------------------------
template <class Grid>
inline bool FlyableSearch<Grid>::heap_less(std::uint32_t a, std::uint32_t b) const {
  const FlyableNode& x = store_->nodes[a];
  const FlyableNode& y = store_->nodes[b];
  const float fx = x.g + x.h;
  const float fy = y.g + y.h;
  if (fx != fy) return fx < fy;
  if (x.g != y.g) return x.g > y.g;
  return a < b;
}

template <class Grid>
inline void FlyableSearch<Grid>::place(std::uint32_t pos, std::uint32_t n) {
  store_->heap[pos] = n;
  store_->nodes[n].heap = pos;
}

template <class Grid>
inline void FlyableSearch<Grid>::push(std::uint32_t n) {
  place(heap_size_, n);
  sift_up(heap_size_++);
}

template <class Grid>
inline void FlyableSearch<Grid>::sift_up(std::uint32_t pos) {
  const std::uint32_t n = store_->heap[pos];
  while (pos > 0U) {
    const std::uint32_t up = (pos - 1U) / 2U;
    if (!heap_less(n, store_->heap[up])) break;
    place(pos, store_->heap[up]);
    pos = up;
  }
  place(pos, n);
}

template <class Grid>
inline std::uint32_t FlyableSearch<Grid>::pop() {
  const std::uint32_t top = store_->heap[0];
  store_->nodes[top].heap = kNoNode;
  if (--heap_size_ == 0U) return top;
  const std::uint32_t n = store_->heap[heap_size_];
  std::uint32_t pos = 0;
  for (;;) {
    const std::uint32_t l = 2U * pos + 1U;
    if (l >= heap_size_) break;
    const std::uint32_t r = l + 1U;
    const std::uint32_t c = (r < heap_size_ && heap_less(store_->heap[r], store_->heap[l])) ? r : l;
    if (!heap_less(store_->heap[c], n)) break;
    place(pos, store_->heap[c]);
    pos = c;
  }
  place(pos, n);
  return top;
}

}  // namespace mpso
