#include "dexplan/session/session.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "dexplan/sdk/math.h"
#include "dexplan/sdk/version.h"
#include "dexplan/plan/plan_io.h"
#include "dexplan/plan/plan_metrics.h"
#include "dexplan/search/build_plan.h"

namespace dexplan {

Rng WorldRng(std::uint64_t seed) { return Rng(seed ^ 0x5deece66dULL); }

void CheckPoseAgainstEnvironment(const World& world, const Pose& pose, const SourceLocation& where,
                                 const std::string& name, double penetration_limit) {
  double deepest = 0.0;
  for (const ContactPoint& c : world.EnvironmentContacts(pose)) deepest = std::min(deepest, c.signed_distance);
  if (!(deepest < -penetration_limit)) return;
  const std::string problem =
      "at the " + name + " pose the object penetrates the environment by " + NumberText(-deepest) +
      ", more than the penetration limit " + NumberText(penetration_limit) +
      " (2.5 contact thresholds): move the " + name + " pose out of the environment (or the bodies away from it)";
  if (where.IsKnown()) throw ConfigError(where, "'" + name + "': " + problem);
  throw InputError(problem);
}

PlanningSetup PlanningSetup::Build(const TaskSpec& task, const TaskPlugins& plugins) {
  PlanningSetup setup;
  setup.plugins_ = &plugins;
  Rng rng = WorldRng(task.search.seed);
  setup.world_ = World::Build(task.world, rng);
  setup.checker_ = std::make_unique<FeasibilityChecker>(*setup.world_, setup.world_->object().properties(),
                                                        *plugins.robot, *plugins.mechanics, *plugins.task,
                                                        task.search.sampling);
  const MotionOptions& motion = task.search.rrt.motion;
  // A pose the search starts from or aims at must be one the verifier accepts: not inside the environment.
  CheckPoseAgainstEnvironment(*setup.world_, task.start, task.start_where, "start", motion.penetration_limit);
  CheckPoseAgainstEnvironment(*setup.world_, task.goal, task.goal_where, "goal", motion.penetration_limit);
  setup.verify_options_ =
      VerifyOptions::ForTask(task.world.physics.contact_threshold, motion.step, motion.penetration_limit);
  return setup;
}

Plan PlanningSetup::MakePlan(const TaskSpec& task, const ProgressCallback& progress, const Deadline* stop) const {
  const SearchOptions& options = task.search;
  // A parallel search's other workers: plugins and checks of their own over the same (read-only) world.
  const int threads = ResolveThreads(options.threads);
  std::vector<TaskPlugins> worker_plugins;
  std::vector<std::unique_ptr<FeasibilityChecker>> worker_checkers;
  std::vector<const FeasibilityChecker*> checkers{checker_.get()};
  for (int k = 1; k < threads; ++k) {
    const TaskPlugins& p = worker_plugins.emplace_back(CreateWorkerPlugins(task, *plugins_));
    worker_checkers.push_back(std::make_unique<FeasibilityChecker>(*world_, world_->object().properties(), *p.robot,
                                                                   *p.mechanics, *p.task, options.sampling));
    checkers.push_back(worker_checkers.back().get());
  }
  const Deadline deadline =
      stop != nullptr ? stop->Sooner(options.time_budget_s) : Deadline::After(options.time_budget_s);
  const SearchOutcome outcome = RunParallelPlanner(checkers, task.start, task.goal, options, deadline, progress);
  Plan plan = BuildPlan(*checker_, outcome, task.goal, options.rrt.goal_threshold,
                        options.rrt.motion.translation_weight, options.rrt.motion.rotation_weight);
  plan.dexplan_version = DEXPLAN_FRAMEWORK_VERSION;
  plan.sdk_version = DEXPLAN_SDK_VERSION_STRING;
  plan.task_file = task.file;
  plan.plugins = PluginRecords(*plugins_);
  plan.seed = task.search.seed;
  plan.time_budget_s = task.search.time_budget_s;
  if (!plan.found) plan.start = task.start;
  if (!plan.found || !plugins_->optimizer) return plan;

  // Level 3: the optimizer refines the robot's motion along the plan; what it returns must still verify.
  OptimizationProblem problem;
  problem.steps = plan.steps;
  problem.object = checker_->object();
  problem.robot = plugins_->robot.get();
  problem.mechanics = plugins_->mechanics.get();
  problem.world = world_.get();
  problem.translation_weight = options.rrt.motion.translation_weight;
  problem.rotation_weight = options.rrt.motion.rotation_weight;
  problem.max_step = verify_options_.max_step;
  problem.penetration_limit = verify_options_.penetration_limit;
  problem.contact_gap_limit = verify_options_.contact_gap_limit;
  // The search's plan as the optimizer template times it, at the optimizer's speeds where it has them.
  const Config& optimizer_config = plugins_->optimizer->config();
  auto speed = [&](const char* key, double fallback) {
    return optimizer_config.Has(key) ? optimizer_config.GetDouble(key) : fallback;
  };
  plan.level3.ran = true;
  // What is left of the budget, and never less than a tenth of it: the plan is already found.
  const double seconds = std::max(deadline.RemainingSeconds(), 0.1 * task.search.time_budget_s);
  const auto started = std::chrono::steady_clock::now();
  const OptimizationResult result =
      plugins_->optimizer->Optimize(problem, stop != nullptr ? stop->Sooner(seconds) : Deadline::After(seconds));
  plan.level3.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  // The search's plan at one fixed speed: the optimizer's reference timing, or the template's.
  const bool reference = result.success && result.reference_timing.times.size() == plan.steps.size();
  plan.level3.before = MeasureTrajectory(
      plan,
      reference ? result.reference_timing
                : FixedSpeedTiming(plan.steps, speed("max_speed", 0.1), speed("max_angular_speed", 0.5), 1.0),
      *plugins_->robot, checker_->object());
  const std::string id = plugins_->optimizer->plugin_id();
  if (!result.success) {
    plan.optimizer_message = id + " failed (" + result.message + "); the plan is the search's own";
    return plan;
  }
  if (result.steps.size() != plan.steps.size()) {
    plan.optimizer_message = id + " returned " + std::to_string(result.steps.size()) + " steps for " +
                             std::to_string(plan.steps.size()) + "; the plan is the search's own";
    return plan;
  }
  Plan optimised = plan;
  for (std::size_t i = 0; i < optimised.steps.size(); ++i) {
    // The optimizer may move forces and joints; the contacts stay on the placements the search chose.
    optimised.steps[i].environment_forces = result.steps[i].environment_forces;
    optimised.steps[i].robot_forces = result.steps[i].robot_forces;
    optimised.steps[i].object_pose = result.steps[i].object_pose;
  }
  if (!result.joints.positions.empty()) {
    optimised.joints = result.joints;
    optimised.visual = ExportVisual(*plugins_->robot, optimised);
  }
  // The execution follows the new poses; the relocation paths stay valid where the relocations did not move.
  bool relocations_moved = false;
  for (const RelocationMotion& m : plan.relocation_motions) {
    const auto k = static_cast<std::size_t>(m.step);
    relocations_moved = relocations_moved || PoseDistance(plan.steps[k].object_pose, optimised.steps[k].object_pose, 1, 1) > 0.0;
  }
  if (relocations_moved) optimised.relocation_motions = PlanRelocationMotions(*plugins_->robot, *world_, optimised);
  optimised.execution = ExportExecution(*plugins_->robot, optimised);
  optimised.step_times = result.times;
  optimised.relocation_times = result.relocation_times;
  if (!optimised.step_times.empty() && optimised.relocation_times.empty()) {
    optimised.relocation_times.assign(optimised.step_times.size(), 0.0);
  }
  const VerifyReport report = Verify(optimised);
  if (!report.ok) {
    plan.optimizer_message = id + "'s result fails verification (" + report.Summary(3) + "); the plan is the search's own";
    return plan;
  }
  optimised.optimizer_message = id + ": " + result.message;
  optimised.level3 = plan.level3;
  optimised.level3.kept = true;
  if (const auto timing = PlanTiming(optimised)) {
    optimised.level3.after = MeasureTrajectory(optimised, *timing, *plugins_->robot, checker_->object());
  }
  return optimised;
}

VerifyReport PlanningSetup::Verify(const Plan& plan) const {
  return VerifyPlan(plan, *world_, checker_->object(), *plugins_->robot, *plugins_->mechanics, verify_options_);
}

PlanningSetup::Written PlanningSetup::VerifyAndWrite(const Plan& plan, const std::string& folder,
                                                    const MoreFiles& more) const {
  Written w;
  w.report = Verify(plan);
  if (!w.report.ok) {
    CreateOutputFolder(folder, "give another output folder");
    w.rejected_file = (std::filesystem::path(folder) / "rejected-plan.json").string();
    WriteFileAtomically(w.rejected_file, PlanJsonText(plan));
    return w;
  }
  WritePlanFiles(plan, folder, more ? more(plan) : std::vector<OutputFile>{});
  w.ok = true;
  return w;
}

std::vector<PluginRecord> PluginRecords(const TaskPlugins& plugins) {
  std::vector<PluginRecord> records;
  auto add = [&](const char* kind, const auto& p) {
    if (!p) return;
    const auto& library = p.get_deleter().library;
    const PluginInfo* info = library ? library->Find(p->plugin_id()) : nullptr;
    records.push_back({kind, p->plugin_id(), info ? info->version : "", p->config()});
  };
  add("robot", plugins.robot);
  add("mechanics", plugins.mechanics);
  add("task", plugins.task);
  add("optimizer", plugins.optimizer);
  return records;
}

std::vector<std::string> PluginMismatches(const Plan& plan, const TaskPlugins& plugins) {
  std::vector<std::string> lines;
  for (const PluginRecord& record : plan.plugins) {
    const Plugin* used = record.kind == "robot"       ? static_cast<const Plugin*>(plugins.robot.get())
                         : record.kind == "mechanics" ? plugins.mechanics.get()
                         : record.kind == "task"      ? static_cast<const Plugin*>(plugins.task.get())
                                                      : static_cast<const Plugin*>(plugins.optimizer.get());
    if (used == nullptr || used->plugin_id() != record.id) {
      lines.push_back("the plan was made with " + record.kind + " '" + record.id + "', the task now names " +
                      (used != nullptr ? "'" + used->plugin_id() + "'" : std::string("none")));
    }
  }
  return lines;
}

Plan PlanForTask(const Plan& plan, const TaskSpec& task, bool* differs) {
  const double threshold = task.search.rrt.goal_threshold;
  if (differs != nullptr) {
    *differs = !(PoseDistance(plan.start, task.start, 1, 1) <= 1e-9 && PoseDistance(plan.goal, task.goal, 1, 1) <= 1e-9 &&
                 std::abs(plan.goal_threshold - threshold) <= 1e-12);
  }
  Plan checked = plan;
  checked.start = task.start;
  checked.goal = task.goal;
  checked.goal_threshold = threshold;
  return checked;
}

}  // namespace dexplan
