// Why a finished search stopped: one table of names (machine-readable, for
// JSON and CSV) and messages (for people), like status.hpp's for Status.
#pragma once

#include <cstdint>

namespace mpso {

enum class StopReason : std::uint8_t {
  kNone,
  kConverged,
  kIterationLimit,
  kEvaluationLimit,
  kProvenUnreachable,
  kProvenNotFlyable,
  kPathStillFree,  // a replan: the last path ahead of the vehicle is still free and flyable
};

constexpr std::uint8_t kStopReasonCount = 7;

constexpr const char* stop_reason_name(StopReason r) {
  switch (r) {
    case StopReason::kNone: return "none";
    case StopReason::kConverged: return "converged";
    case StopReason::kIterationLimit: return "iteration_limit";
    case StopReason::kEvaluationLimit: return "evaluation_limit";
    case StopReason::kProvenUnreachable: return "proven_unreachable";
    case StopReason::kProvenNotFlyable: return "proven_not_flyable";
    case StopReason::kPathStillFree: return "path_still_free";
  }
  return "unknown";
}

constexpr const char* stop_reason_message(StopReason r) {
  switch (r) {
    case StopReason::kNone: return "not finished";
    case StopReason::kConverged: return "converged: error factor";
    case StopReason::kIterationLimit: return "iteration limit";
    case StopReason::kEvaluationLimit: return "evaluation limit";
    case StopReason::kProvenUnreachable: return "proven unreachable";
    case StopReason::kProvenNotFlyable: return "proven not flyable on the flight-limit lattice";
    case StopReason::kPathStillFree: return "replan: the path ahead is still free, kept and refined";
  }
  return "unknown stop reason";
}

}  // namespace mpso
