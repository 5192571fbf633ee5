#include "dexplan/session/task_plugins.h"

namespace dexplan {

TaskPlugins CreateTaskPlugins(const TaskSpec& spec) {
  std::vector<PluginSearchPath> paths;
  for (const auto& p : spec.plugin_paths) paths.push_back({p, "plugin_paths in " + spec.file});
  TaskPlugins plugins;
  plugins.host = std::make_unique<PluginHost>(std::move(paths));
  PluginHost& host = *plugins.host;
  plugins.robot = host.Create<Robot>(spec.robot.id, spec.robot.config, spec.robot.where);
  plugins.mechanics = host.Create<Mechanics>(spec.mechanics.id, spec.mechanics.config, spec.mechanics.where);
  plugins.task = host.Create<Task>(spec.task.id, spec.task.config, spec.task.where);
  if (spec.optimizer) {
    plugins.optimizer = host.Create<Optimizer>(spec.optimizer->id, spec.optimizer->config, spec.optimizer->where);
  }
  return plugins;
}

TaskPlugins CreateWorkerPlugins(const TaskSpec& spec, const TaskPlugins& plugins) {
  TaskPlugins worker;
  PluginHost& host = *plugins.host;
  worker.robot = host.Create<Robot>(spec.robot.id, spec.robot.config, spec.robot.where);
  worker.mechanics = host.Create<Mechanics>(spec.mechanics.id, spec.mechanics.config, spec.mechanics.where);
  worker.task = host.Create<Task>(spec.task.id, spec.task.config, spec.task.where);
  return worker;
}

}  // namespace dexplan
