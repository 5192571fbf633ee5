#include "dexplan/search/rrt.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dexplan/sdk/math.h"
#include "dexplan/modes/contact_modes.h"

namespace dexplan {

const char* ContactFeasibilityName(ContactFeasibility feasibility) {
  switch (feasibility) {
    case ContactFeasibility::kAnyContacts: return "any_contacts";
    case ContactFeasibility::kKeepContacts: return "keep_contacts";
    case ContactFeasibility::kChainContacts: return "chain_contacts";
  }
  return "?";
}

// The nodes reachable from the root of an Explore call through its selected mode, with a flag for those on a
// branch already handed out (their descendants are not extended again, so each path is new).
struct ContactRrt::Subtree {
  int root = 0;
  std::vector<int> nodes;
  std::vector<bool> blocked;  // parallel to nodes

  void Add(int node, bool is_blocked) {
    nodes.push_back(node);
    blocked.push_back(is_blocked);
  }
};

ContactRrt::ContactRrt(const FeasibilityChecker& checker, const Pose& start, const Pose& goal, RrtOptions options)
    : checker_(checker), goal_(goal), options_(std::move(options)) {
  RrtNode root;
  root.pose = start;
  root.contacts = checker_.world().EnvironmentContacts(start);
  root.placement = Placement(static_cast<std::size_t>(checker_.num_fingers()), -1);
  nodes_.push_back(std::move(root));
  children_.emplace_back();
  modes_.emplace_back();
  modes_ready_.push_back(false);
}

double ContactRrt::Distance(const Pose& a, const Pose& b) const {
  return PoseDistance(a, b, options_.motion.translation_weight, options_.motion.rotation_weight);
}

const std::vector<ContactMode>& ContactRrt::Modes(int node) {
  const auto i = static_cast<std::size_t>(node);
  if (!modes_ready_[i]) {
    modes_[i] = EnumerateCsModes(nodes_[i].contacts);
    modes_ready_[i] = true;
  }
  return modes_[i];
}

Pose ContactRrt::SampleRandomPose(Rng& rng) const {
  Pose p;
  for (int k = 0; k < 3; ++k) p.position[k] = rng.Uniform(options_.bounds_lower[k], options_.bounds_upper[k]);
  if (options_.rotation_axis) {
    p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(rng.Uniform(-M_PI, M_PI), *options_.rotation_axis));
  } else {
    p.orientation = rng.UniformRotation();
  }
  return p;
}

int ContactRrt::Nearest(const Subtree& subtree, const Pose& target, bool skip_extended_to_goal) const {
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < subtree.nodes.size(); ++k) {
    if (subtree.blocked[k]) continue;
    const int n = subtree.nodes[k];
    if (skip_extended_to_goal && node(n).extended_to_goal) continue;
    const double d = Distance(node(n).pose, target);
    if (d < best_distance) {
      best_distance = d;
      best = n;
    }
  }
  return best;
}

bool ContactRrt::IsDuplicateChild(int parent, const Pose& pose, std::size_t contacts) const {
  for (int c : children_[static_cast<std::size_t>(parent)]) {
    if (node(c).contacts.size() == contacts && Distance(node(c).pose, pose) < 1e-2) return true;
  }
  return false;
}

std::optional<Placement> ContactRrt::ChainedContacts(const Pose& pose, const Pose& next, const Twist& velocity,
                                                     const std::vector<ContactPoint>& contacts, const ContactMode& mode,
                                                     const Placement& held, Rng& rng) const {
  if (auto chained = checker_.FindFeasibleContacts(pose, velocity, contacts, mode, held, rng, &held, &next)) {
    return chained;
  }
  return checker_.FindFeasibleContacts(pose, velocity, contacts, mode, held, rng, nullptr, &next);
}

std::optional<Placement> ContactRrt::StartContacts(int near, const Pose& next, const Twist& velocity,
                                                   const ContactMode& mode, Rng& rng) const {
  const RrtNode& n = node(near);
  if (options_.feasibility == ContactFeasibility::kChainContacts && !checker_.IsEmpty(n.placement)) {
    if (checker_.StepFeasible(n.pose, velocity, n.contacts, mode, n.placement) &&
        checker_.RobotHolds(next, n.placement)) {
      return n.placement;
    }
    return ChainedContacts(n.pose, next, velocity, n.contacts, mode, n.placement, rng);
  }
  if (options_.feasibility != ContactFeasibility::kKeepContacts || checker_.IsEmpty(n.placement)) {
    const bool chain = options_.feasibility == ContactFeasibility::kChainContacts;
    return checker_.FindFeasibleContacts(n.pose, velocity, n.contacts, mode, n.placement, rng, nullptr,
                                         chain ? &next : nullptr);
  }
  if (checker_.StepFeasible(n.pose, velocity, n.contacts, mode, n.placement)) return n.placement;
  // The kept contacts fail: feasible ones reachable from them by a valid relocation.
  return checker_.FindFeasibleContacts(n.pose, velocity, n.contacts, mode, n.placement, rng, &n.placement);
}

