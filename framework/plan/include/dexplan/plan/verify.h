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

struct VerifyOptions {
  /// A contact deeper than this is a penetration.
  double penetration_limit = 0.05;
  /// The largest pose change between consecutive motion steps, in the plan's pose metric (the search integrates in
  /// steps of at most 0.04).
  double max_step = 0.1;
  /// How far a recorded environment contact may be from the environment (the contact threshold, 0.02 by
  /// default, with a margin).
  double contact_gap_limit = 0.03;
  /// How far a robot contact may be from its surface point.
  double surface_tolerance = 1e-6;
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
