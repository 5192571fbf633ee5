#include "dexplan/session/task_plugins.h"

namespace dexplan {

namespace {

// The plugins the search calls (robot, mechanics, task), created and configured from the task's blocks.
void CreateSearchPlugins(PluginHost& host, const TaskSpec& spec, TaskPlugins& plugins) {
  plugins.robot = host.Create<Robot>(spec.robot.id, spec.robot.config, spec.robot.where);
  plugins.mechanics = host.Create<Mechanics>(spec.mechanics.id, spec.mechanics.config, spec.mechanics.where);
  plugins.task = host.Create<Task>(spec.task.id, spec.task.config, spec.task.where);
}

}  // namespace

TaskPlugins CreateTaskPlugins(const TaskSpec& spec) {
  std::vector<PluginSearchPath> paths;
  for (const auto& p : spec.plugin_paths) paths.push_back({p, "plugin_paths in " + spec.file});
  TaskPlugins plugins;
  plugins.host = std::make_unique<PluginHost>(std::move(paths));
  PluginHost& host = *plugins.host;
  CreateSearchPlugins(host, spec, plugins);
  if (spec.optimizer) {
    plugins.optimizer = host.Create<Optimizer>(spec.optimizer->id, spec.optimizer->config, spec.optimizer->where);
  }
  return plugins;
}

TaskPlugins CreateWorkerPlugins(const TaskSpec& spec, const TaskPlugins& plugins) {
  TaskPlugins worker;
  CreateSearchPlugins(*plugins.host, spec, worker);
  return worker;
}

}  // namespace dexplan
