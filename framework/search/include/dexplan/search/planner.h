#pragma once
/// @file
/// The planner: the three levels put together for one task, on one thread or on several (root parallelism).

#include <cstdint>
#include <vector>

#include "dexplan/sdk/termination.h"
#include "dexplan/search/checks.h"
#include "dexplan/search/level1.h"
#include "dexplan/search/options.h"

namespace dexplan {

/// Runs the hierarchical search from `start` to `goal` and returns the best plan found within the deadline (the
/// options' time_budget_s is the caller's to turn into one). Deterministic for a given seed as long as the search
/// finishes before the deadline. `options.threads` is not looked at: this is one worker.
SearchOutcome RunPlanner(const FeasibilityChecker& checker, const Pose& start, const Pose& goal,
                         const SearchOptions& options, const Deadline& deadline,
                         const ProgressCallback& progress = {});

/// The seed of worker `worker` of a parallel search with seed `seed`: the seed itself for worker 0 (so one worker
/// is the serial search), a well-mixed function of both for the others.
std::uint64_t WorkerSeed(std::uint64_t seed, int worker);

/// The number of workers for a `threads` setting: itself; for 0 (unset), the environment variable DEXPLAN_THREADS
/// where it is set, else one per core of the machine. Throws InputError for a DEXPLAN_THREADS that is not a whole
/// number from 1 to 256.
int ResolveThreads(int threads);

/// Root parallelism: one independent search per checker (each with its own plugin instances; the world they share
/// is only read), worker k from WorkerSeed(options.seed, k), each on a thread of its own; the calling thread waits,
/// passes a cancel of `deadline` on, and reports progress (the workers' counts summed).
///
/// Which plan is returned does not depend on which thread was faster: the workers count their checks (work()), and
/// the plan is that of the worker that finished its search with the fewest checks made, ties to the lower index. A
/// worker stops as soon as it has made more checks than a worker that has finished, since it can no longer be the
/// first. So the same seed and the same number of checkers give the same plan, byte for byte, as long as the search
/// finishes before the deadline. When the deadline ends it first, the best plan found by then (by reward, ties to
/// the lower index) is returned, as the serial search does. With `options.anytime` the first worker to finish by
/// the clock wins at once instead: sooner, but not reproducible.
///
/// The outcome's stats say how many workers ran and which one's plan it is; with no plan, its diagnosis sums
/// every worker's. An exception thrown in a worker (a plugin error) is rethrown here once every worker has
/// stopped, the lowest worker's first.
SearchOutcome RunParallelPlanner(const std::vector<const FeasibilityChecker*>& checkers, const Pose& start,
                                 const Pose& goal, const SearchOptions& options, const Deadline& deadline,
                                 const ProgressCallback& progress = {});

}  // namespace dexplan
