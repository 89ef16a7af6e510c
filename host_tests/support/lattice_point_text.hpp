// CAPTURE(p) of a lattice point prints "(x, y, z)": the failing segment of a
// random test in one line, without an ostream operator in the core.
#pragma once

#include <doctest/doctest.h>

#include "mpso/lattice.hpp"

namespace doctest {

template <>
struct StringMaker<mpso::LatticePoint> {
  static String convert(const mpso::LatticePoint& p) {
    return "(" + toString(p.x) + ", " + toString(p.y) + ", " + toString(p.z) + ")";
  }
};

}  // namespace doctest
