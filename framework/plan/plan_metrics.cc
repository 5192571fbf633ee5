#include "dexplan/plan/plan_metrics.h"

#include <algorithm>
#include <cmath>

#include "dexplan/modes/contact_modes.h"
#include "dexplan/sdk/math.h"

namespace dexplan {

std::optional<StepTiming> PlanTiming(const Plan& plan) {
  if (plan.step_times.empty() || plan.step_times.size() != plan.steps.size()) return std::nullopt;
  StepTiming timing;
  timing.times = plan.step_times;
  timing.relocation = plan.relocation_times;
  timing.relocation.resize(plan.steps.size(), 0.0);
  return timing;
}

TrajectoryMetrics MeasureTrajectory(const Plan& plan, const StepTiming& timing, const Robot& robot,
                                    const ObjectProperties& object) {
  TrajectoryMetrics m;
  m.execution_s = timing.Total();
  std::vector<Pose> poses;
  for (const PlanStep& s : plan.steps) poses.push_back(s.object_pose);
  const bool joints = !plan.joints.positions.empty() && plan.joints.positions.size() == plan.steps.size();
  const std::vector<StepAcceleration> accelerations =
      StepAccelerations(IntervalMotions(poses, joints ? plan.joints.positions : std::vector<VectorX>{}), timing);
  double joint = 0.0;
  for (const StepAcceleration& a : accelerations) {
    m.linear_acceleration += a.linear.squaredNorm() * a.duration;
    m.angular_acceleration += a.angular.squaredNorm() * a.duration;
    if (joints) joint += a.joints.squaredNorm() * a.duration;
  }
  const double cube = m.execution_s * m.execution_s * m.execution_s;
  m.linear_acceleration *= cube;
  m.angular_acceleration *= cube;
  if (joints) m.joint_acceleration = joint * cube;

  double margin = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const PlanStep& step = plan.steps[i];
    if (step.robot_forces.empty() && step.environment_forces.empty()) continue;
    MechanicsQuery query;
    query.object_pose = step.object_pose;
    query.environment_contacts = step.environment_contacts;
    if (step.robot_contacts.NumActive() > 0) query.robot_contacts = robot.PointContacts(step.robot_contacts, step.object_pose);
    if (!step.relocation && i + 1 < plan.steps.size()) {
      query.object_twist = BodyTwistTowards(step.object_pose, plan.steps[i + 1].object_pose);
    }
    if (step.robot_forces.size() != query.robot_contacts.size() ||
        (!step.environment_forces.empty() && step.environment_forces.size() != query.environment_contacts.size())) {
      continue;  // forces of another contact model: not comparable
    }
    margin = std::min(margin, SmallestConeMargin(query, step.environment_forces, step.robot_forces, object));
  }
  if (std::isfinite(margin)) m.min_cone_margin = margin;
  return m;
}

}  // namespace dexplan
