#include "dexplan/plan/verify.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "dexplan/sdk/contact.h"
#include "dexplan/sdk/math.h"
#include "dexplan/modes/contact_modes.h"

namespace dexplan {

VerifyOptions VerifyOptions::ForTask(double contact_threshold, double motion_step, double penetration_limit) {
  VerifyOptions o;
  const double unit = contact_threshold / kDefaultContactThreshold;
  o.penetration_limit = penetration_limit;
  o.max_step = 2.5 * motion_step;
  o.contact_gap_limit *= unit;
  o.surface_tolerance *= std::max(1.0, unit);
  return o;
}

std::string VerifyReport::Summary(std::size_t max_issues) const {
  if (ok) return "ok: " + std::to_string(steps_checked) + " steps verified";
  std::string s = std::to_string(issues.size()) + " problem" + (issues.size() == 1 ? "" : "s") + " in " +
                  std::to_string(steps_checked) + " steps:";
  for (std::size_t i = 0; i < issues.size() && i < max_issues; ++i) {
    s += "\n  step " + std::to_string(issues[i].step) + ": " + issues[i].problem;
  }
  if (issues.size() > max_issues) s += "\n  ...";
  return s;
}

namespace {

/// What is wrong with the forces a step records (empty: nothing, or no forces recorded): one per point contact,
/// each inside its Coulomb cone (within `cone_tolerance` radians) and none on a separating environment contact, and,
/// for a quasi-static model, balancing the external wrench (within `balance_tolerance` of it).
std::string ForceProblem(const PlanStep& step, const MechanicsQuery& query, const ObjectProperties& object,
                         const Mechanics& mechanics) {
  if (step.robot_forces.empty() && step.environment_forces.empty()) return "";
  if (step.robot_forces.size() != query.robot_contacts.size()) {
    return "it records " + std::to_string(step.robot_forces.size()) + " robot forces for " +
           std::to_string(query.robot_contacts.size()) + " point contacts";
  }
  if (!step.environment_forces.empty() && step.environment_forces.size() != query.environment_contacts.size()) {
    return "it records " + std::to_string(step.environment_forces.size()) + " environment forces for " +
           std::to_string(query.environment_contacts.size()) + " contacts";
  }
  const Wrench external = object.external_wrench_world;
  const double scale = std::max(external.head<3>().norm(), 1e-12);
  constexpr double kCone = 1e-6;
  for (std::size_t k = 0; k < step.robot_forces.size(); ++k) {
    const Vector3& f = step.robot_forces[k];
    if (!f.allFinite()) return "robot force " + std::to_string(k) + " is not finite";
    if (f.norm() > 1e-9 * scale && FrictionConeMargin(f, query.robot_contacts[k].normal, object.robot_friction) < -kCone) {
      return "robot force " + std::to_string(k) + " is outside its friction cone (it would slip)";
    }
  }
  for (std::size_t k = 0; k < step.environment_forces.size(); ++k) {
    const Vector3& f = step.environment_forces[k];
    if (!f.allFinite()) return "environment force " + std::to_string(k) + " is not finite";
    if (f.norm() <= 1e-9 * scale) continue;
    if (!query.environment_mode.IsContacting(k)) {
      return "environment contact " + std::to_string(k) + " separates but records a force";
    }
    if (FrictionConeMargin(f, query.environment_contacts[k].normal, object.environment_friction) < -kCone) {
      return "environment force " + std::to_string(k) + " is outside its friction cone";
    }
  }
  if (mechanics.GetCapabilities().balance == Mechanics::Balance::kQuasiStatic) {
    const Wrench residual = mechanics.BalanceResidual(query, object, step.environment_forces, step.robot_forces);
    if (residual.norm() > 1e-5 * std::max(external.norm(), 1e-12)) {
      return "its forces do not balance the external wrench (residual " + NumberText(residual.norm()) + ")";
    }
  }
  return "";
}

}  // namespace

VerifyReport VerifyPlan(const Plan& plan, const WorldView& world, const ObjectProperties& object, const Robot& robot,
                        const Mechanics& mechanics, const VerifyOptions& options) {
  VerifyReport report;
  auto fail = [&](int step, const std::string& problem) { report.issues.push_back({step, problem}); };
  if (!plan.found) {
    fail(-1, "the plan records no solution");
    return report;
  }
  if (plan.steps.empty()) {
    fail(-1, "the plan has no steps");
    return report;
  }
  if (plan.num_fingers != robot.NumFingers()) {
    fail(-1, "the plan has " + std::to_string(plan.num_fingers) + " fingers, the robot " +
                 std::to_string(robot.NumFingers()));
    return report;
  }
  const auto& surface = world.ObjectSurfacePoints();
  const std::size_t n = plan.steps.size();
  if (PoseDistance(plan.steps.front().object_pose, plan.start, 1, 1) > 1e-6) fail(0, "the plan does not begin at its start pose");

  for (std::size_t i = 0; i < n; ++i) {
    const int si = static_cast<int>(i);
    const PlanStep& step = plan.steps[i];
    ++report.steps_checked;
    if (!step.object_pose.IsValid()) {
      fail(si, "invalid object pose");
      continue;
    }
    // Robot contacts: on the surface points, reachable, collision-free.
    bool contacts_ok = step.robot_contacts.size() == static_cast<std::size_t>(plan.num_fingers);
    for (std::size_t f = 0; contacts_ok && f < step.robot_contacts.size(); ++f) {
      const auto& c = step.robot_contacts.fingers[f];
      if (!c) continue;
      const int index = i < plan.placements.size() && f < plan.placements[i].size() ? plan.placements[i][f] : -1;
      if (index < 0 || static_cast<std::size_t>(index) >= surface.size() ||
          (surface[static_cast<std::size_t>(index)].position - c->position).norm() > options.surface_tolerance ||
          (surface[static_cast<std::size_t>(index)].normal - c->normal).norm() > options.surface_tolerance) {
        fail(si, "finger " + std::to_string(f) + " is not on an object surface point");
        contacts_ok = false;
      }
    }
    if (!contacts_ok) continue;
    if (step.robot_contacts.NumActive() > 0) {
      if (!robot.IsReachable(step.robot_contacts, step.object_pose)) fail(si, "the robot cannot reach its contacts");
      if (robot.InCollision(step.robot_contacts, step.object_pose, world)) fail(si, "the robot collides with the world");
    }
    // The environment, recomputed: no penetration anywhere.
    for (const auto& c : world.EnvironmentContacts(step.object_pose)) {
      if (c.signed_distance < -options.penetration_limit) {
        fail(si, "the object penetrates the environment by " + NumberText(-c.signed_distance));
        break;
      }
    }
    // The recorded environment contacts are real: each is on the environment at this pose (within the contact
    // threshold). The mechanics below are checked with them, in the mode the step's motion puts them in.
    const std::vector<ContactPoint>& environment = step.environment_contacts;
    for (std::size_t k = 0; k < environment.size(); ++k) {
      const Vector3 at = step.object_pose.TransformPoint(environment[k].position);
      const double gap = world.DistanceToEnvironment(Shape::Sphere(1e-6), Pose(at, Eigen::Quaterniond::Identity()));
      if (gap > options.contact_gap_limit) {
        fail(si, "environment contact " + std::to_string(k) + " is " + NumberText(gap) + " away from the environment");
        break;
      }
    }
    MechanicsQuery query;
    query.object_pose = step.object_pose;
    query.environment_contacts = environment;
    query.need_forces = false;  // the verdicts only
    if (step.relocation) {
      // The object stays put (the step before brought it here, the next one starts here); the fingers present
      // throughout (staying or newly placed) and the environment hold it.
      if (i + 1 < n && PoseDistance(step.object_pose, plan.steps[i + 1].object_pose, 1, 1) > 1e-9) {
        fail(si, "the object moves during a relocation");
      }
      const RobotContacts before = ContactsBefore(plan, i);
      RobotContacts present(step.robot_contacts.size());
      RobotContacts staying(step.robot_contacts.size());  // present, less the newly placed
      for (std::size_t f = 0; f < present.size(); ++f) {
        const auto& b = before.fingers[f];
        const auto& a = step.robot_contacts.fingers[f];
        const bool stays = (!a && !b) || (a && b && (a->position - b->position).norm() < 1e-9);
        if (stays || !b) present.fingers[f] = a;
        if (stays) staying.fingers[f] = a;
      }
      if (present.NumActive() > 0) query.robot_contacts = robot.PointContacts(present, step.object_pose);
      query.environment_mode = ContactMode::AllSticking(environment.size());
      if (!mechanics.CheckRelocation(query, object).feasible) fail(si, "the remaining contacts cannot hold the object during the relocation");
      {
        // The forces it records are those of its own contacts at rest.
        MechanicsQuery own = query;
        own.robot_contacts.clear();
        if (step.robot_contacts.NumActive() > 0) own.robot_contacts = robot.PointContacts(step.robot_contacts, step.object_pose);
        if (const std::string p = ForceProblem(step, own, object, mechanics); !p.empty()) fail(si, "the recorded forces: " + p);
      }
      if (robot.GetCapabilities().relocation_planner) {
        // The fingers must be able to get there: the robot's planner finds a collision-free, reachable path now,
        // and the plan carries it.
        RelocationRequest request;
        request.object_pose = step.object_pose;
        request.from = before;
        request.to = step.robot_contacts;
        const RelocationPath path = robot.PlanRelocation(request, world, Deadline::Never());
        if (!path.found()) fail(si, "the robot finds no relocation path: " + path.failure);
        if (path.found() && !path.order.empty() && LiftsBeforePlacing(request, path.order)) {
          // Fingers are lifted before the new ones are down: those that stay hold the object alone.
          MechanicsQuery alone = query;
          alone.robot_contacts.clear();
          if (staying.NumActive() > 0) alone.robot_contacts = robot.PointContacts(staying, step.object_pose);
          if (!mechanics.CheckRelocation(alone, object).feasible) {
            fail(si, "the fingers that stay cannot hold the object while the others are lifted before the new ones are placed");
          }
        }
        const auto recorded = std::find_if(plan.relocation_motions.begin(), plan.relocation_motions.end(),
                                           [&](const RelocationMotion& m) { return m.step == si; });
        if (recorded == plan.relocation_motions.end() || !recorded->path.found()) {
          fail(si, "the plan carries no relocation path for this step");
        }
      }
      continue;
    }
    if (step.robot_contacts.NumActive() > 0) query.robot_contacts = robot.PointContacts(step.robot_contacts, step.object_pose);
    const PlanStep* next = i + 1 < n ? &plan.steps[i + 1] : nullptr;
    if (next == nullptr) {
      // The last step: the object held at rest at the goal.
      query.environment_mode = ContactMode::AllSticking(environment.size());
      if (!mechanics.CheckStep(query, object).feasible) fail(si, "the contacts cannot hold the object at rest");
      if (const std::string p = ForceProblem(step, query, object, mechanics); !p.empty()) fail(si, "the recorded forces: " + p);
      continue;
    }
    const double jump = PoseDistance(step.object_pose, next->object_pose, plan.translation_weight, plan.rotation_weight);
    if (jump > options.max_step) fail(si, "the object jumps by " + NumberText(jump) + " to the next step");
    query.object_twist = BodyTwistTowards(step.object_pose, next->object_pose);
    query.environment_mode = ModeOfVelocity(environment, query.object_twist);
    if (!mechanics.CheckStep(query, object).feasible) fail(si, "the mechanics do not allow this step with these contacts");
    if (const std::string p = ForceProblem(step, query, object, mechanics); !p.empty()) fail(si, "the recorded forces: " + p);
  }
  // The execution trajectory is the robot's export of these steps.
  if (robot.GetCapabilities().joint_export) {
    const ExecutionTrajectory expected = ExportExecution(robot, plan);
    const auto& rows = plan.execution.joints.positions;
    if (rows.size() != expected.joints.positions.size() || plan.execution.steps != expected.steps) {
      fail(-1, "the execution trajectory has " + std::to_string(rows.size()) + " rows; the robot's export of this plan has " +
                   std::to_string(expected.joints.positions.size()));
    } else {
      for (std::size_t r = 0; r < rows.size(); ++r) {
        if (rows[r].size() != expected.joints.positions[r].size() ||
            (rows[r] - expected.joints.positions[r]).cwiseAbs().maxCoeff() > 1e-6) {
          fail(plan.execution.steps[r], "execution row " + std::to_string(r) + " differs from the robot's export");
          break;
        }
      }
    }
  }
  const double to_goal = PoseDistance(plan.steps.back().object_pose, plan.goal, plan.translation_weight, plan.rotation_weight);
  if (to_goal > plan.goal_threshold + 1e-9) {
    fail(static_cast<int>(n) - 1, "the plan ends " + NumberText(to_goal) + " from the goal (threshold " + NumberText(plan.goal_threshold) + ")");
  }
  report.ok = report.issues.empty();
  return report;
}

}  // namespace dexplan
