#include <doctest/doctest.h>

#include <cstring>

#include "mpso/status.hpp"

TEST_CASE("every status has its own message and name") {
  for (std::uint8_t i = 0; i < mpso::kStatusCount; ++i) {
    const auto s = static_cast<mpso::Status>(i);
    CAPTURE(static_cast<int>(i));
    CHECK(std::strcmp(mpso::status_message(s), "unknown status") != 0);
    CHECK(std::strcmp(mpso::status_name(s), "unknown") != 0);
    for (std::uint8_t j = 0; j < i; ++j) {
      const auto t = static_cast<mpso::Status>(j);
      CHECK(std::strcmp(mpso::status_message(s), mpso::status_message(t)) != 0);
      CHECK(std::strcmp(mpso::status_name(s), mpso::status_name(t)) != 0);
    }
  }
  // One past the last enumerator is not a status: the count is exact.
  CHECK(std::strcmp(mpso::status_name(static_cast<mpso::Status>(mpso::kStatusCount)), "unknown") == 0);
}
