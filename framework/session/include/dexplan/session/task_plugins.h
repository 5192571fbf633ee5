#pragma once
/// @file
/// Creating and configuring the plugins a task file names, all or nothing.

#include <memory>

#include "dexplan/config/task_file.h"
#include "dexplan/sdk/mechanics.h"
#include "dexplan/sdk/optimizer.h"
#include "dexplan/sdk/robot.h"
#include "dexplan/sdk/task.h"
#include "dexplan/plugin_host/plugin_host.h"

namespace dexplan {

struct TaskPlugins {
  std::unique_ptr<PluginHost> host;
  PluginPtr<Robot> robot;
  PluginPtr<Mechanics> mechanics;
  PluginPtr<Task> task;
  PluginPtr<Optimizer> optimizer;  ///< null when the task file names none
};

/// Finds, loads, creates and configures the robot, mechanics, task and (optional) optimizer plugins of a task,
/// searching the task's plugin_paths first. Either every plugin is ready or an error is thrown and nothing is kept.
/// @throws PluginError (not found, load, ABI, duplicate, wrong kind) or ConfigError (a config block that does not
///         fit the plugin's schema), each with the task file position.
TaskPlugins CreateTaskPlugins(const TaskSpec& task);

/// Another set of the search's plugins of a task (robot, mechanics, task: fresh instances, configured alike) from
/// the libraries `plugins` loaded, for a parallel search's worker: one instance is only ever used by one thread at a
/// time (the plugin contract, docs/parallel.md). Its host is null and its optimizer none; `plugins` must outlive it.
TaskPlugins CreateWorkerPlugins(const TaskSpec& task, const TaskPlugins& plugins);

}  // namespace dexplan
