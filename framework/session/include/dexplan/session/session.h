#pragma once
/// @file
/// One planning problem made ready: the world of a task and the feasibility checks over its plugins, and the
/// steps `dexplan plan` and `dexplan verify` take with them (search, Level-3 optimisation, plan building,
/// verification). The world is built from the task's seed, so that a plan and its verification see the same
/// surface points.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dexplan/config/task_file.h"
#include "dexplan/plan/atomic_file.h"
#include "dexplan/plan/plan.h"
#include "dexplan/plan/verify.h"
#include "dexplan/search/planner.h"
#include "dexplan/session/task_plugins.h"
#include "dexplan/world/world.h"

namespace dexplan {

/// Throws ConfigError at `where` (InputError when it is unknown) when the object at `pose` penetrates the
/// environment deeper than `penetration_limit` (as the verifier would find it). `name` is "start" or "goal".
void CheckPoseAgainstEnvironment(const World& world, const Pose& pose, const SourceLocation& where,
                                 const std::string& name, double penetration_limit);

class PlanningSetup {
 public:
  /// Builds the world of `task` (loading its mesh and surface point files) and the checks over `plugins` (which
  /// must outlive the setup), and checks the start and goal poses against the environment: everything a plan does
  /// before its search, so that `dexplan plan --dry-run` finds every problem of the task that planning would.
  /// @throws InputError / ConfigError for files or values the world cannot use, and for a start or goal pose
  ///         penetrating the environment.
  static PlanningSetup Build(const TaskSpec& task, const TaskPlugins& plugins);

  const World& world() const { return *world_; }
  const FeasibilityChecker& checker() const { return *checker_; }

  /// Searches within the task's time budget, builds the plan and, where the task names an optimizer, refines
  /// it (Level 3); an optimised plan that fails verification is dropped for the search's own, with a message.
  /// The plan's metadata (seed, budget, versions, the task file, the plugins with their configs) is filled in.
  /// `stop`, where given, ends the search early as its budget would when it expires or is cancelled from another
  /// thread (an interrupt: the Python module's Ctrl-C); the plan is then the best found by then.
  Plan MakePlan(const TaskSpec& task, const ProgressCallback& progress = {}, const Deadline* stop = nullptr) const;

  /// Checks a plan independently of the search, with tolerances from the task (VerifyOptions::ForTask: its contact
  /// threshold and its motion's step and penetration limit).
  VerifyReport Verify(const Plan& plan) const;
  const VerifyOptions& verify_options() const { return verify_options_; }

  /// What VerifyAndWrite did with a plan.
  struct Written {
    bool ok = false;            ///< the plan verified, and its files are in the folder (WritePlanFiles)
    VerifyReport report;
    std::string rejected_file;  ///< when it failed verification: rejected-plan.json, where it was kept instead
  };
  /// Files a caller adds to a verified plan's set, made from the plan (the page, plan.html, where the viewer is
  /// built: dexplan/viewer/view.h's PlanHtmlFile).
  using MoreFiles = std::function<std::vector<OutputFile>(const Plan& plan)>;
  /// Verifies a found plan and writes its files (plan.json, output.csv, execution.csv and those of `more`:
  /// WritePlanFiles) into `folder` (created if needed), all of them or none. A plan that fails its own
  /// verification is a planner bug: it is kept as rejected-plan.json for the report, never written as the plan.
  Written VerifyAndWrite(const Plan& plan, const std::string& folder, const MoreFiles& more = {}) const;

 private:
  PlanningSetup() = default;
  const TaskPlugins* plugins_ = nullptr;
  std::unique_ptr<World> world_;
  std::unique_ptr<FeasibilityChecker> checker_;
  VerifyOptions verify_options_;  ///< the verifier's tolerances, from the task
};

/// What each plugin of a task is: kind, id, version and config (for plan.json and run records).
std::vector<PluginRecord> PluginRecords(const TaskPlugins& plugins);

/// Where the plugins a plan records differ from those it is checked with, one line each: "the plan was made with
/// robot 'a', the task now names 'b'" (for `dexplan verify` and the Python module's verify, as warnings).
std::vector<std::string> PluginMismatches(const Plan& plan, const TaskPlugins& plugins);

/// `plan` to be checked against `task`: with the task's start, goal and goal threshold rather than those the plan
/// records (which hold any overrides of its run). `differs` is set to whether they differed.
Plan PlanForTask(const Plan& plan, const TaskSpec& task, bool* differs = nullptr);

/// The generator the world of a task is built with: a stream of its own, apart from the search's.
Rng WorldRng(std::uint64_t seed);

}  // namespace dexplan
