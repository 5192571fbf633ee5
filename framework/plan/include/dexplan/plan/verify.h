#pragma once
/// @file
/// An independent check of a plan, step by step, with the plugins and the world only (not the search): the
/// mechanics of every motion step with the recorded robot contacts, every relocation with the fingers that stay,
/// robot contacts on the object's surface points, reachable and collision-free, no penetration beyond tolerance,
/// continuity, and the goal reached.

#include <string>
#include <vector>

#include "dexplan/sdk/mechanics.h"
#include "dexplan/sdk/robot.h"
#include "dexplan/sdk/world.h"
#include "dexplan/plan/plan.h"

namespace dexplan {

/// The verifier's tolerances. Each comes from the task (ForTask): the defaults are those of a task with the default
/// contact threshold and motion step.
struct VerifyOptions {
  /// A contact deeper than this is a penetration: the search's own limit (MotionOptions::penetration_limit).
  double penetration_limit = 0.05;
  /// The largest pose change between consecutive motion steps, in the plan's pose metric: 2.5 times the search's
  /// integration step (MotionOptions::step, 0.04 by default), which a step never exceeds.
  double max_step = 0.1;
  /// How far a recorded environment contact may be from the environment: the task's contact threshold (a sample
  /// within it is a contact), with half of it again as a margin for the distance query's rounding.
  double contact_gap_limit = 0.03;
  /// How far a robot contact may be from its surface point (scaled with the task's length unit).
  double surface_tolerance = 1e-6;

  /// The tolerances of a task whose contact threshold is `contact_threshold`, searched with integration step
  /// `motion_step` (pose metric) and penetration limit `penetration_limit`.
  static VerifyOptions ForTask(double contact_threshold, double motion_step, double penetration_limit);
};

struct VerifyIssue {
  int step = -1;
  std::string problem;
};

struct VerifyReport {
  bool ok = false;
  int steps_checked = 0;
  std::vector<VerifyIssue> issues;
  /// "ok: 123 steps" or the first issues, one per line.
  std::string Summary(std::size_t max_issues = 10) const;
};

VerifyReport VerifyPlan(const Plan& plan, const WorldView& world, const ObjectProperties& object, const Robot& robot,
                        const Mechanics& mechanics, const VerifyOptions& options = {});

}  // namespace dexplan
