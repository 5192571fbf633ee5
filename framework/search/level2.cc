#include "dexplan/search/level2.h"

#include <algorithm>
#include <cmath>

#include "dexplan/sdk/math.h"
#include "dexplan/modes/contact_modes.h"
#include "mcts.h"

namespace dexplan {

Level2Search::Level2Search(const FeasibilityChecker& checker, std::shared_ptr<const ObjectTrajectory> trajectory,
                           Level2Options options, Placement initial)
    : checker_(checker), trajectory_(std::move(trajectory)), options_(options) {
  reachable_.resize(static_cast<std::size_t>(trajectory_->size()));
  Node root;
  root.timestep = 0;
  root.placement = std::move(initial);
  root.t_max = LastFeasibleTimestep(root.placement, 0);
  furthest_ = root.t_max;
  nodes_.push_back(std::move(root));
}

bool Level2Search::StepValid(const Placement& placement, int t) {
  const std::string key = PlacementKey(placement) + "@" + std::to_string(t);
  if (auto it = step_valid_.find(key); it != step_valid_.end()) return it->second;
  const ObjectTrajectory& traj = *trajectory_;
  bool valid = true;
  if (t == traj.size() - 1) {
    // Holding the object at rest at the goal.
    const auto& env = traj.contacts[static_cast<std::size_t>(t)];
    valid = checker_.RobotHolds(traj.poses[static_cast<std::size_t>(t)], placement) &&
            checker_.MechanicsAllow(traj.poses[static_cast<std::size_t>(t)], Twist::Zero(), env,
                                    ContactMode::AllSticking(env.size()), placement);
  } else {
    const auto& path = traj.step_paths[static_cast<std::size_t>(t)];
    const auto& contacts = traj.step_contacts[static_cast<std::size_t>(t)];
    for (std::size_t j = 0; valid && j + 1 < path.size(); ++j) {
      const Twist twist = BodyTwistTowards(path[j], path[j + 1]);
      valid = checker_.RobotHolds(path[j], placement) &&
              checker_.MechanicsAllow(path[j], twist, contacts[j], ModeOfVelocity(contacts[j], twist), placement);
    }
    valid = valid && checker_.RobotHolds(path.back(), placement);
  }
  step_valid_.emplace(key, valid);
  return valid;
}

int Level2Search::LastFeasibleTimestep(const Placement& placement, int start) {
  int t = start;
  while (t < trajectory_->size() && StepValid(placement, t)) ++t;
  return t - 1;
}

bool Level2Search::IsTerminal(const Node& n) const {
  return n.t_max >= trajectory_->size() - 1 || n.timestep >= trajectory_->size() - 1;
}

const std::vector<std::vector<int>>& Level2Search::Reachable(int t) {
  auto& slot = reachable_[static_cast<std::size_t>(t)];
  if (!slot) slot = checker_.ReachablePoints(trajectory_->poses[static_cast<std::size_t>(t)]);
  return *slot;
}

int Level2Search::AddChild(int parent, int timestep, const Placement& placement) {
  Node child;
  child.timestep = timestep;
  child.placement = placement;
  child.parent = parent;
  child.t_max = LastFeasibleTimestep(placement, timestep);
  child.reach = child.t_max;
  furthest_ = std::max(furthest_, child.t_max);
  const int child_index = static_cast<int>(nodes_.size());
  const int reach = child.reach;
  nodes_.push_back(std::move(child));
  nodes_[static_cast<std::size_t>(parent)].children.push_back(child_index);
  for (int n = parent; n >= 0 && nodes_[static_cast<std::size_t>(n)].reach < reach;
       n = nodes_[static_cast<std::size_t>(n)].parent) {
    nodes_[static_cast<std::size_t>(n)].reach = reach;
  }
  return child_index;
}

int Level2Search::Expand(int index, Rng& rng) {
  const Node node = nodes_[static_cast<std::size_t>(index)];
  const int last = trajectory_->size() - 1;
  // Equation 6: when to relocate, preferring the first timestep the current contacts fail at.
  int t = node.timestep;
  if (node.t_max >= node.timestep) {
    const std::vector<double> w = checker_.task().RelocationTimestepWeights(node.timestep, node.t_max);
    t = node.timestep + 1 + static_cast<int>(rng.Discrete(w));
  } else if (node.parent >= 0) {
    return -1;  // a placement that cannot even start (only the root may be replaced at once)
  }
  t = std::min(t, last);
  const Pose& pose = trajectory_->poses[static_cast<std::size_t>(t)];
  const auto& env = trajectory_->contacts[static_cast<std::size_t>(t)];
  auto is_child = [&](const Placement& candidate) {
    for (int c : node.children) {
      const Node& child = nodes_[static_cast<std::size_t>(c)];
      if (child.timestep == t && child.placement == candidate) return true;
    }
    return false;
  };
  auto add_child = [&](const Placement& candidate) { return AddChild(index, t, candidate); };
  // Whether the relocation holds the object still depends only on which fingers change: screened first, for the
  // candidates that share a verdict, before their (costlier) step checks.
  RelocationMemo memo;
  auto relocates = [&](const Placement& candidate) {
    return checker_.RelocationHoldsStill(pose, env, node.placement, candidate, &memo, /*screen=*/true) &&
           StepValid(candidate, t) &&
           checker_.RelocationFeasible(pose, env, node.placement, candidate, &memo);
  };
  // The contacts the RRT found for this part of the path, first: random placements of many fingers rarely work.
  if (static_cast<std::size_t>(t) < hints_.size()) {
    const Placement& hint = hints_[static_cast<std::size_t>(t)];
    if (!hint.empty() && hint != node.placement && !is_child(hint) && relocates(hint)) return add_child(hint);
  }
  // Equation 5: candidate placements weighted by the task, drawn without replacement until one is valid. A
  // placement sampled several times is one candidate with the sum of its weights: drawn with the same chance as
  // any of its copies, and checked once (a copy of a refused placement is refused too).
  std::vector<Placement> sampled;
  std::vector<double> sampled_weights;
  const auto& reachable = Reachable(t);
  for (int k = 0; k < options_.candidates; ++k) {
    double w = 1.0;
    Placement p = checker_.SampleContacts(pose, reachable, env, node.placement, rng, &w);
    if (p == node.placement) continue;
    sampled.push_back(std::move(p));
    sampled_weights.push_back(w);
  }
  // Copies found by sorting: first[i] is the first sample equal to sample i.
  const std::size_t n = sampled.size();
  std::vector<std::size_t> order(n), first(n), slot(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return sampled[a] < sampled[b]; });
  for (std::size_t i = 0; i < n; ++i) {
    first[order[i]] = i > 0 && sampled[order[i]] == sampled[order[i - 1]] ? first[order[i - 1]] : order[i];
  }
  std::vector<Placement> candidates;
  std::vector<double> weights;
  for (std::size_t i = 0; i < n; ++i) {
    if (first[i] != i) {
      weights[slot[first[i]]] += sampled_weights[i];
      continue;
    }
    slot[i] = candidates.size();
    candidates.push_back(std::move(sampled[i]));
    weights.push_back(sampled_weights[i]);
  }
  // Counted, not summed: a running sum of the weights left can stay above zero by rounding when none is.
  std::size_t left = 0;
  for (double w : weights) left += w > 0.0 ? 1 : 0;
  for (; left > 0; --left) {
    const std::size_t k = rng.Discrete(weights);
    weights[k] = 0.0;
    const Placement& candidate = candidates[k];
    if (is_child(candidate) || !relocates(candidate)) continue;
    return add_child(candidate);
  }
  return -1;
}

