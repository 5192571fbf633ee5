// Planning from C++ with dexplan::framework: load a task file, create its plugins, plan, check the plan and
// write it. The same steps `dexplan plan` takes, for programs that generate tasks or post-process plans.
//   plan_a_task TASK.yaml [OUTPUT_FOLDER]
#include <iostream>
#include <string>

#include "dexplan/config/task_file.h"
#include "dexplan/sdk/errors.h"
#include "dexplan/plan/plan_io.h"
#include "dexplan/session/session.h"
#include "dexplan/session/task_plugins.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: plan_a_task TASK.yaml [OUTPUT_FOLDER]\n";
    return 2;
  }
  try {
    dexplan::TaskSpec task = dexplan::LoadTaskFile(argv[1]);
    task.search.time_budget_s = 10;  // tasks can be changed before planning
    const dexplan::TaskPlugins plugins = dexplan::CreateTaskPlugins(task);
    const dexplan::PlanningSetup setup = dexplan::PlanningSetup::Build(task, plugins);

    const dexplan::Plan plan = setup.MakePlan(task);
    if (!plan.found) {
      std::cout << "no plan within " << task.search.time_budget_s << " s\n";
      return 1;
    }
    const dexplan::VerifyReport report = setup.Verify(plan);
    std::cout << plan.steps.size() << " steps, " << plan.relocations << " relocations, level-1 reward "
              << plan.level1_reward << "; " << report.Summary() << "\n";
    // The object's path, step by step.
    const dexplan::Pose& last = plan.steps.back().object_pose;
    std::cout << "ends at (" << last.position.transpose() << ")\n";
    if (argc > 2 && report.ok) {
      dexplan::WritePlanFiles(plan, argv[2]);
      std::cout << "written to " << argv[2] << "\n";
    }
    return report.ok ? 0 : 3;
  } catch (const dexplan::Error& e) {
    std::cerr << e.what() << "\n";
    return e.exit_code();
  }
}
