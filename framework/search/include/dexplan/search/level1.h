#pragma once
/// @file
/// Level 1: MCTS over object poses and environment contact modes (appendix I-C.2, II-A.5 to II-A.8). Pose nodes
/// choose a contact mode (prior: equation 4); mode nodes have pose children that RRT rollouts create
/// (explore-new, with progressive widening). A leaf at the goal is evaluated by a Level-2 search for robot
/// contacts over its object trajectory and the task's Level-1 reward (Level 3); value estimates mark the nodes a
/// Level-2 search got past, weighted by lambda.

#include <functional>
#include <memory>
#include <vector>

#include "dexplan/sdk/random.h"
#include "dexplan/sdk/termination.h"
#include "dexplan/search/checks.h"
#include "dexplan/search/level2.h"
#include "dexplan/search/rrt.h"

namespace dexplan {

struct Level1Options {
  double eta = 0.1;
  int first_iterations = 10;
  int iterations = 3;
  /// Progressive widening of mode nodes: a new child is explored while children + failed attempts <=
  /// (visits + 1)^alpha - 1.
  double widening_alpha = 0.4;
  int level2_first_iterations = 20;
  int level2_iterations = 5;
  int final_level2_first_iterations = 50;
  int final_level2_iterations = 5;
  Level2Options level2;
  /// Spacing (in the pose metric) of the timesteps Level 2 may relocate at inside Level-1 edges; 0 for the
  /// Level-1 states only.
  double refine_distance = 0.0;
};

struct SearchProgress {
  double elapsed_s = 0.0;
  int level1_iterations = 0;
  int rrt_nodes = 0;
  int plans_evaluated = 0;
  double best_reward = 0.0;
  /// How far the search has come, and what it refused so far.
  SearchDiagnosis diagnosis;
};
using ProgressCallback = std::function<void(const SearchProgress&)>;

struct SearchOutcome {
  bool found = false;
  /// The Level-1 reward of the plan, and the task's features it was computed from.
  double reward = 0.0;
  Features level1_features;
  /// The Level-1 states: RRT node indices from the start.
  std::vector<int> level1_states;
  std::shared_ptr<const ObjectTrajectory> trajectory;
  RobotPlan robot_plan;
  SearchStats stats;
  /// The search gave up early, stalled (Level1Search::StopWhenStalled), with no plan.
  bool stalled = false;
};

/// The object trajectory through RRT nodes [start, ..., goal node], with timesteps added inside edges every
/// `refine_distance` of travel (0: none) and, with `at_contact_changes`, wherever the RRT changed the robot
/// contacts inside an edge (each step then records the contacts the RRT held it with; otherwise those its edge
/// ended with).
std::shared_ptr<ObjectTrajectory> MakeTrajectory(const ContactRrt& rrt, const std::vector<int>& nodes,
                                                 double refine_distance, bool at_contact_changes);

class Level1Search {
 public:
  Level1Search(const FeasibilityChecker& checker, ContactRrt& rrt, Level1Options options, Placement initial_contacts);

  /// Searches until the MCTS commits to a goal leaf or the deadline; returns the best plan found.
  SearchOutcome Run(Rng& rng, const Deadline& deadline, const ProgressCallback& progress = {});

  /// Makes Run give up (outcome.stalled) while it has no plan, once it has made more checks since it last came
  /// closer than it took to get there, and at least `min_checks` (0: never). Closer: a new closest RRT pose to
  /// the goal, a new RRT path to the goal region, or a Level-2 search that held more of a path. Counted in checks
  /// (FeasibilityChecker::work), so it is the same on every run of the same seed.
  void StopWhenStalled(std::uint64_t min_checks) { stall_min_checks_ = min_checks; }

 private:
  struct Node {
    bool is_pose = true;
    int rrt_node = 0;
    int mode_index = -1;  // mode nodes: the CS mode chosen at the pose
    int parent = -1;
    std::vector<int> children;
    int visits = 0;
    double value = 0.0;
    double value_estimate = 0.0;
    int invalid_attempts = 0;
    bool leaf = false;  // the goal end of an RRT path
    bool reward_known = false;
    double reward = 0.0;
  };

  bool IsTerminal(int node) const;
  int AddNode(Node node);
  int SelectMode(int pose_node);
  /// At a mode node: the child to descend to, or -1 to explore new.
  int SelectChild(int mode_node);
  /// RRT-EXPLORE from a mode node and graft the path; returns the new leaf or -1.
  int ExploreNew(int mode_node, Rng& rng, const Deadline& deadline);
  double Evaluate(int leaf, Rng& rng, const Deadline& deadline);
  /// Whether the RRT changed the robot contacts inside an edge of the path through `states` (RRT nodes) and, at
  /// each change, the fingers present throughout and the environment hold the object still.
  bool ContactChangesHoldStill(const std::vector<int>& states) const;
  void Backpropagate(int node, double reward);
  void Grow(int from, int iterations, Rng& rng, const Deadline& deadline);
  int BestChild(int node) const;
  double Lambda() const;
  SearchDiagnosis Diagnose() const;
  /// Notes progress towards a plan (see StopWhenStalled) and says whether the search has stalled.
  bool Stalled();

  const FeasibilityChecker& checker_;
  ContactRrt& rrt_;
  Level1Options options_;
  Placement initial_;
  std::vector<Node> nodes_;
  bool positive_found_ = false;
  SearchOutcome best_;
  std::shared_ptr<Level2Search> best_level2_;
  Deadline::Clock::time_point started_;
  int iterations_ = 0;
  int evaluated_ = 0;
  int goal_paths_ = 0;
  double level2_best_held_ = 0.0;
  ProgressCallback progress_;
  Deadline::Clock::time_point last_progress_;
  // StopWhenStalled: the checks made when Run started and at the last progress, and what progress was.
  std::uint64_t stall_min_checks_ = 0;
  std::uint64_t work_at_start_ = 0;
  std::uint64_t work_at_progress_ = 0;
  int rrt_nodes_seen_ = 0;
  double closest_seen_ = -1.0;
  int goal_paths_seen_ = 0;
  double held_seen_ = 0.0;
  bool stalled_ = false;
};

}  // namespace dexplan
