#include "dexplan/search/level1.h"

#include <algorithm>
#include <cmath>

#include "dexplan/sdk/math.h"
#include "mcts.h"

namespace dexplan {

namespace {
double Seconds(Deadline::Clock::time_point since) {
  return std::chrono::duration<double>(Deadline::Clock::now() - since).count();
}
}  // namespace

std::shared_ptr<ObjectTrajectory> MakeTrajectory(const ContactRrt& rrt, const std::vector<int>& nodes,
                                                 double refine_distance, bool at_contact_changes) {
  auto t = std::make_shared<ObjectTrajectory>();
  const RrtNode& first = rrt.node(nodes.front());
  t->poses.push_back(first.pose);
  t->contacts.push_back(first.contacts);
  t->level1_state.push_back(0);
  for (std::size_t k = 1; k < nodes.size(); ++k) {
    const RrtNode& n = rrt.node(nodes[k]);
    const auto& path = n.edge_path;
    const auto& contacts = n.edge_contacts;
    const auto& placements = n.edge_placements;
    // placements[j]: the contacts the RRT checked step j (path[j] to path[j + 1]) with.
    const bool per_step = at_contact_changes && !placements.empty() && placements.size() + 1 == path.size();
    const bool chain = rrt.options().feasibility == ContactFeasibility::kChainContacts;
    auto changes_at = [&](std::size_t j) { return j < placements.size() && placements[j - 1] != placements[j]; };
    std::size_t begin = 0;
    for (std::size_t j = 1; j < path.size(); ++j) {
      const bool end = j + 1 == path.size();
      // A timestep where the RRT changed the robot contacts, so that Level 2 can relocate there (otherwise a
      // step's contacts are those the edge ended with). With chain_contacts the old contacts still held the
      // object there. Otherwise they may not have (they stopped working at that pose): a timestep one pose
      // before too, the last they were checked at, so that Level 2 can relocate before the step they failed on.
      const bool changed = per_step && (changes_at(j) || (!chain && changes_at(j + 1)));
      const bool split = changed || (refine_distance > 0 && rrt.Distance(path[begin], path[j]) >= refine_distance);
      if (!end && !split) continue;
      // The contacts to try first on this step: with chain_contacts those of its first pose (the RRT checked
      // them at its end too); otherwise those checked at its last pose (the new ones on the step into a change).
      t->step_placements.push_back(!per_step ? n.placement
                                   : chain   ? placements[begin]
                                             : placements[std::min(j, placements.size() - 1)]);
      t->step_paths.emplace_back(path.begin() + static_cast<std::ptrdiff_t>(begin),
                                 path.begin() + static_cast<std::ptrdiff_t>(j + 1));
      t->step_contacts.emplace_back(contacts.begin() + static_cast<std::ptrdiff_t>(begin),
                                    contacts.begin() + static_cast<std::ptrdiff_t>(j + 1));
      t->poses.push_back(path[j]);
      t->contacts.push_back(contacts[j]);
      t->level1_state.push_back(end ? static_cast<int>(k) : static_cast<int>(k) - 1);
      begin = j;
    }
  }
  return t;
}

Level1Search::Level1Search(const FeasibilityChecker& checker, ContactRrt& rrt, Level1Options options,
                           Placement initial_contacts)
    : checker_(checker), rrt_(rrt), options_(std::move(options)), initial_(std::move(initial_contacts)) {
  Node root;
  root.is_pose = true;
  root.rrt_node = 0;
  nodes_.push_back(root);
}

int Level1Search::AddNode(Node node) {
  nodes_.push_back(std::move(node));
  const int index = static_cast<int>(nodes_.size()) - 1;
  if (nodes_.back().parent >= 0) nodes_[static_cast<std::size_t>(nodes_.back().parent)].children.push_back(index);
  return index;
}

bool Level1Search::IsTerminal(int index) const {
  const Node& n = nodes_[static_cast<std::size_t>(index)];
  return n.is_pose && n.leaf;
}

double Level1Search::Lambda() const { return checker_.task().ValueEstimateWeight(positive_found_); }

int Level1Search::SelectMode(int pose_node) {
  const int rrt_node = nodes_[static_cast<std::size_t>(pose_node)].rrt_node;
  const std::vector<ContactMode>& modes = rrt_.Modes(rrt_node);
  // Mode children are made once, in mode order.
  if (nodes_[static_cast<std::size_t>(pose_node)].children.empty()) {
    for (std::size_t m = 0; m < modes.size(); ++m) {
      Node child;
      child.is_pose = false;
      child.rrt_node = rrt_node;
      child.mode_index = static_cast<int>(m);
      child.parent = pose_node;
      AddNode(child);
    }
  }
  // Equation 4: the mode the object arrived in is preferred.
  int previous = -1;
  const ContactMode& arrival = rrt_.node(rrt_node).arrival_mode;
  for (std::size_t m = 0; m < modes.size(); ++m) {
    if (modes[m] == arrival) previous = static_cast<int>(m);
  }
  const std::vector<double> prior = checker_.task().ModeProbabilities(static_cast<int>(modes.size()), previous);
  const Node& node = nodes_[static_cast<std::size_t>(pose_node)];
  const double lambda = Lambda();
  double best_u = -1.0;
  int best = -1;
  for (std::size_t k = 0; k < node.children.size(); ++k) {
    const Node& c = nodes_[static_cast<std::size_t>(node.children[k])];
    const double u = c.value + lambda * c.value_estimate +
                     options_.eta * prior[k] * std::sqrt(static_cast<double>(node.visits)) / (1.0 + c.visits);
    if (u > best_u) {
      best_u = u;
      best = node.children[k];
    }
  }
  return best;
}

int Level1Search::SelectChild(int mode_node) {
  const Node& node = nodes_[static_cast<std::size_t>(mode_node)];
  const int n = static_cast<int>(node.children.size());
  // Progressive widening: keep exploring new children while there are few of them for the visits.
  if (n + node.invalid_attempts <= std::pow(node.visits + 1.0, options_.widening_alpha) - 1.0) return -1;
  if (n == 0) return -1;
  const std::vector<double> prior = checker_.task().ChildProbabilities(n);
  const double lambda = Lambda();
  const double sqrt_visits = std::sqrt(static_cast<double>(node.visits));
  double best_u = -1.0;
  int best = -1;
  for (int k = 0; k < n; ++k) {
    const Node& c = nodes_[static_cast<std::size_t>(node.children[static_cast<std::size_t>(k)])];
    const double u = c.value + lambda * c.value_estimate +
                     options_.eta * prior[static_cast<std::size_t>(k)] * sqrt_visits / (1.0 + c.visits);
    if (u > best_u) {
      best_u = u;
      best = node.children[static_cast<std::size_t>(k)];
    }
  }
  const double u_new = options_.eta * (1.0 / n) * sqrt_visits;
  return u_new > best_u ? -1 : best;
}

int Level1Search::ExploreNew(int mode_node, Rng& rng, const Deadline& deadline) {
  const Node node = nodes_[static_cast<std::size_t>(mode_node)];
  const std::vector<int> path = rrt_.Explore(node.rrt_node, node.mode_index, rng, deadline);
  if (path.size() < 2) {
    ++nodes_[static_cast<std::size_t>(mode_node)].invalid_attempts;
    return -1;
  }
  // Graft the path: pose(s1) -> mode(s1, the mode leaving it) -> pose(s2) -> ... -> pose(sm), a leaf.
  int attach = mode_node;
  for (std::size_t k = 1; k < path.size(); ++k) {
    Node pose;
    pose.is_pose = true;
    pose.rrt_node = path[k];
    pose.parent = attach;
    pose.leaf = k + 1 == path.size();
    const int pose_index = AddNode(pose);
    if (pose.leaf) {
      ++goal_paths_;
      return pose_index;
    }
    // The pose's mode children, in mode order; the path continues from the one it leaves the pose in.
    SelectMode(pose_index);
    const int leaving = rrt_.node(path[k + 1]).edge_cs_index;
    attach = nodes_[static_cast<std::size_t>(pose_index)].children[static_cast<std::size_t>(leaving)];
  }
  return -1;
}

bool Level1Search::ContactChangesHoldStill(const std::vector<int>& states) const {
  bool some = false;
  for (std::size_t k = 1; k < states.size(); ++k) {
    const RrtNode& n = rrt_.node(states[k]);
    const auto& placements = n.edge_placements;
    if (placements.size() + 1 != n.edge_path.size()) continue;
    for (std::size_t j = 1; j < placements.size(); ++j) {
      if (placements[j - 1] == placements[j]) continue;
      if (!checker_.HeldStill(n.edge_path[j], n.edge_contacts[j],
                              FeasibilityChecker::PresentThroughout(placements[j - 1], placements[j]))) {
        return false;
      }
      some = true;
    }
  }
  return some;
}

double Level1Search::Evaluate(int leaf, Rng& rng, const Deadline& deadline) {
  Node& node = nodes_[static_cast<std::size_t>(leaf)];
  if (!IsTerminal(leaf)) return 0.0;
  if (node.reward_known) return node.reward;
  // The Level-1 states from the root to this leaf, and the tree nodes they are.
  std::vector<int> pose_nodes;
  for (int n = leaf; n >= 0; n = nodes_[static_cast<std::size_t>(n)].parent) {
    if (nodes_[static_cast<std::size_t>(n)].is_pose) pose_nodes.push_back(n);
  }
  std::reverse(pose_nodes.begin(), pose_nodes.end());
  std::vector<int> states;
  for (int n : pose_nodes) states.push_back(nodes_[static_cast<std::size_t>(n)].rrt_node);
  const FeasibilityChecker::PhaseScope phase(checker_, FeasibilityChecker::Phase::kLevel2);
  const ContactFeasibility feasibility = rrt_.options().feasibility;
  // Level 2 on a trajectory of the path (with chain_contacts, a timestep at each change of contacts inside an
  // edge). Returns the Level-1 state up to which a placement sequence held the object (-1: none).
  std::shared_ptr<ObjectTrajectory> trajectory;
  std::shared_ptr<Level2Search> level2;
  RobotPlan plan;
  auto search_level2 = [&](std::shared_ptr<ObjectTrajectory> path) {
    trajectory = std::move(path);
    level2 = std::make_shared<Level2Search>(checker_, trajectory, options_.level2, initial_);
    // The contacts the RRT held each timestep's edge with (the last timestep: those of the last edge). Level 2
    // tries them first at each timestep; with keep_contacts they are a candidate plan as they stand.
    std::vector<Placement> edge_contacts = trajectory->step_placements;
    if (!edge_contacts.empty()) edge_contacts.push_back(edge_contacts.back());
    std::vector<TimedPlacement> carried;
    if (feasibility != ContactFeasibility::kAnyContacts) {
      for (int t = 0; t + 1 < trajectory->size(); ++t) {
        const Placement& p = edge_contacts[static_cast<std::size_t>(t)];
        if (carried.empty() || carried.back().placement != p) carried.push_back({t, p});
      }
    }
    level2->SetHints(std::move(edge_contacts));
    if (!carried.empty()) level2->AddCandidatePath(carried);
    plan = level2->Search(options_.level2_first_iterations, options_.level2_iterations, rng, deadline);
    const int furthest = level2->furthest_timestep();
    if (trajectory->size() > 1) {
      level2_best_held_ = std::max(level2_best_held_, std::max(furthest, 0) / (trajectory->size() - 1.0));
    }
    return furthest >= 0 ? trajectory->level1_state[static_cast<std::size_t>(furthest)] : -1;
  };
  int passed_state = search_level2(MakeTrajectory(rrt_, states, options_.refine_distance,
                                                  feasibility == ContactFeasibility::kChainContacts));
  // With any_contacts the RRT replaced contacts inside an edge wherever those it had stopped working. When no
  // placement sequence relocating only at the path's own timesteps holds the object, Level 2 searches again with
  // a timestep at each of those changes: a plan with more relocations, where the first search found none.
  // Level 2 gains from those timesteps only by relocating at them: unless the object can be held still while the
  // RRT changes contacts at each of them (not so with one finger on an object the environment cannot hold
  // alone), the second search is not made.
  if (!plan.found && !best_.found && feasibility == ContactFeasibility::kAnyContacts && !deadline.Expired() &&
      ContactChangesHoldStill(states)) {
    passed_state = std::max(passed_state, search_level2(MakeTrajectory(rrt_, states, options_.refine_distance,
                                                                       /*at_contact_changes=*/true)));
  }
  ++evaluated_;

  // Value estimates: the states up to the furthest one a placement sequence reached are "passed".
  for (std::size_t i = 0; i < pose_nodes.size(); ++i) {
    const double v = checker_.task().Level1ValueEstimate(static_cast<int>(i) <= passed_state);
    nodes_[static_cast<std::size_t>(pose_nodes[i])].value_estimate = v;
    if (i + 1 < pose_nodes.size()) {
      nodes_[static_cast<std::size_t>(nodes_[static_cast<std::size_t>(pose_nodes[i + 1])].parent)].value_estimate = v;
    }
  }

  double reward = 0.0;
  Features features;
  if (plan.found) {
    PathSummary summary;
    for (int s : states) {
      summary.object_poses.push_back(rrt_.node(s).pose);
      summary.environment_contacts.push_back(rrt_.node(s).contacts);
    }
    summary.start = summary.object_poses.front();
    summary.goal = rrt_.goal();
    summary.translation_weight = rrt_.options().motion.translation_weight;
    summary.rotation_weight = rrt_.options().motion.rotation_weight;
    summary.num_fingers = checker_.num_fingers();
    summary.object_center = checker_.world().ObjectCenter();
    summary.last_feasible_timestep = static_cast<int>(states.size()) - 1;
    for (const auto& p : plan.placements) {
      ContactPlacement c;
      c.timestep = trajectory->level1_state[static_cast<std::size_t>(p.timestep)];
      c.surface_points = p.placement;
      c.contacts = checker_.ToRobotContacts(p.placement);
      summary.robot_path.push_back(std::move(c));
    }
    // Level 3: the task's evaluation of the whole path.
    features = checker_.task().Level1Features(summary);
    reward = checker_.task().Level1Reward(features);
  }
  Node& evaluated = nodes_[static_cast<std::size_t>(leaf)];
  evaluated.reward = reward;
  evaluated.reward_known = true;
  if (reward > 0.0) {
    if (!positive_found_) best_.stats.time_to_first_plan_s = Seconds(started_);
    positive_found_ = true;
  }
  if (plan.found && (!best_.found || reward > best_.reward)) {
    best_.found = true;
    best_.reward = reward;
    best_.level1_features = features;
    best_.level1_states = states;
    best_.trajectory = trajectory;
    best_.robot_plan = plan;
    best_level2_ = level2;
  }
  return reward;
}

void Level1Search::Backpropagate(int index, double reward) { BackpropagateMean(nodes_, index, reward); }

void Level1Search::Grow(int from, int iterations, Rng& rng, const Deadline& deadline) {
  for (int it = 0; it < iterations && !deadline.Expired(); ++it) {
    ++iterations_;
    int node = from;
    while (!IsTerminal(node) && !deadline.Expired()) {
      if (nodes_[static_cast<std::size_t>(node)].is_pose) {
        node = SelectMode(node);
        continue;
      }
      const int child = SelectChild(node);
      if (child >= 0) {
        node = child;
        continue;
      }
      const int leaf = ExploreNew(node, rng, deadline);
      if (leaf >= 0) {
        node = leaf;
        break;
      }
      // The rollout found nothing: reselect among existing children, or evaluate this node (reward 0).
      if (nodes_[static_cast<std::size_t>(node)].children.empty()) break;
      int best = -1;
      double best_value = -1;
      for (int c : nodes_[static_cast<std::size_t>(node)].children) {
        const Node& cn = nodes_[static_cast<std::size_t>(c)];
        const double u = cn.value + Lambda() * cn.value_estimate;
        if (u > best_value) best_value = u, best = c;
      }
      node = best;
    }
    const double reward = Evaluate(node, rng, deadline);
    Backpropagate(node, reward);
    best_.stats.reward_history.push_back(
        {iterations_, reward, std::max(reward, best_.found ? best_.reward : 0.0), Seconds(started_)});
    if (progress_ && Seconds(last_progress_) > 0.25) {
      last_progress_ = Deadline::Clock::now();
      progress_({Seconds(started_), iterations_, rrt_.size(), evaluated_, best_.reward, Diagnose()});
    }
    if (Stalled()) return;
  }
}

int Level1Search::BestChild(int index) const { return BestChildByValue(nodes_, index); }

SearchOutcome Level1Search::Run(Rng& rng, const Deadline& deadline, const ProgressCallback& progress) {
  started_ = Deadline::Clock::now();
  last_progress_ = started_;
  work_at_start_ = checker_.work();
  work_at_progress_ = work_at_start_;
  progress_ = progress;
  // Already at the goal: the plan is to hold the object where it is.
  if (rrt_.Distance(rrt_.node(0).pose, rrt_.goal()) <= rrt_.options().goal_threshold) {
    nodes_[0].leaf = true;
    Evaluate(0, rng, deadline);
  } else {
    int cur = 0;
    bool first = true;
    while (!deadline.Expired()) {
      Grow(cur, first ? options_.first_iterations : options_.iterations, rng, deadline);
      first = false;
      if (stalled_) break;
      if (!positive_found_) continue;  // keep searching from the root until a plan exists
      const int next = BestChild(cur);
      if (next < 0 || nodes_[static_cast<std::size_t>(next)].value <= 0.0) {
        if (cur == 0) continue;
        break;
      }
      cur = next;
      if (IsTerminal(cur)) break;
    }
  }
  best_.stats.stopped_by_budget = deadline.Expired() && !stalled_;
  best_.stalled = stalled_;
  // Search more for the robot contacts of the best plan (the final Level-2 budget).
  if (best_level2_ && !deadline.Expired()) {
    const FeasibilityChecker::PhaseScope phase(checker_, FeasibilityChecker::Phase::kLevel2);
    const RobotPlan improved = best_level2_->Search(options_.final_level2_first_iterations,
                                                    options_.final_level2_iterations, rng, deadline);
    if (improved.found) best_.robot_plan = improved;
  }
  best_.stats.total_time_s = Seconds(started_);
  best_.stats.level1_iterations = iterations_;
  best_.stats.level1_nodes = static_cast<int>(nodes_.size());
  best_.stats.rrt_nodes = rrt_.size();
  best_.stats.level2_searches = evaluated_;
  best_.stats.mechanics_checks = checker_.counters().mechanics_calls;
  best_.stats.diagnosis = Diagnose();
  return best_;
}

bool Level1Search::Stalled() {
  if (stall_min_checks_ == 0 || positive_found_ || best_.found) return false;
  bool closer = goal_paths_ > goal_paths_seen_ || level2_best_held_ > held_seen_;
  goal_paths_seen_ = goal_paths_;
  held_seen_ = level2_best_held_;
  // A closer pose is progress when it is closer by a tenth of the goal threshold: a tree pressing against an obstacle
  // it cannot get past creeps closer by millimetres, and that is not progress.
  const double significant = 0.1 * rrt_.options().goal_threshold;
  for (; rrt_nodes_seen_ < rrt_.size(); ++rrt_nodes_seen_) {
    const double d = rrt_.Distance(rrt_.node(rrt_nodes_seen_).pose, rrt_.goal());
    if (closest_seen_ < 0.0 || d < closest_seen_ - significant) {
      closest_seen_ = d;
      closer = true;
    }
  }
  const std::uint64_t work = checker_.work();
  if (closer) work_at_progress_ = work;
  const std::uint64_t to_progress = work_at_progress_ - work_at_start_;
  stalled_ = work - work_at_progress_ > std::max(stall_min_checks_, to_progress);
  return stalled_;
}

SearchDiagnosis Level1Search::Diagnose() const {
  SearchDiagnosis d;
  d.goal_threshold = rrt_.options().goal_threshold;
  for (int n = 0; n < rrt_.size(); ++n) {
    const double distance = rrt_.Distance(rrt_.node(n).pose, rrt_.goal());
    if (d.closest_distance < 0.0 || distance < d.closest_distance) {
      d.closest_distance = distance;
      d.closest_pose = rrt_.node(n).pose;
    }
  }
  // The start already at the goal is a path too.
  d.goal_paths = goal_paths_ + (d.closest_distance >= 0.0 && rrt_.Distance(rrt_.node(0).pose, rrt_.goal()) <=
                                                                 d.goal_threshold);
  d.level2_searches = evaluated_;
  d.level2_best_held = level2_best_held_;
  d.rrt = checker_.counters().rrt;
  d.level2 = checker_.counters().level2;
  return d;
}

}  // namespace dexplan
