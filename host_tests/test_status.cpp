#include <doctest/doctest.h>

#include <climits>
#include <cstring>

#include <string>

#include "mpso/params.hpp"
#include "mpso/status.hpp"
#include "mpso/stop_reason.hpp"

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
  // The last one added keeps the numbers of the others (the C API's enum mirrors them).
  CHECK(static_cast<int>(mpso::Status::kGridChanged) == 14);
  CHECK(static_cast<int>(mpso::Status::kFlyableUndecided) == 15);
  CHECK(std::strcmp(mpso::status_name(mpso::Status::kFlyableUndecided), "flyable_undecided") == 0);
  CHECK(static_cast<int>(mpso::Status::kNoEarlierSearch) == mpso::kStatusCount - 1);
  CHECK(std::strcmp(mpso::status_name(mpso::Status::kNoEarlierSearch), "no_earlier_search") == 0);
  CHECK(static_cast<int>(mpso::Status::kNotFlyable) == 13);
  CHECK(std::strcmp(mpso::status_name(mpso::Status::kGridChanged), "grid_changed") == 0);
}

TEST_CASE("status_message and status_name take any int: the ones that are no status give the fallback") {
  for (int i = 0; i < mpso::kStatusCount; ++i) {
    CAPTURE(i);
    CHECK(std::strcmp(mpso::status_message(i), mpso::status_message(static_cast<mpso::Status>(i))) == 0);
    CHECK(std::strcmp(mpso::status_name(i), mpso::status_name(static_cast<mpso::Status>(i))) == 0);
  }
  // 256 and 270 would wrap to 0 and 14 in a Status (uint8_t): checked as ints first.
  for (int v : {-1, -256, INT_MIN, static_cast<int>(mpso::kStatusCount), 255, 256, 256 + 14, 1000, INT_MAX}) {
    CAPTURE(v);
    CHECK(std::strcmp(mpso::status_message(v), "unknown status") == 0);
    CHECK(std::strcmp(mpso::status_name(v), "unknown") == 0);
  }
  // Every value a Status can hold, too.
  for (int v = mpso::kStatusCount; v < 256; ++v) {
    CHECK(std::strcmp(mpso::status_name(static_cast<mpso::Status>(v)), "unknown") == 0);
  }
  static_assert(mpso::status_name(-1)[0] == 'u', "usable in constant expressions");
}

TEST_CASE("stop reasons and presets: one table each, names distinct and found by name") {
  for (unsigned i = 0; i < mpso::kStopReasonCount; ++i) {
    const auto r = static_cast<mpso::StopReason>(i);
    CHECK(std::string(mpso::stop_reason_name(r)) != "unknown");
    CHECK(std::string(mpso::stop_reason_message(r)) != "unknown stop reason");
    for (unsigned j = 0; j < i; ++j) {
      CHECK(std::string(mpso::stop_reason_name(r)) != mpso::stop_reason_name(static_cast<mpso::StopReason>(j)));
    }
  }
  CHECK(std::string(mpso::stop_reason_name(static_cast<mpso::StopReason>(mpso::kStopReasonCount))) == "unknown");
  REQUIRE(mpso::kNamedPresetCount == 3);
  for (const mpso::NamedPreset& p : mpso::kNamedPresets) {
    const mpso::NamedPreset* found = mpso::find_preset(p.name);
    REQUIRE(found == &p);
  }
  CHECK(mpso::find_preset("tune") == nullptr);
  CHECK(mpso::find_preset("tuned-") == nullptr);
  CHECK(mpso::find_preset("") == nullptr);
  CHECK(mpso::find_preset("tuned")->params.refine_gbest);
  CHECK_FALSE(mpso::find_preset("paper")->params.refine_gbest);
}
