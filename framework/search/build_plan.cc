#include "dexplan/search/build_plan.h"

#include "dexplan/modes/contact_modes.h"
#include "dexplan/sdk/math.h"

namespace dexplan {

namespace {

PlanStep MakeStep(const FeasibilityChecker& checker, const Pose& pose, const Twist& twist,
                  const std::vector<ContactPoint>& environment, const ContactMode& mode, const Placement& placement,
                  bool relocation) {
  PlanStep step;
  step.object_pose = pose;
  step.environment_contacts = environment;
  step.environment_mode = mode;
  step.robot_contacts = checker.ToRobotContacts(placement);
  step.relocation = relocation;
  MechanicsResult forces;
  if (checker.MechanicsAllow(pose, twist, environment, mode, placement, &forces)) {
    step.environment_forces = forces.environment_forces;
    step.robot_forces = forces.robot_forces;
  }
  return step;
}

}  // namespace

Plan BuildPlan(const FeasibilityChecker& checker, const SearchOutcome& outcome, const Pose& goal,
               double goal_threshold, double translation_weight, double rotation_weight) {
  Plan plan;
  plan.num_fingers = checker.num_fingers();
  plan.goal = goal;
  plan.goal_threshold = goal_threshold;
  plan.translation_weight = translation_weight;
  plan.rotation_weight = rotation_weight;
  plan.stats = outcome.stats;
  plan.found = outcome.found;
  plan.level1_reward = outcome.reward;
  plan.level2_reward = outcome.robot_plan.reward;
  plan.level1_features = outcome.level1_features;
  plan.level2_features = outcome.robot_plan.features;
  if (!outcome.found || !outcome.trajectory) return plan;

  const ObjectTrajectory& traj = *outcome.trajectory;
  plan.start = traj.poses.front();
  const auto& placements = outcome.robot_plan.placements;
  std::size_t k = 0;
  Placement current = placements.front().placement;
  auto emit = [&](PlanStep step, int t) {
    plan.steps.push_back(std::move(step));
    plan.placements.push_back(current);
    plan.timesteps.push_back(t);
  };
  for (int t = 0; t < traj.size(); ++t) {
    const auto ts = static_cast<std::size_t>(t);
    while (k + 1 < placements.size() && placements[k + 1].timestep == t) {
      ++k;
      // A finger relocation lifts or moves a finger that holds the object; putting fingers down from rest (the
      // first placement, or one more finger) is a relocation step, but not a regrasp.
      for (std::size_t f = 0; f < current.size(); ++f) {
        if (current[f] >= 0 && placements[k].placement[f] != current[f]) {
          ++plan.relocations;
          break;
        }
      }
      current = placements[k].placement;
      emit(MakeStep(checker, traj.poses[ts], Twist::Zero(), traj.contacts[ts],
                    ContactMode::AllSticking(traj.contacts[ts].size()), current, true),
           t);
    }
    if (t + 1 < traj.size()) {
      const auto& path = traj.step_paths[ts];
      const auto& contacts = traj.step_contacts[ts];
      for (std::size_t j = 0; j + 1 < path.size(); ++j) {
        const Twist twist = BodyTwistTowards(path[j], path[j + 1]);
        emit(MakeStep(checker, path[j], twist, contacts[j], ModeOfVelocity(contacts[j], twist), current, false), t);
      }
    } else {
      emit(MakeStep(checker, traj.poses[ts], Twist::Zero(), traj.contacts[ts],
                    ContactMode::AllSticking(traj.contacts[ts].size()), current, false),
           t);
    }
  }
  for (std::size_t i = 1; i < plan.steps.size(); ++i) {
    plan.environment_contact_changes +=
        plan.steps[i].environment_contacts.size() != plan.steps[i - 1].environment_contacts.size() ? 1 : 0;
  }
  // The robot's joints at every step.
  if (checker.robot().NumJoints() > 0) {
    plan.joints.joint_names = checker.robot().JointNames();
    for (const auto& step : plan.steps) {
      const auto q = checker.robot().InverseKinematics(step.robot_contacts, step.object_pose, checker.world());
      plan.joints.positions.push_back(q ? *q : VectorX::Zero(checker.robot().NumJoints()));
    }
  }
  plan.relocation_motions = PlanRelocationMotions(checker.robot(), checker.world(), plan);
  plan.execution = ExportExecution(checker.robot(), plan);
  plan.visual = ExportVisual(checker.robot(), plan);
  return plan;
}

}  // namespace dexplan
