#include "dexplan/search/planner.h"

namespace dexplan {

SearchOutcome RunPlanner(const FeasibilityChecker& checker, const Pose& start, const Pose& goal,
                         const SearchOptions& options, const Deadline& deadline, const ProgressCallback& progress) {
  checker.ResetCounters();  // the diagnosis counts this search's checks
  Rng rng(options.seed);
  ContactRrt rrt(checker, start, goal, options.rrt);
  Level1Search search(checker, rrt, options.level1, Placement(static_cast<std::size_t>(checker.num_fingers()), -1));
  return search.Run(rng, deadline, progress);
}

}  // namespace dexplan
