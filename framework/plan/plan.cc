#include "dexplan/plan/plan.h"

#include "dexplan/sdk/math.h"

namespace dexplan {

RobotContacts ContactsBefore(const Plan& plan, std::size_t i) {
  return i > 0 ? plan.steps[i - 1].robot_contacts : RobotContacts(static_cast<std::size_t>(plan.num_fingers));
}

std::vector<RelocationMotion> PlanRelocationMotions(const Robot& robot, const WorldView& world, const Plan& plan) {
  std::vector<RelocationMotion> motions;
  if (!robot.GetCapabilities().relocation_planner) return motions;
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    if (!plan.steps[i].relocation) continue;
    RelocationRequest request;
    request.object_pose = plan.steps[i].object_pose;
    request.from = ContactsBefore(plan, i);
    request.to = plan.steps[i].robot_contacts;
    motions.push_back({static_cast<int>(i), robot.PlanRelocation(request, world, Deadline::Never())});
  }
  return motions;
}

ExecutionTrajectory ExportExecution(const Robot& robot, const Plan& plan) {
  ExecutionTrajectory out;
  if (!robot.GetCapabilities().joint_export || plan.steps.empty()) return out;
  std::vector<ExecutionStep> rows;
  std::size_t m = 0;
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const PlanStep& step = plan.steps[i];
    while (m < plan.relocation_motions.size() && plan.relocation_motions[m].step < static_cast<int>(i)) ++m;
    if (step.relocation && m < plan.relocation_motions.size() && plan.relocation_motions[m].step == static_cast<int>(i)) {
      // The planner moves the fingers one after another in RelocationOrder: those before the moving one are on
      // their new contacts, those after on their old ones.
      const RelocationPath& path = plan.relocation_motions[m].path;
      const RobotContacts before = ContactsBefore(plan, i);
      const std::vector<int> order =
          path.order.empty() ? RelocationOrder({step.object_pose, before, step.robot_contacts}) : path.order;
      std::vector<bool> moved(before.size(), false);
      for (std::size_t k = 0; path.found() && k < order.size(); ++k) {
        const auto f = static_cast<std::size_t>(order[k]);
        if (f >= path.fingertip_waypoints.size()) continue;
        for (const Vector3& tip : path.fingertip_waypoints[f]) {
          ExecutionStep row;
          row.object_pose = step.object_pose;
          row.contacts = RobotContacts(before.size());
          for (std::size_t g = 0; g < before.size(); ++g) {
            row.contacts.fingers[g] = moved[g] ? step.robot_contacts.fingers[g] : before.fingers[g];
          }
          row.free_fingertips.assign(before.size(), std::nullopt);
          row.free_fingertips[f] = tip;
          rows.push_back(std::move(row));
          out.steps.push_back(static_cast<int>(i));
          out.travelling.push_back(true);
        }
        moved[f] = true;
      }
    }
    rows.push_back({step.object_pose, step.robot_contacts, {}});
    out.steps.push_back(static_cast<int>(i));
    out.travelling.push_back(false);
  }
  out.joints = robot.ExportJointTrajectory(rows);
  return out;
}

}  // namespace dexplan
