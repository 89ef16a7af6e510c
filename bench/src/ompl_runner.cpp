#include "ompl_runner.hpp"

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

const char* ompl_planner_name(OmplPlanner p) {
  switch (p) {
    case OmplPlanner::kRrtConnect: return "ompl-rrtconnect";
    case OmplPlanner::kRrtStar: return "ompl-rrtstar";
    case OmplPlanner::kInformedRrtStar: return "ompl-informedrrtstar";
    case OmplPlanner::kBitStar: return "ompl-bitstar";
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

}  // namespace

OmplResult run_ompl(const BitGrid& grid, const mpso::Cell& start, const mpso::Cell& goal, OmplPlanner which,
                    double budget_s) {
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
  timespec c0{}, c1{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
  const auto t0 = std::chrono::steady_clock::now();
  const ob::PlannerStatus st = planner->solve(ob::timedPlannerTerminationCondition(budget_s));
  r.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
  r.solve_cpu_ms = static_cast<double>(c1.tv_sec - c0.tv_sec) * 1e3 + static_cast<double>(c1.tv_nsec - c0.tv_nsec) * 1e-6;
  r.exact = st == ob::PlannerStatus::EXACT_SOLUTION;
  if (r.exact) {
    const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    for (std::size_t i = 0; i < path->getStateCount(); ++i)
      r.path.push_back(rounded(path->getState(static_cast<unsigned int>(i))));
    for (std::size_t i = 1; i < r.path.size(); ++i) {
      const mpso::Vec3 d = r.path[i] - r.path[i - 1];
      const double dx = static_cast<double>(d.x()), dy = static_cast<double>(d.y()), dz = static_cast<double>(d.z());
      r.length += std::sqrt(dx * dx + dy * dy + dz * dz);
    }
  }
  return r;
}

}  // namespace mpso_bench
