#pragma once
/// @file
/// The subcommands of `dexplan`. Each returns the process exit status: 0 success (a plan was found), 1 no plan
/// within the budget, 2 invalid input, 3 a plugin error.

#include <string>
#include <vector>

namespace dexplan::cli {

struct PluginsOptions {
  bool verbose = false;
  std::vector<std::string> paths;  ///< searched before the default paths
};
int RunPlugins(const PluginsOptions& options);

struct PlanOptions {
  std::string task;
  bool dry_run = false;
};
int RunPlan(const PlanOptions& options);

struct NewPluginOptions {
  std::string kind;
  std::string name;
  std::string destination;
};
int RunNewPlugin(const NewPluginOptions& options);

}  // namespace dexplan::cli