void ContactRrt::ExtendNode(int near, const Pose& target, Subtree& subtree, Rng& rng, const Deadline& deadline) {
  const int mode_count = static_cast<int>(Modes(near).size());
  std::vector<int> cs_list;
  if (near == subtree.root) {
    cs_list.push_back(-1);  // replaced below by the selected mode
  } else {
    for (int i = 0; i < mode_count; ++i) cs_list.push_back(i);
  }
  for (int cs_index : cs_list) {
    if (deadline.Expired()) return;
    const int cs = cs_index < 0 ? subtree_mode_ : cs_index;
    const ContactMode cs_mode = Modes(near)[static_cast<std::size_t>(cs)];
    const ContactMode sticking(cs_mode.states, std::vector<SlidingDirection>(cs_mode.size()));
    for (const ContactMode* mode : {&sticking, &cs_mode}) {
      const RrtNode& from = node(near);
      const Twist towards = BodyTwistTowards(from.pose, target);
      if (VelocityUnderMode(from.contacts, *mode, towards).norm() < 1e-6) continue;
      // EXTEND-FEASIBILITY-CHECK on each step as made: the first finds the robot contacts to start with (kept
      // ones, or new ones), later ones require the current contacts to keep working and, when they fail, find
      // new ones (any feasible ones; with keep_contacts the robot relocates at nodes only, so the extension ends
      // there and Level 2 has a timestep to relocate at: the next extension starts with the relocation).
      //
      // With chain_contacts the contacts of a step must also reach the object where the step ends, as Level 2
      // requires of them: the robot changes contacts with the object where the last step with the old ones ended,
      // so the old ones still hold it there, and a carried sequence of contacts passes Level 2 as it stands. The
      // current contacts are then known to reach each step's first pose (the previous step's end).
      const bool chain = options_.feasibility == ContactFeasibility::kChainContacts;
      std::optional<Placement> placement;
      std::vector<std::pair<Pose, Placement>> changes;  // where each new placement took over
      const StepCheck check = [&](const Pose& pose, const Pose& next, const Twist& velocity,
                                  const std::vector<ContactPoint>& contacts, const ContactMode& step_mode) {
        if (deadline.Expired()) return false;
        if (!placement) {
          placement = StartContacts(near, next, velocity, step_mode, rng);
          if (placement) changes.emplace_back(pose, *placement);
          return placement.has_value();
        }
        if (chain ? checker_.MechanicsAllow(pose, velocity, contacts, step_mode, *placement) &&
                        checker_.RobotHolds(next, *placement)
                  : checker_.StepFeasible(pose, velocity, contacts, step_mode, *placement)) {
          return true;
        }
        if (options_.feasibility == ContactFeasibility::kKeepContacts) return false;
        // Mid-edge, chain_contacts changes contacts only by a valid relocation, so that Level 2 can keep the
        // carried sequence; where there is none the extension ends, and the next one may start from any contacts
        // (StartContacts), leaving Level 2 a timestep to relocate at on its own.
        const Placement held = *placement;
        const auto found =
            chain ? checker_.FindFeasibleContacts(pose, velocity, contacts, step_mode, held, rng, &held, &next)
                  : checker_.FindFeasibleContacts(pose, velocity, contacts, step_mode, held, rng);
        if (!found) return false;
        placement = *found;
        changes.emplace_back(pose, *placement);
        return true;
      };
      ExtendResult result = ExtendWithContactMode(checker_.world(), from.pose, from.contacts, target, *mode, check,
                                                  options_.motion);
      // The contacts must also hold the object where the extension ends (Level 2 checks the end of each step).
      while (placement && result.path.size() >= 2 && !checker_.RobotHolds(result.path.back(), *placement)) {
        result.path.pop_back();
        result.path_contacts.pop_back();
        result.contacts = result.path_contacts.back();
        result.reason = StopReason::kInfeasible;
      }
      // A node needs progress: more than one step, or one step that touched something new.
      if (result.path.size() < 2 || (result.path.size() == 2 && result.reason != StopReason::kNewContact)) continue;
      if (IsDuplicateChild(near, result.path.back(), result.contacts.size())) continue;
      RrtNode child;
      child.pose = result.path.back();
      child.contacts = std::move(result.contacts);
      child.arrival_mode = CsPart(result.mode);
      child.parent = near;
      child.edge_cs_index = cs;
      child.edge_mode = *mode;
      child.edge_path = std::move(result.path);
      child.edge_contacts = std::move(result.path_contacts);
      child.placement = *placement;
      // Each step's placement: the latest that took over at or before the step's first pose.
      child.edge_placements.reserve(child.edge_path.size() - 1);
      std::size_t c = 0;
      for (std::size_t j = 0; j + 1 < child.edge_path.size(); ++j) {
        const Pose& at = child.edge_path[j];
        while (c + 1 < changes.size() && changes[c + 1].first.position == at.position &&
               changes[c + 1].first.orientation.coeffs() == at.orientation.coeffs()) {
          ++c;
        }
        child.edge_placements.push_back(changes.empty() ? *placement : changes[c].second);
      }
      const int index = size();
      nodes_.push_back(std::move(child));
      children_.emplace_back();
      modes_.emplace_back();
      modes_ready_.push_back(false);
      children_[static_cast<std::size_t>(near)].push_back(index);
      subtree.Add(index, false);
    }
  }
}

