#include "ompl_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include <time.h>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "mpso/lattice.hpp"
#include "mpso/segment.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace mpso_bench {

const char* ompl_planner_name(OmplPlanner p, bool simplified) {
  switch (p) {
    case OmplPlanner::kRrtConnect: return simplified ? "ompl-rrtconnect+simplify" : "ompl-rrtconnect";
    case OmplPlanner::kRrtStar: return simplified ? "ompl-rrtstar+simplify" : "ompl-rrtstar";
    case OmplPlanner::kInformedRrtStar: return simplified ? "ompl-informedrrtstar+simplify" : "ompl-informedrrtstar";
    case OmplPlanner::kBitStar: return simplified ? "ompl-bitstar+simplify" : "ompl-bitstar";
  }
  return "ompl-?";
}

void ompl_seed(std::uint32_t seed) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(seed);
}

namespace {

mpso::Vec3 rounded(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return mpso::Vec3(mpso::snap_to_lattice(static_cast<float>(v->values[0])),
                    mpso::snap_to_lattice(static_cast<float>(v->values[1])),
                    mpso::snap_to_lattice(static_cast<float>(v->values[2])));
}

class Validity : public ob::StateValidityChecker {
 public:
  Validity(const ob::SpaceInformationPtr& si, const BitGrid& g, std::uint64_t& n)
      : ob::StateValidityChecker(si), grid_(g), checks_(n) {}
  bool isValid(const ob::State* s) const override {
    ++checks_;
    return mpso::point_free(grid_, rounded(s));
  }

 private:
  const BitGrid& grid_;
  std::uint64_t& checks_;
};

class Motion : public ob::MotionValidator {
 public:
  Motion(const ob::SpaceInformationPtr& si, const BitGrid& g, std::uint64_t& n)
      : ob::MotionValidator(si), grid_(g), checks_(n) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    ++checks_;
    const bool ok = mpso::segment_free(grid_, rounded(a), rounded(b));
    if (ok) ++valid_; else ++invalid_;
    return ok;
  }
  // The exact test gives no first contact point: report the start as the last valid state.
  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last) const override {
    const bool ok = checkMotion(a, b);
    if (!ok) {
      if (last.first != nullptr) si_->copyState(last.first, a);
      last.second = 0.0;
    }
    return ok;
  }

 private:
  const BitGrid& grid_;
  std::uint64_t& checks_;
};

using Clock = std::chrono::steady_clock;

double cpu_now_ms() {
  timespec c{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c);
  return static_cast<double>(c.tv_sec) * 1e3 + static_cast<double>(c.tv_nsec) * 1e-6;
}

std::vector<mpso::Vec3> rounded_points(const og::PathGeometric& p) {
  std::vector<mpso::Vec3> v;
  for (std::size_t i = 0; i < p.getStateCount(); ++i) v.push_back(rounded(p.getState(static_cast<unsigned int>(i))));
  return v;
}

double polyline_length(const std::vector<mpso::Vec3>& pts) {
  double len = 0.0;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const mpso::Vec3 d = pts[i] - pts[i - 1];
    const double dx = static_cast<double>(d.x()), dy = static_cast<double>(d.y()), dz = static_cast<double>(d.z());
    len += std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  return len;
}

// Moves every state of `p` onto the 1/256 lattice, so the states the simplifier
// works on are exactly the points the harness checks.
void snap(og::PathGeometric& p) {
  for (ob::State* s : p.getStates()) {
    auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    for (unsigned int a = 0; a < 3; ++a)
      v->values[a] = static_cast<double>(mpso::snap_to_lattice(static_cast<float>(v->values[a])));
  }
}

// The harness's rule on every segment of `p` (whose states are on the lattice).
bool exact_free(const BitGrid& g, const og::PathGeometric& p, std::uint64_t& checks) {
  for (std::size_t i = 1; i < p.getStateCount(); ++i) {
    ++checks;
    if (!mpso::segment_free(g, rounded(p.getState(static_cast<unsigned int>(i - 1))),
                            rounded(p.getState(static_cast<unsigned int>(i)))))
      return false;
  }
  return true;
}

// OMPL's PathSimplifier::simplify() loop (OMPL 1.5: up to five shortcutPath
// passes, smoothBSpline(3, length / 100), reduceVertices, collapseCloseVertices,
// up to five more reduceVertices; again while reduceVertices still removes
// vertices), run one call at a time against a wall-clock deadline:
// - each call sees at most kChunk attempts (OMPL's default is one per state),
//   so a call is short and the deadline is overrun by at most one short call;
// - collapseCloseVertices is skipped on paths of more than kCollapseMax states
//   (it costs O(states^2) per attempt; reduceVertices does the same job);
// - after each call the states are snapped to the lattice and the whole path is
//   re-checked with the exact segment rule. OMPL validates a shortcut between
//   two points interpolated on the path, but not the pieces of the old segments
//   left between those points and their neighbours, and once rounded to the
//   lattice such a piece can clip a corner the original segment only grazed;
//   BSpline subdivision inserts unchecked midpoints the same way. A call whose
//   result fails the check, or that ends after the deadline, is undone.
// findBetterGoal is not run (the goal is one state) and neither is checkAndRepair
// (the exact re-check replaces it).
class BudgetedSimplifier {
 public:
  static constexpr unsigned int kChunk = 32;
  static constexpr std::size_t kCollapseMax = 64;

