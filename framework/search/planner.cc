#include "search/planner.h"

#include <cmath>

namespace dexplan {

PlannerOptions PlannerOptionsFromTask(const TaskSpec& task) {
  PlannerOptions o;
  const RrtSpec& r = task.search.rrt;
  o.rrt.max_samples = r.max_samples;
  o.rrt.goal_bias = r.goal_bias;
  o.rrt.goal_threshold = r.goal_threshold;
  o.rrt.extend_translation = r.extend_translation;
  o.rrt.extend_rotation = r.extend_rotation_deg * M_PI / 180.0;
  o.rrt.translation_weight = r.translation_weight;
  o.rrt.rotation_weight = r.rotation_weight;
  o.rrt.motion.translation_weight = r.translation_weight;
  o.rrt.motion.rotation_weight = r.rotation_weight;
  o.rrt.bounds_lower = r.bounds_lower;
  o.rrt.bounds_upper = r.bounds_upper;
  o.rrt.rotation_axis = r.rotation_axis;
  o.rrt.keep_contacts = r.feasibility == RrtSpec::Feasibility::kKeepContacts;
  o.rrt.chain_contacts = r.feasibility == RrtSpec::Feasibility::kChainContacts;
  const MctsSpec& m = task.search.mcts;
  o.level1.eta = m.eta1;
  o.level1.level2.eta = m.eta2;
  o.level1.first_iterations = m.level1_first_iterations;
  o.level1.iterations = m.level1_iterations;
  o.level1.level2_first_iterations = m.level2_first_iterations;
  o.level1.level2_iterations = m.level2_iterations;
  o.level1.final_level2_first_iterations = m.final_level2_first_iterations;
  o.level1.final_level2_iterations = m.final_level2_iterations;
  o.level1.refine_distance = r.refine_distance;
  o.seed = task.search.seed;
  o.time_budget_s = task.search.time_budget_s;
  return o;
}

SearchOutcome RunPlanner(const FeasibilityChecker& checker, const Pose& start, const Pose& goal,
                         const PlannerOptions& options, const Deadline& deadline, const ProgressCallback& progress) {
  Rng rng(options.seed);
  ContactRrt rrt(checker, start, goal, options.rrt);
  Level1Search search(checker, rrt, options.level1, Placement(static_cast<std::size_t>(checker.num_fingers()), -1));
  return search.Run(rng, deadline, progress);
}

}  // namespace dexplan
