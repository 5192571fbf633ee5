#pragma once
/// @file
/// The planner: the three levels put together for one task.

#include "dexplan/sdk/termination.h"
#include "dexplan/search/checks.h"
#include "dexplan/search/level1.h"
#include "dexplan/search/options.h"

namespace dexplan {

/// Runs the hierarchical search from `start` to `goal` and returns the best plan found within the deadline (the
/// options' time_budget_s is the caller's to turn into one). Deterministic for a given seed as long as the search
/// finishes before the deadline.
SearchOutcome RunPlanner(const FeasibilityChecker& checker, const Pose& start, const Pose& goal,
                         const SearchOptions& options, const Deadline& deadline,
                         const ProgressCallback& progress = {});

}  // namespace dexplan
