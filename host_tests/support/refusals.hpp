// What the readers' tests check of a refusal: its message mentions the part
// that says why, one input at a time or for a table of inputs.
#pragma once

#include <doctest/doctest.h>

#include <cstddef>
#include <string>

namespace mpso_test {

inline bool mentions(const std::string& message, const std::string& part) {
  return message.find(part) != std::string::npos;
}

// An input a reader must refuse, and a part of the message that says why.
struct Refusal {
  const char* input;
  const char* says;
};

// Each input through `error_of` (the reader's message for it): the message
// mentions what the row says.
template <std::size_t N, class ErrorOf>
void check_refusals(const Refusal (&refusals)[N], const ErrorOf& error_of) {
  for (const Refusal& r : refusals) {
    CAPTURE(r.input);
    CHECK(mentions(error_of(r.input), r.says));
  }
}

}  // namespace mpso_test
