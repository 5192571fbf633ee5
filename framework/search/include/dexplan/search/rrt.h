#pragma once
/// @file
/// The RRT used for Level-1 expansion and rollout (appendix III, Algorithm 1): one tree shared by the whole
/// search, grown from object poses under environment contact modes by projected forward integration.

#include <cmath>
#include <optional>
#include <vector>

#include "dexplan/sdk/random.h"
#include "dexplan/sdk/termination.h"
#include "dexplan/motion/motion.h"
#include "dexplan/search/checks.h"

namespace dexplan {

/// EXTEND-FEASIBILITY-CHECK (appendix III): which robot contacts the RRT checks each step of an extension with.
enum class ContactFeasibility {
  /// Any feasible robot contacts at each step.
  kAnyContacts,
  /// Keep the robot contacts along the tree and resample them (with a valid relocation) when they fail.
  kKeepContacts,
  /// Any contacts, preferring those the tree holds, then ones a valid relocation reaches from them, before any
  /// feasible ones, so that the contacts along a path chain into a Level-2 plan.
  kChainContacts,
};
/// "any_contacts", "keep_contacts", "chain_contacts": the names task files use.
const char* ContactFeasibilityName(ContactFeasibility feasibility);

struct RrtOptions {
  int max_samples = 50;
  double goal_bias = 0.7;
  double goal_threshold = 0.1;
  /// Extension length limits per RRT step: translation and rotation (radians).
  double extend_translation = 1.0;
  double extend_rotation = 120.0 * M_PI / 180.0;
  Vector3 bounds_lower = Vector3::Constant(-1);
  Vector3 bounds_upper = Vector3::Constant(1);
  /// Sample rotations about this axis only (world frame, unit); none = uniformly on SO(3).
  std::optional<Vector3> rotation_axis;
  ContactFeasibility feasibility = ContactFeasibility::kAnyContacts;
  /// How extensions integrate; its pose metric (translation_weight, rotation_weight) is the search's one metric:
  /// nearest neighbours, the goal test and the plan's distances all use it.
  MotionOptions motion;
};

/// A node of the RRT: an object pose, its environment contacts, and the edge that reached it.
struct RrtNode {
  Pose pose;
  std::vector<ContactPoint> contacts;
  int parent = -1;
  /// The CS mode (index into the parent's modes) the edge from the parent left it in, and the full mode the
  /// extension used (the CS mode with every contact sticking, or CS only).
  int edge_cs_index = -1;
  ContactMode edge_mode;
  /// The integrated poses from the parent (first) to this node (last), with their environment contacts.
  std::vector<Pose> edge_path;
  std::vector<std::vector<ContactPoint>> edge_contacts;
  /// The CS mode the contacts here were moving in when the edge ended (tracked onto these contacts): the
  /// "previous mode" of equation 4.
  ContactMode arrival_mode;
  /// The robot contacts the tree carries here (with keep_contacts), or held the object with at the end of the
  /// edge.
  Placement placement;
  /// The robot contacts each step of the edge was checked with (edge_path.size() - 1 of them).
  std::vector<Placement> edge_placements;
  bool extended_to_goal = false;
  /// On a path already handed to Level 1.
  bool explored = false;
};

class ContactRrt {
 public:
  ContactRrt(const FeasibilityChecker& checker, const Pose& start, const Pose& goal, RrtOptions options);

  int size() const { return static_cast<int>(nodes_.size()); }
  const RrtNode& node(int i) const { return nodes_[static_cast<std::size_t>(i)]; }
  const Pose& goal() const { return goal_; }
  const RrtOptions& options() const { return options_; }

  /// The CS modes of a node's environment contacts (enumerated once).
  const std::vector<ContactMode>& Modes(int node);

  /// RRT-EXPLORE: grows the tree from node `root` leaving it in its CS mode `mode_index`, towards the goal, within
  /// the sample budget and the deadline. Returns the node path [root, ..., a node within the goal threshold] through
  /// nodes not handed out before (it marks them explored), or nothing.
  std::vector<int> Explore(int root, int mode_index, Rng& rng, const Deadline& deadline);

  /// Distance in the search's pose metric.
  double Distance(const Pose& a, const Pose& b) const;

 private:
  struct Subtree;
  Pose SampleRandomPose(Rng& rng) const;
  int Nearest(const Subtree& subtree, const Pose& target, bool skip_extended_to_goal) const;
  /// Tries every mode of `near` (or just the selected one at the root) towards `target`; adds the new nodes.
  void ExtendNode(int near, const Pose& target, Subtree& subtree, Rng& rng, const Deadline& deadline);
  /// EXTEND-FEASIBILITY-CHECK at the start of an extension: the robot contacts to start with, or nothing.
  /// The step goes from the node's pose to `next`.
  std::optional<Placement> StartContacts(int near, const Pose& next, const Twist& velocity, const ContactMode& mode,
                                         Rng& rng) const;
  /// chain_contacts: contacts that make the step from `pose` to `next` feasible and still reach the object at
  /// `next`, reached from `held` by a valid relocation where such are found, else any such contacts.
  std::optional<Placement> ChainedContacts(const Pose& pose, const Pose& next, const Twist& velocity,
                                           const std::vector<ContactPoint>& contacts, const ContactMode& mode,
                                           const Placement& held, Rng& rng) const;
  bool IsDuplicateChild(int parent, const Pose& pose, std::size_t contacts) const;

  const FeasibilityChecker& checker_;
  Pose goal_;
  RrtOptions options_;
  std::vector<RrtNode> nodes_;
  std::vector<std::vector<int>> children_;
  std::vector<std::vector<ContactMode>> modes_;
  std::vector<bool> modes_ready_;
  /// The selected mode of the Explore call in progress.
  int subtree_mode_ = 0;
};

}  // namespace dexplan