  BudgetedSimplifier(const ob::SpaceInformationPtr& si, const ob::ProblemDefinitionPtr& pdef, const BitGrid& g,
                     OmplResult& r, Clock::time_point deadline)
      : simplifier_(si, pdef->getGoal(), pdef->getOptimizationObjective()), grid_(g), r_(r), deadline_(deadline) {}

  // Simplifies `path` in place; false iff the deadline stopped it before OMPL's own stop.
  bool run(og::PathGeometric& path) {
    bool try_more = true;
    while (try_more && !out_of_time_) {
      for (int k = 0; k < 5 && !out_of_time_; ++k)
        if (!step(path, [&] { return simplifier_.shortcutPath(path, cap(path), cap(path)); })) break;
      step(path, [&] {
        simplifier_.smoothBSpline(path, 3, path.length() / 100.0);
        return true;
      });
      try_more = step(path, [&] { return simplifier_.reduceVertices(path, cap(path), cap(path)); });
      if (path.getStateCount() <= kCollapseMax)
        step(path, [&] { return simplifier_.collapseCloseVertices(path, cap(path), cap(path)); });
      for (int k = 0; k < 5 && try_more && !out_of_time_; ++k)
        try_more = step(path, [&] { return simplifier_.reduceVertices(path, cap(path), cap(path)); });
    }
    return !out_of_time_;
  }

 private:
  static unsigned int cap(const og::PathGeometric& p) {
    return std::min(static_cast<unsigned int>(p.getStateCount()), kChunk);
  }

  // Runs one simplifier call; true iff it changed the path and the change was kept.
  template <class F>
  bool step(og::PathGeometric& path, F&& call) {
    if (out_of_time_ || Clock::now() >= deadline_) {
      out_of_time_ = true;
      return false;
    }
    const og::PathGeometric before(path);
    const bool changed = call();
    if (Clock::now() > deadline_) {
      path = before;
      ++r_.late_steps;
      out_of_time_ = true;
      return false;
    }
    if (!changed) return false;
    snap(path);
    if (!exact_free(grid_, path, r_.collision_checks)) {
      path = before;
      ++r_.rejected_steps;
      return false;
    }
    ++r_.kept_steps;
    return true;
  }

  og::PathSimplifier simplifier_;
  const BitGrid& grid_;
  OmplResult& r_;
  Clock::time_point deadline_;
  bool out_of_time_ = false;
};

}  // namespace

OmplResult run_ompl(const BitGrid& grid, const mpso::Cell& start, const mpso::Cell& goal, OmplPlanner which,
                    double budget_s, bool simplify, double plan_share) {
  OmplResult r;
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds bounds(3);
  const mpso::Cell e = grid.extent();
  bounds.setLow(0, 0.0); bounds.setHigh(0, e.x - 1);
  bounds.setLow(1, 0.0); bounds.setHigh(1, e.y - 1);
  bounds.setLow(2, 0.0); bounds.setHigh(2, e.z - 1);
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<Validity>(si, grid, r.collision_checks));
  si->setMotionValidator(std::make_shared<Motion>(si, grid, r.collision_checks));
  si->setup();
  ob::ScopedState<> s(space), g(space);
  s[0] = start.x; s[1] = start.y; s[2] = start.z;
  g[0] = goal.x; g[1] = goal.y; g[2] = goal.z;
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(s, g);
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
  ob::PlannerPtr planner;
  switch (which) {
    case OmplPlanner::kRrtConnect: planner = std::make_shared<og::RRTConnect>(si); break;
    case OmplPlanner::kRrtStar: planner = std::make_shared<og::RRTstar>(si); break;
    case OmplPlanner::kInformedRrtStar: planner = std::make_shared<og::InformedRRTstar>(si); break;
    case OmplPlanner::kBitStar: planner = std::make_shared<og::BITstar>(si); break;
  }
  planner->setProblemDefinition(pdef);
  planner->setup();
  // Budget: the raw variant gives solve() the whole budget. The simplified one
  // gives solve() plan_share of it and the simplifier whatever is left of the
  // budget when solve() returns, measured from the same start: plan and
  // simplification together stay within the budget (up to solve()'s own overrun
  // of its termination condition, as in the raw variant, and one short
  // simplifier call that is undone).
  const double cpu0 = cpu_now_ms();
  const auto t0 = Clock::now();
  const auto deadline = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(budget_s));
  const ob::PlannerStatus st =
      planner->solve(ob::timedPlannerTerminationCondition(simplify ? budget_s * plan_share : budget_s));
  r.plan_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  r.exact = st == ob::PlannerStatus::EXACT_SOLUTION;
  if (!r.exact) {
    r.outcome = "no-path";
  } else if (!simplify) {
    r.path = rounded_points(*pdef->getSolutionPath()->as<og::PathGeometric>());
  } else {
    og::PathGeometric path(*pdef->getSolutionPath()->as<og::PathGeometric>());
    snap(path);  // exactly the raw path the harness would check
    r.raw_length = polyline_length(rounded_points(path));
    if (Clock::now() >= deadline)
      r.outcome = "no-time";
    else
      r.outcome = BudgetedSimplifier(si, pdef, grid, r, deadline).run(path) ? "converged" : "deadline";
    r.path = rounded_points(path);
    if (!(polyline_length(r.path) < r.raw_length)) r.outcome += "-unchanged";
  }
  r.solve_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  r.solve_cpu_ms = cpu_now_ms() - cpu0;
  r.length = polyline_length(r.path);
  return r;
}

}  // namespace mpso_bench
