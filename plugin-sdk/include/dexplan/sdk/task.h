#pragma once
/// @file
/// The task-design interface (appendix I-C.2): task features, the Level-1 and Level-2 rewards, the action
/// probabilities (equations 4, 5, 6) and the value estimates with the lambda rule.

#include <string>
#include <vector>

#include "dexplan/sdk/plugin.h"
#include "dexplan/sdk/types.h"

DEXPLAN_SDK_NAMESPACE_BEGIN

/// A named task feature value.
struct DEXPLAN_SDK_API Feature {
  std::string name;
  double value = 0.0;
};
using Features = std::vector<Feature>;

/// The value of the named feature in `features`. @throws ContractError when it is missing.
DEXPLAN_SDK_API double FeatureValue(const Features& features, const std::string& name);

/// One robot-contact placement of a Level-2 path: from `timestep` of the object trajectory on, the fingers are at
/// `contacts` (surface point index per finger, -1 for none).
struct DEXPLAN_SDK_API ContactPlacement {
  int timestep = 0;
  std::vector<int> surface_points;
  RobotContacts contacts;
};

/// What the task sees of a candidate plan when it evaluates it.
struct DEXPLAN_SDK_API PathSummary {
  /// The object path: Level-1 states, or the (possibly refined) trajectory Level 2 worked on.
  std::vector<Pose> object_poses;
  /// The environment contacts at each pose (object frame).
  std::vector<std::vector<ContactPoint>> environment_contacts;
  /// The Level-2 path: the root placement first, then one per relocation. Empty when Level 2 did not run.
  std::vector<ContactPlacement> robot_path;
  /// The last timestep the final placement can hold (Level 2's t_max), or -1.
  int last_feasible_timestep = -1;
  Pose start;
  Pose goal;
  /// The pose metric of the search: translation_weight * |dp| + rotation_weight * angle.
  double translation_weight = 1.0;
  double rotation_weight = 1.0;
  int num_fingers = 0;
  /// The object's geometric centre (object frame).
  Vector3 object_center = Vector3::Zero();
};

/// A candidate set of robot contacts for a Level-2 action.
struct DEXPLAN_SDK_API ContactCandidate {
  int timestep = 0;
  RobotContacts contacts;
  /// Environment contacts at that timestep (object frame).
  std::vector<ContactPoint> environment_contacts;
  Vector3 object_center = Vector3::Zero();
};

class DEXPLAN_SDK_API Task : public Plugin {
 public:
  static constexpr const char* kInterfaceName = "dexplan::Task";
  static constexpr std::uint32_t kInterfaceVersion = 1;

  ~Task() override;

  /// The Level-1 features of a complete plan (Table I and any task-specific ones). @pre non-empty object path.
  Features Level1Features(const PathSummary& path) const;
  /// The Level-1 reward of those features, in [0, 1].
  double Level1Reward(const Features& features) const;
  /// The Level-2 features of a robot-contact plan over an object trajectory.
  Features Level2Features(const PathSummary& path) const;
  /// The Level-2 reward of those features, in [0, 1].
  double Level2Reward(const Features& features) const;

  /// Equation 4: the prior of each contact mode at a Level-1 pose node, given the mode chosen at the previous pose
  /// (-1 for none). Non-negative, sums to 1. @pre num_modes > 0, -1 <= previous_mode < num_modes.
  std::vector<double> ModeProbabilities(int num_modes, int previous_mode) const;
  /// The prior of each child of a Level-1 mode node (default uniform). Sums to 1. @pre num_children > 0.
  std::vector<double> ChildProbabilities(int num_children) const;
  /// Equation 6: the weight of relocating at each timestep current+1 .. t_max+1 (t_max + 1 - current entries),
  /// where t_max is the last timestep the current contacts can hold. Non-negative, not all zero.
  /// @pre last_feasible_timestep >= current_timestep >= 0.
  std::vector<double> RelocationTimestepWeights(int current_timestep, int last_feasible_timestep) const;
  /// Equation 5's weight of a candidate set of robot contacts (default 1; e.g. a grasp-quality weight). >= 0.
  double ContactCandidateWeight(const ContactCandidate& candidate) const;
  /// The Level-1 value estimate of a node: positive when a Level-2 search got past it (appendix II-A.7).
  double Level1ValueEstimate(bool level2_passed_node) const;
  /// Lambda, the weight of the value estimate: 0 until a positive reward was found, then 1 (appendix I-C.3).
  double ValueEstimateWeight(bool positive_reward_found) const;
  /// The Level-2 value estimate of a node (default 0).
  double Level2ValueEstimate() const;

 protected:
  Task();
  virtual Features DoLevel1Features(const PathSummary& path) const = 0;
  virtual double DoLevel1Reward(const Features& features) const = 0;
  virtual Features DoLevel2Features(const PathSummary& path) const = 0;
  virtual double DoLevel2Reward(const Features& features) const = 0;
  virtual std::vector<double> DoModeProbabilities(int num_modes, int previous_mode) const = 0;
  virtual std::vector<double> DoChildProbabilities(int num_children) const;
  virtual std::vector<double> DoRelocationTimestepWeights(int current_timestep, int last_feasible_timestep) const = 0;
  virtual double DoContactCandidateWeight(const ContactCandidate& candidate) const;
  virtual double DoLevel1ValueEstimate(bool level2_passed_node) const = 0;
  virtual double DoValueEstimateWeight(bool positive_reward_found) const = 0;
  virtual double DoLevel2ValueEstimate() const;

 private:
  void CheckProbabilities(const char* method, const std::vector<double>& p, std::size_t expected_size,
                          bool normalised) const;
  void CheckUnitInterval(const char* method, double value) const;
  void CheckFeatures(const char* method, const Features& features) const;
};

DEXPLAN_SDK_NAMESPACE_END