bool Level2Search::AddCandidatePath(const std::vector<TimedPlacement>& path) {
  int index = 0;
  for (const TimedPlacement& step : path) {
    const Node node = nodes_[static_cast<std::size_t>(index)];
    if (step.placement == node.placement) continue;
    const int t = step.timestep;
    // The current placement must hold up to t, and the new one start there; only the root may be replaced at once,
    // at its own timestep, without holding a step (as Expand does).
    const bool replaced_at_once = node.parent < 0 && t == node.timestep;
    if (t < node.timestep || (!replaced_at_once && node.t_max < t - 1) || t >= trajectory_->size()) return false;
    int child_index = -1;
    for (int c : node.children) {
      const Node& child = nodes_[static_cast<std::size_t>(c)];
      if (child.timestep == t && child.placement == step.placement) child_index = c;
    }
    if (child_index < 0) {
      const Pose& pose = trajectory_->poses[static_cast<std::size_t>(t)];
      const auto& env = trajectory_->contacts[static_cast<std::size_t>(t)];
      if (!StepValid(step.placement, t) || !checker_.RelocationFeasible(pose, env, node.placement, step.placement)) {
        return false;
      }
      child_index = AddChild(index, t, step.placement);
    }
    index = child_index;
  }
  if (!IsTerminal(nodes_[static_cast<std::size_t>(index)]) || index == 0) return false;
  const double reward = Evaluate(index);
  Backpropagate(index, reward);
  return nodes_[static_cast<std::size_t>(index)].t_max >= trajectory_->size() - 1;
}

int Level2Search::Select(int index, Rng& rng) {
  const Node& node = nodes_[static_cast<std::size_t>(index)];
  const double lambda_v = checker_.task().Level2ValueEstimate();
  double best_u = -1.0;
  int best = -1;
  for (int c : node.children) {
    const Node& child = nodes_[static_cast<std::size_t>(c)];
    if (child.dead) continue;
    const double u = child.value + lambda_v + options_.eta * std::sqrt(static_cast<double>(node.visits)) /
                                                  (1.0 + child.visits);
    if (u > best_u) {
      best_u = u;
      best = c;
    }
  }
  const double u_new = options_.eta * std::sqrt(static_cast<double>(node.visits));
  if (best >= 0 && u_new < best_u) return best;
  const int expanded = Expand(index, rng);
  return expanded >= 0 ? expanded : best;
}

