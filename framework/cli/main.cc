// dexplan: plans dexterous manipulation by hierarchical contact exploration.
#include <iostream>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "dexplan/sdk/errors.h"
#include "dexplan/sdk/version.h"

int main(int argc, char** argv) {
  CLI::App app{"dexplan " DEXPLAN_VERSION ": plans how a robot moves an object with its fingertips and the environment."};
  app.set_version_flag("--version", "dexplan " DEXPLAN_VERSION " (plugin SDK " DEXPLAN_SDK_VERSION_STRING ")");
  app.require_subcommand(1);

  dexplan::cli::PluginsOptions plugins;
  auto* plugins_cmd = app.add_subcommand("plugins", "List every plugin found: kind, id, version, library");
  plugins_cmd->add_flag("-v,--verbose", plugins.verbose, "Also list each plugin's parameters and their docs");
  plugins_cmd->add_option("--path", plugins.paths, "Also search this folder or .so first (repeatable)");

  dexplan::cli::PlanOptions plan;
  auto* plan_cmd = app.add_subcommand("plan", "Load and check a task file and its plugins, and plan");
  plan_cmd->add_option("task", plan.task, "The task file (.yaml)")->required();
  plan_cmd->add_flag("--dry-run", plan.dry_run, "Only load and check the task and its plugins, and report what would run");

  dexplan::cli::NewPluginOptions new_plugin;
  auto* new_cmd = app.add_subcommand("new-plugin", "Make a new plugin folder from a template");
  new_cmd->add_option("kind", new_plugin.kind, "robot, mechanics, task or optimizer")
      ->required()
      ->check(CLI::IsMember({"robot", "mechanics", "task", "optimizer"}));
  new_cmd->add_option("name", new_plugin.name, "The plugin id, [a-z][a-z0-9_]*")->required();
  new_cmd->add_option("--dest", new_plugin.destination, "Where to create the folder <name> (default: .)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  try {
    if (*plugins_cmd) return dexplan::cli::RunPlugins(plugins);
    if (*plan_cmd) return dexplan::cli::RunPlan(plan);
    if (*new_cmd) return dexplan::cli::RunNewPlugin(new_plugin);
  } catch (const dexplan::Error& e) {
    std::cerr << "dexplan: " << dexplan::ErrorKindName(e.kind()) << ": " << e.what() << "\n";
    return e.exit_code();
  } catch (const std::exception& e) {
    std::cerr << "dexplan: internal error: " << e.what() << "\n"
              << "This is a bug in dexplan; please report it with the command and task file.\n";
    return 3;
  }
  return 2;
}
