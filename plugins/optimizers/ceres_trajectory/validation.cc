// Stage 4 of ceres_trajectory: the verifier's checks, run by the optimiser on its own poses (trajectory.h).
#include "trajectory.h"

#include <dexplan/sdk/contact.h>
#include <dexplan/sdk/math.h>

namespace dexplan::ceres_trajectory {

std::optional<Invalid> ValidateSteps(const std::vector<PlanStep>& steps, const std::vector<Pose>& poses,
                                     const OptimizationProblem& problem, const ValidationTolerances& tolerances,
                                     const Deadline& deadline, std::size_t from) {
  const Robot& robot = *problem.robot;
  const WorldView& world = *problem.world;
  const std::size_t n = steps.size();
  for (std::size_t i = from; i < n; ++i) {
    if (deadline.Expired()) return Invalid{i, "the deadline passed"};
    const PlanStep& step = steps[i];
    const Pose& pose = poses[i];
    if (step.relocation) continue;  // relocation poses are never moved
    if (step.robot_contacts.NumActive() > 0) {
      if (!robot.IsReachable(step.robot_contacts, pose)) return Invalid{i, "the robot cannot reach its contacts"};
      if (robot.InCollision(step.robot_contacts, pose, world)) return Invalid{i, "the robot collides with the world"};
    }
    for (const ContactPoint& c : world.EnvironmentContacts(pose)) {
      if (c.signed_distance < -tolerances.penetration_limit) return Invalid{i, "the object penetrates the environment"};
    }
    for (const ContactPoint& c : step.environment_contacts) {
      const double gap = world.DistanceToEnvironment(Shape::Sphere(1e-6), Pose(pose.TransformPoint(c.position), Eigen::Quaterniond::Identity()));
      if (gap > tolerances.contact_gap_limit) return Invalid{i, "an environment contact leaves the environment"};
    }
    MechanicsQuery query;
    query.object_pose = pose;
    query.environment_contacts = step.environment_contacts;
    query.need_forces = false;
    if (step.robot_contacts.NumActive() > 0) query.robot_contacts = robot.PointContacts(step.robot_contacts, pose);
    if (i + 1 < n) {
      if (PoseDistance(pose, poses[i + 1], tolerances.translation_weight, tolerances.rotation_weight) > tolerances.max_step) {
        return Invalid{i, "the object jumps too far to the next step"};
      }
      query.object_twist = BodyTwistTowards(pose, poses[i + 1]);
      query.environment_mode = ModeOfVelocity(step.environment_contacts, query.object_twist, tolerances.sliding_tolerance);
    } else {
      query.environment_mode = ContactMode::AllSticking(step.environment_contacts.size());
    }
    if (!problem.mechanics->CheckStep(query, problem.object).feasible) {
      return Invalid{i, "the mechanics do not allow the step"};
    }
  }
  return std::nullopt;
}

}  // namespace dexplan::ceres_trajectory
