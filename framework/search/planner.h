#pragma once
/// @file
/// The planner: the three levels put together for one task.

#include <memory>

#include "config/task_file.h"
#include "dexplan/sdk/mechanics.h"
#include "dexplan/sdk/robot.h"
#include "dexplan/sdk/task.h"
#include "dexplan/sdk/termination.h"
#include "dexplan/sdk/world.h"
#include "search/checks.h"
#include "search/level1.h"
#include "search/rrt.h"

namespace dexplan {

struct PlannerOptions {
  RrtOptions rrt;
  Level1Options level1;
  ContactSampling sampling;
  std::uint64_t seed = 0;
  double time_budget_s = 5.0;
};

/// The search options a task file asks for.
PlannerOptions PlannerOptionsFromTask(const TaskSpec& task);

/// Runs the hierarchical search from `start` to `goal` and returns the best plan found within the deadline.
/// Deterministic for a given seed as long as the search finishes before the deadline.
SearchOutcome RunPlanner(const FeasibilityChecker& checker, const Pose& start, const Pose& goal,
                         const PlannerOptions& options, const Deadline& deadline,
                         const ProgressCallback& progress = {});

}  // namespace dexplan
