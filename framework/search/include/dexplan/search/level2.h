#pragma once
/// @file
/// Level 2: MCTS over robot contacts along a fixed object trajectory (appendix I-C.2, II-A.5, equations 5 and 6).
/// It plans relocation transitions, when to relocate and where to, not a contact at every step: a state is
/// (timestep, placement), an action relocates to a new placement at a later timestep, and a placement holds from
/// its timestep until the last timestep it stays feasible (t_max).

#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "dexplan/sdk/random.h"
#include "dexplan/sdk/termination.h"
#include "dexplan/search/checks.h"

namespace dexplan {

/// The object trajectory Level 2 works on: T timesteps, and the integrated motion between consecutive ones.
struct ObjectTrajectory {
  std::vector<Pose> poses;
  std::vector<std::vector<ContactPoint>> contacts;
  /// For each step t -> t+1 (T - 1 of them): the poses from poses[t] (first) to poses[t+1] (last), and the
  /// environment contacts at each.
  std::vector<std::vector<Pose>> step_paths;
  std::vector<std::vector<std::vector<ContactPoint>>> step_contacts;
  /// For each timestep, the index of the Level-1 state it belongs to (refinement adds timesteps inside edges).
  std::vector<int> level1_state;
  /// For each step: the robot contacts the RRT checked it with (empty where it recorded none).
  std::vector<Placement> step_placements;

  int size() const { return static_cast<int>(poses.size()); }
};

/// One placement of a Level-2 plan: from `timestep` on, the fingers are at `placement`.
struct TimedPlacement {
  int timestep = 0;
  Placement placement;
};

struct RobotPlan {
  bool found = false;
  /// The root placement first, then one per relocation, in increasing timestep.
  std::vector<TimedPlacement> placements;
  double reward = 0.0;
  Features features;
};

struct Level2Options {
  double eta = 0.1;
  /// Longest descent of one iteration.
  int max_depth = 10;
  /// Candidate placements drawn per action (equation 5 weights over them).
  int candidates = 300;
};

class Level2Search {
 public:
  /// @param initial the placement at timestep 0 (all -1: no finger touches at the start)
  Level2Search(const FeasibilityChecker& checker, std::shared_ptr<const ObjectTrajectory> trajectory,
               Level2Options options, Placement initial);

  /// Runs `first_iterations` MCTS iterations from the root, then commits to the best child and runs `iterations`
  /// more from there, and so on until a terminal state; can be called again to search more (the tree is kept).
  /// The best child is the one of best value, or while none has any, the one whose subtree holds the object
  /// furthest; from a dead end (no child) the commits back up one placement and grow there again, at most as many
  /// times as the path has timesteps and, after the first four, only while the checks made since the first dead
  /// end are at most half of those made before it.
  /// Returns the best complete plan found so far (found = false if none).
  RobotPlan Search(int first_iterations, int iterations, Rng& rng, const Deadline& deadline);

  /// Adds a known placement sequence to the tree (the robot contacts the RRT carried along the trajectory, with
  /// keep_contacts), each relocation checked as an action would be; a complete one is evaluated and backed up.
  /// Returns whether it was complete and valid.
  bool AddCandidatePath(const std::vector<TimedPlacement>& path);

  /// Placements known to work somewhere near each timestep (the contacts the RRT used on the edge a timestep
  /// belongs to): an action relocating at timestep t tries hints[t] before the sampled candidates.
  void SetHints(std::vector<Placement> hints) { hints_ = std::move(hints); }

  /// The furthest timestep any placement sequence found so far can hold the object to (-1 for none).
  int furthest_timestep() const { return furthest_; }
  const ObjectTrajectory& trajectory() const { return *trajectory_; }

  /// Whether `placement` can hold the object over step t -> t+1 (at every integrated pose), or at rest at the
  /// last timestep.
  bool StepValid(const Placement& placement, int t);
  /// The last timestep a placement starting at `start` holds the object to: start - 1 if not even its first step.
  int LastFeasibleTimestep(const Placement& placement, int start);

 private:
  struct Node {
    int timestep = 0;
    Placement placement;
    int t_max = -1;
    /// The largest t_max in the subtree (the node's own included): how far along the path it gets.
    int reach = -1;
    /// A dead end the commits backed out of: never selected or committed to again.
    bool dead = false;
    int parent = -1;
    std::vector<int> children;
    int visits = 0;
    double value = 0.0;
    bool reward_known = false;
    double reward = 0.0;
  };

  bool IsTerminal(const Node& n) const;
  /// Adds the child (timestep, placement) of `parent`, with its t_max, and passes its reach up.
  int AddChild(int parent, int timestep, const Placement& placement);
  /// Picks the child to descend to, or samples a new action; -1 when there is none.
  int Select(int node, Rng& rng);
  /// Samples a new action from `node` (equation 6 for the timestep, equation 5 over candidate placements) and
  /// adds the child; -1 when no valid candidate was found.
  int Expand(int node, Rng& rng);
  double Evaluate(int node);
  void Backpropagate(int node, double reward);
  void Grow(int from, int iterations, Rng& rng, const Deadline& deadline);
  int BestChild(int node) const;
  std::vector<TimedPlacement> PathTo(int node) const;
  const std::vector<std::vector<int>>& Reachable(int t);

  const FeasibilityChecker& checker_;
  std::shared_ptr<const ObjectTrajectory> trajectory_;
  Level2Options options_;
  std::vector<Node> nodes_;
  int furthest_ = -1;
  RobotPlan best_;
  std::unordered_map<std::string, bool> step_valid_;
  std::vector<Placement> hints_;
  std::vector<std::optional<std::vector<std::vector<int>>>> reachable_;
};

}  // namespace dexplan
