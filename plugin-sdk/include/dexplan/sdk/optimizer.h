#pragma once
/// @file
/// The Level-3 optimiser interface: given the plan found by Levels 1 and 2, produce a refined plan (robot joint
/// trajectory, contact forces, timing) or say clearly why it cannot, within a deadline.

#include <string>
#include <vector>

#include "dexplan/sdk/mechanics.h"
#include "dexplan/sdk/plugin.h"
#include "dexplan/sdk/robot.h"
#include "dexplan/sdk/termination.h"
#include "dexplan/sdk/timing.h"
#include "dexplan/sdk/types.h"
#include "dexplan/sdk/world.h"

DEXPLAN_SDK_NAMESPACE_BEGIN

/// The plan to refine and what the optimiser may use to check it. The pointers are never null.
struct DEXPLAN_SDK_API OptimizationProblem {
  std::vector<PlanStep> steps;
  ObjectProperties object;
  const Robot* robot = nullptr;
  const Mechanics* mechanics = nullptr;
  const WorldView* world = nullptr;
  /// The plan's pose metric (PoseDistance weights) and the verifier's tolerances for this task, which a refined
  /// plan must keep: no step moves the object further than max_step in that metric, nothing penetrates the
  /// environment deeper than penetration_limit, and each recorded environment contact stays within
  /// contact_gap_limit of the environment.
  double translation_weight = 1.0;
  double rotation_weight = 1.0;
  double max_step = 1e9;
  double penetration_limit = 0.05;
  double contact_gap_limit = 0.05;
};

struct DEXPLAN_SDK_API OptimizationResult {
  bool success = false;
  /// Why it failed, or a one-line summary of what it did.
  std::string message;
  /// The refined steps (same length as the input unless the optimiser retimes the plan).
  std::vector<PlanStep> steps;
  /// Joint values per step, where the robot has joints.
  JointTrajectory joints;
  /// The time of each step in seconds from the start, non-decreasing (timing.h), or empty for an untimed plan.
  std::vector<double> times;
  /// With times: the seconds of finger travel at each relocation step, within the interval before it (0 for the
  /// other steps; timing.h). Empty means none.
  std::vector<double> relocation_times;
  /// Optional, for comparison: the input plan timed at one fixed speed (each step as long as the optimizer
  /// template's fixed-speed timing makes it, all slowed down alike until every limit the optimizer times with
  /// holds). dexplan measures the search's plan with it (Plan::level3); empty: the template's own timing.
  StepTiming reference_timing;
};

class DEXPLAN_SDK_API Optimizer : public Plugin {
 public:
  static constexpr const char* kInterfaceName = "dexplan::Optimizer";
  /// 2: OptimizationProblem's metric and tolerances, OptimizationResult::relocation_times and reference_timing.
  static constexpr std::uint32_t kInterfaceVersion = 2;

  ~Optimizer() override;

  /// @pre problem.steps is non-empty, robot, mechanics and world are set.
  OptimizationResult Optimize(const OptimizationProblem& problem, const Deadline& deadline) const;

 protected:
  Optimizer();
  virtual OptimizationResult DoOptimize(const OptimizationProblem& problem, const Deadline& deadline) const = 0;
};

DEXPLAN_SDK_NAMESPACE_END