double Level2Search::Evaluate(int index) {
  Node& node = nodes_[static_cast<std::size_t>(index)];
  if (node.t_max < trajectory_->size() - 1) return 0.0;
  if (node.reward_known) return node.reward;
  const std::vector<TimedPlacement> path = PathTo(index);
  PathSummary summary;
  summary.object_poses = trajectory_->poses;
  summary.environment_contacts = trajectory_->contacts;
  summary.num_fingers = checker_.num_fingers();
  summary.object_center = checker_.world().ObjectCenter();
  summary.start = trajectory_->poses.front();
  summary.goal = trajectory_->poses.back();
  summary.last_feasible_timestep = node.t_max;
  for (const auto& p : path) {
    ContactPlacement c;
    c.timestep = p.timestep;
    c.surface_points = p.placement;
    c.contacts = checker_.ToRobotContacts(p.placement);
    summary.robot_path.push_back(std::move(c));
  }
  Features features = checker_.task().Level2Features(summary);
  node.reward = checker_.task().Level2Reward(features);
  node.reward_known = true;
  if (!best_.found || node.reward > best_.reward) {
    best_.found = true;
    best_.reward = node.reward;
    best_.features = std::move(features);
    best_.placements = path;
  }
  return node.reward;
}

void Level2Search::Backpropagate(int index, double reward) { BackpropagateMean(nodes_, index, reward); }

void Level2Search::Grow(int from, int iterations, Rng& rng, const Deadline& deadline) {
  for (int it = 0; it < iterations && !deadline.Expired(); ++it) {
    int node = from;
    for (int depth = 0; depth < options_.max_depth && !IsTerminal(nodes_[static_cast<std::size_t>(node)]); ++depth) {
      const int next = Select(node, rng);
      if (next < 0) break;
      node = next;
    }
    Backpropagate(node, Evaluate(node));
  }
}

int Level2Search::BestChild(int index) const {
  // The best value first (a complete plan below); while no child has one, the child whose subtree holds the object
  // furthest along the path (ties to the first): with only zero values, their order says nothing.
  int best = -1;
  for (int c : nodes_[static_cast<std::size_t>(index)].children) {
    const Node& child = nodes_[static_cast<std::size_t>(c)];
    if (child.dead) continue;
    if (best < 0) {
      best = c;
      continue;
    }
    const Node& b = nodes_[static_cast<std::size_t>(best)];
    if (child.value > b.value || (child.value == b.value && b.value <= 0.0 && child.reach > b.reach)) best = c;
  }
  return best;
}

std::vector<TimedPlacement> Level2Search::PathTo(int index) const {
  std::vector<TimedPlacement> path;
  for (int n = index; n >= 0; n = nodes_[static_cast<std::size_t>(n)].parent) {
    path.push_back({nodes_[static_cast<std::size_t>(n)].timestep, nodes_[static_cast<std::size_t>(n)].placement});
  }
  std::reverse(path.begin(), path.end());
  return path;
}

RobotPlan Level2Search::Search(int first_iterations, int iterations, Rng& rng, const Deadline& deadline) {
  if (IsTerminal(nodes_[0])) {
    Evaluate(0);
    return best_;
  }
  const std::uint64_t started = checker_.work();
  std::uint64_t backtrack_limit = 0;  // set at the first dead end
  int cur = 0;
  Grow(cur, first_iterations, rng, deadline);
  // A committed placement none of whose children gets any further is a dead end: it is set aside, and the search
  // backs up to its parent and grows that again, at most once per timestep of the path and, after the first few
  // times, only while it has made at most half as many checks again as it took to reach its first dead end: where
  // a grow is costly (a relocation planner), a path Level 2 cannot hold must not take the whole budget.
  constexpr int kFreeBacktracks = 4;
  int backtracks = 0;
  while (!deadline.Expired()) {
    const int next = BestChild(cur);
    if (next < 0) {
      if (backtracks == 0) backtrack_limit = checker_.work() + (checker_.work() - started) / 2;
      if (cur == 0 || backtracks >= trajectory_->size() ||
          (backtracks >= kFreeBacktracks && checker_.work() > backtrack_limit)) {
        break;
      }
      nodes_[static_cast<std::size_t>(cur)].dead = true;
      cur = nodes_[static_cast<std::size_t>(cur)].parent;
      ++backtracks;
      Grow(cur, iterations, rng, deadline);
      continue;
    }
    cur = next;
    if (IsTerminal(nodes_[static_cast<std::size_t>(cur)])) break;
    Grow(cur, iterations, rng, deadline);
  }
  return best_;
}

}  // namespace dexplan