std::vector<int> ContactRrt::Explore(int root, int mode_index, Rng& rng, const Deadline& deadline) {
  nodes_[static_cast<std::size_t>(root)].explored = false;
  subtree_mode_ = mode_index;
  // The subtree: the root and every node below it reached through the selected mode; branches handed out before
  // are blocked (node indices grow from parents to children, so one pass in index order suffices).
  Subtree subtree;
  subtree.root = root;
  subtree.Add(root, false);
  std::vector<int> in_subtree(nodes_.size(), -1);  // position in subtree.nodes, or -1
  in_subtree[static_cast<std::size_t>(root)] = 0;
  for (int i = root + 1; i < size(); ++i) {
    const RrtNode& n = node(i);
    if (n.parent < 0 || in_subtree[static_cast<std::size_t>(n.parent)] < 0) continue;
    if (n.parent == root && n.edge_cs_index != mode_index) continue;
    const bool blocked = n.explored || (n.parent != root && subtree.blocked[static_cast<std::size_t>(
                                                                in_subtree[static_cast<std::size_t>(n.parent)])]);
    in_subtree[static_cast<std::size_t>(i)] = static_cast<int>(subtree.nodes.size());
    subtree.Add(i, blocked);
  }

  bool first_goal_extension = true;
  for (int sample = 0; sample < options_.max_samples; ++sample) {
    if (deadline.Expired()) break;
    int near = -1;
    Pose target = goal_;
    if (rng.Uniform01() < options_.goal_bias) {
      near = first_goal_extension ? root : Nearest(subtree, goal_, true);
      first_goal_extension = false;
      if (near < 0) continue;
      nodes_[static_cast<std::size_t>(near)].extended_to_goal = true;
    } else if (rng.Bernoulli(0.5)) {
      target = SampleRandomPose(rng);
      near = Nearest(subtree, target, false);
      if (near < 0) return {};  // every branch is blocked
    } else {
      // Extend another node of this subtree towards the goal: one clearly farther than the nearest.
      const int nearest = Nearest(subtree, goal_, true);
      if (nearest < 0) continue;
      const double d0 = Distance(node(nearest).pose, goal_);
      for (int attempt = 0; attempt < 50 && near < 0; ++attempt) {
        const std::size_t k = rng.UniformInt(subtree.nodes.size());
        const int candidate = subtree.nodes[k];
        if (subtree.blocked[k] || node(candidate).extended_to_goal) continue;
        if (Distance(node(candidate).pose, goal_) > d0 + 0.1) near = candidate;
      }
      if (near < 0) continue;
    }
    Pose steered = SteerTowards(node(near).pose, target, options_.extend_translation, options_.extend_rotation);
    // A target touching the environment is put on it (zero gap), so that motions along surfaces aim along them.
    if (const auto touching = checker_.world().EnvironmentContacts(steered); !touching.empty()) {
      Pose projected = steered;
      std::vector<ContactPoint> contacts;
      if (ProjectToContactsMaintained(checker_.world(), touching, projected, contacts, options_.motion)) steered = projected;
    }
    ExtendNode(near, steered, subtree, rng, deadline);

    const int best = Nearest(subtree, goal_, false);
    if (best >= 0 && Distance(node(best).pose, goal_) <= options_.goal_threshold) {
      std::vector<int> path;
      for (int n = best; n != root; n = node(n).parent) path.push_back(n);
      path.push_back(root);
      std::reverse(path.begin(), path.end());
      for (int n : path) nodes_[static_cast<std::size_t>(n)].explored = true;
      return path;
    }
  }
  return {};
}

}  // namespace dexplan
