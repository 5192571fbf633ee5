#include "relocation.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

namespace urdf_hand {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// OMPL's RRTConnect, sampler and simplifier each own a random generator seeded from a process-wide sequence; these
// seed them from the request instead, so that the same request gives the same path.
class SeededSampler final : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

class SeededRrtConnect final : public og::RRTConnect {
 public:
  SeededRrtConnect(const ob::SpaceInformationPtr& si, std::uint32_t seed) : og::RRTConnect(si) { rng_.setLocalSeed(seed); }
};

class SeededSimplifier final : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint32_t seed) : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

VectorX FromState(const ob::State* s, Eigen::Index n) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  VectorX q(n);
  for (Eigen::Index k = 0; k < n; ++k) q[k] = r->values[k];
  return q;
}

// OMPL's motions checked exactly as our own segments are (SegmentValid's samples), so that every edge it keeps
// passes the final check.
class SegmentValidator final : public ob::MotionValidator {
 public:
  SegmentValidator(const ob::SpaceInformationPtr& si, const std::function<bool(const VectorX&)>& valid, double resolution,
                   Eigen::Index n)
      : ob::MotionValidator(si), check_(valid), resolution_(resolution), n_(n) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = SegmentValid(FromState(s1, n_), FromState(s2, n_), resolution_, check_);
    if (ok) ++valid_; else ++invalid_;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    const VectorX a = FromState(s1, n_), b = FromState(s2, n_);
    const double length = (b - a).lpNorm<Eigen::Infinity>();
    const int steps = std::max(1, static_cast<int>(std::ceil(length / resolution_)));
    for (int i = 0; i <= steps; ++i) {
      if (check_(a + (b - a) * (static_cast<double>(i) / steps))) continue;
      const double t = i == 0 ? 0.0 : static_cast<double>(i - 1) / steps;
      if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, t, last_valid.first);
      last_valid.second = t;
      ++invalid_;
      return false;
    }
    ++valid_;
    return true;
  }

 private:
  const std::function<bool(const VectorX&)>& check_;
  double resolution_;
  Eigen::Index n_;
};

}  // namespace

bool SegmentValid(const VectorX& a, const VectorX& b, double resolution,
                  const std::function<bool(const VectorX&)>& valid) {
  const double length = (b - a).lpNorm<Eigen::Infinity>();
  const int steps = std::max(1, static_cast<int>(std::ceil(length / resolution)));
  for (int i = 0; i <= steps; ++i) {
    if (!valid(a + (b - a) * (static_cast<double>(i) / steps))) return false;
  }
  return true;
}

JointPath PlanJointPath(const VectorX& lower, const VectorX& upper, const VectorX& from, const VectorX& to,
                        const std::function<bool(const VectorX&)>& valid, double resolution,
                        const dexplan::Deadline& deadline, unsigned max_iterations, std::uint32_t seed) {
  JointPath path;
  if (deadline.Expired()) {
    path.status = JointPath::Status::kDeadline;
    return path;
  }
  // RRTConnect would wait for a valid goal until its time is up: refuse invalid ends at once.
  if (!valid(from)) {
    path.failure = "its joint-space travel starts in collision (after lifting off)";
    return path;
  }
  if (!valid(to)) {
    path.failure = "its joint-space travel ends in collision (before approaching)";
    return path;
  }
  if (SegmentValid(from, to, resolution, valid)) {
    path.status = JointPath::Status::kFound;
    path.waypoints.push_back(to);
    return path;
  }
  const auto n = static_cast<unsigned>(from.size());
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds bounds(n);
  for (unsigned k = 0; k < n; ++k) {
    // Continuous joints: one turn around the start.
    bounds.setLow(k, std::isfinite(lower[k]) ? lower[k] : from[k] - M_PI);
    bounds.setHigh(k, std::isfinite(upper[k]) ? upper[k] : from[k] + M_PI);
    if (!(bounds.high[k] > bounds.low[k])) bounds.setHigh(k, bounds.low[k] + 1e-12);
  }
  space->setBounds(bounds);
  space->setStateSamplerAllocator([seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, seed); });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&](const ob::State* s) { return valid(FromState(s, from.size())); });
  si->setMotionValidator(std::make_shared<SegmentValidator>(si, valid, resolution, from.size()));
  si->setup();
  ob::ScopedState<> start(space), goal(space);
  for (unsigned k = 0; k < n; ++k) {
    start[k] = from[k];
    goal[k] = to[k];
  }
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal);
  SeededRrtConnect planner(si, seed);
  planner.setProblemDefinition(pdef);
  planner.setup();
  // RRTConnect asks once per iteration: an iteration budget, not a time (the result must not depend on speed).
  unsigned asked = 0;
  const ob::PlannerTerminationCondition stop([&] { return ++asked > max_iterations || deadline.Expired(); });
  const ob::PlannerStatus status = planner.solve(stop);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    if (deadline.Expired()) {
      path.status = JointPath::Status::kDeadline;
      return path;
    }
    path.failure = "no joint-space path found in " + std::to_string(max_iterations) + " RRTConnect iterations";
    return path;
  }
  auto& geometric = *pdef->getSolutionPath()->as<og::PathGeometric>();
  SeededSimplifier simplifier(si, seed + 1);
  // Shortened by a bounded number of tries (OMPL's simplify(path, time) would stop at a time).
  simplifier.reduceVertices(geometric);
  simplifier.shortcutPath(geometric);
  // Keep the path's vertices; each segment is re-checked at our resolution.
  VectorX previous = from;
  for (std::size_t i = 1; i < geometric.getStateCount(); ++i) {
    const VectorX q = FromState(geometric.getState(i), from.size());
    if (!SegmentValid(previous, q, resolution, valid)) {
      path.failure = "the simplified joint-space path has an invalid segment";
      return path;
    }
    path.waypoints.push_back(q);
    previous = q;
  }
  if (path.waypoints.empty() || (path.waypoints.back() - to).norm() > 1e-9) path.waypoints.push_back(to);
  path.status = JointPath::Status::kFound;
  path.used_search = true;
  return path;
}

}  // namespace urdf_hand
