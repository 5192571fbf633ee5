// dexplan: plans dexterous manipulation by hierarchical contact exploration.
#include <filesystem>
#include <iostream>
#include <limits>

#include <CLI/CLI.hpp>

#include "arguments.h"
#include "commands.h"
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
  plan_cmd->add_option("task", plan.task, "The task file (.yaml), or a task folder of the original planner")->required();
  plan_cmd->add_flag("--dry-run", plan.dry_run, "Only load and check the task and its plugins, and report what would run");
  std::string plan_seed, plan_budget;
  auto* plan_seed_opt = plan_cmd->add_option("--seed", plan_seed, "The random seed (default: the task's search.seed)");
  auto* plan_budget_opt =
      plan_cmd->add_option("--time-budget", plan_budget, "Seconds to search (default: the task's search.time_budget_s)");
  std::string plan_threads;
  auto* plan_threads_opt = plan_cmd->add_option(
      "--threads", plan_threads,
      "Parallel search workers; the same seed and --threads give the same plan (default: the task's "
      "search.threads, else $DEXPLAN_THREADS, else one per core)");
  plan_cmd->add_flag("--anytime", plan.anytime,
                     "With several threads, return the first plan any worker finds: sooner, but not reproducible");
  plan_cmd->add_option("-o,--out", plan.out, "Folder for plan.json and output.csv (default: <task name>.plan beside the task)");
  plan_cmd->add_flag("-q,--quiet", plan.quiet, "No progress line");
  plan_cmd->add_flag("--explain", plan.explain,
                     "Print, every second, how far the search has come and why it refused contacts (by cause)");

  dexplan::cli::VerifyOptions verify;
  auto* verify_cmd = app.add_subcommand("verify", "Check a plan.json again, step by step, independently of the search");
  verify_cmd->add_option("plan", verify.plan, "The plan.json to check")->required();
  verify_cmd->add_option("--task", verify.task,
                         "Check it against this task, its start, goal and goal threshold (default: the task file the "
                         "plan names, with the plan's own start and goal)");

  dexplan::cli::ViewOptions view;
  auto* view_cmd = app.add_subcommand("view", "Write a plan's self-contained HTML page (3D, plots), and open it");
  view_cmd->add_option("plan", view.plan, "The plan.json to show")->required();
  view_cmd->add_option("--task", view.task, "The task it was made for (default: the task file the plan names)");
  view_cmd->add_option("-o,--out", view.out, "The page to write (default: plan.html beside plan.json)");
  view_cmd->add_flag("--open", view.open, "Open the page in the desktop's browser (xdg-open)");

  dexplan::cli::BenchOptions bench;
  auto* bench_cmd = app.add_subcommand("bench", "Run a suite of tasks x seeds in worker processes and report on it");
  bench_cmd->add_option("suite", bench.suite, "The suite file (.yaml), e.g. configs/suites/env.yaml");
  bench_cmd->add_option("--report", bench.report,
                        "Report on these results instead (results.jsonl files or folders of result.json files)");
  std::string bench_seeds, bench_jobs;
  auto* bench_seeds_opt = bench_cmd->add_option("--seeds", bench_seeds, "Seeds per task (default: the suite's)");
  auto* bench_jobs_opt =
      bench_cmd->add_option("-j,--jobs", bench_jobs, "Worker processes at once (default: the number of cores)");
  std::string bench_budget, bench_timeout;
  auto* bench_budget_opt =
      bench_cmd->add_option("--time-budget", bench_budget, "Every run's search budget in seconds (default: each task's)");
  std::string bench_threads;
  auto* bench_threads_opt = bench_cmd->add_option(
      "--threads", bench_threads,
      "Each run's parallel search workers (default: a task's search.threads, else the cores divided among the jobs)");
  auto* bench_timeout_opt = bench_cmd->add_option(
      "--timeout", bench_timeout, "Kill a run still going after this many seconds (default: 3 x budget + 30, at least 60)");
  bench_cmd->add_option("-o,--out", bench.out, "Output folder (default: <suite name>.bench here; an existing one is resumed)");
  bench_cmd->add_option("--compare", bench.compare, "Put these results (JSONL or folder) side by side with ours");
  bench_cmd->add_option("--write-manifest", bench.write_manifest,
                        "Only write the suite's problems to this manifest (JSONL) for dexplan batch");

  dexplan::cli::BatchOptions batch;
  auto* batch_cmd = app.add_subcommand("batch", "Run problems of a manifest (JSONL), printing one JSON line each");
  batch_cmd->add_option("manifest", batch.manifest, "The manifest: one JSON problem per line")->required();
  auto* shard_opt = batch_cmd->add_option("--shard", batch.shard, "Run shard i of n (0 <= i < n): lines i, i+n, i+2n, ...");
  std::string batch_index, batch_jobs;
  auto* batch_index_opt =
      batch_cmd->add_option("--index", batch_index, "Run only problem k (0-based, counting problem lines)")
          ->excludes(shard_opt);
  auto* batch_jobs_opt = batch_cmd->add_option("-j,--jobs", batch_jobs, "Worker processes at once (default 1)");
  batch_cmd->add_flag("--rerun", batch.rerun, "Run problems again even when their result.json exists");
  batch_cmd->add_flag("--in-process", batch.in_process, "Run the problem in this process (what each worker does)")
      ->group("");

  dexplan::cli::NewPluginOptions new_plugin;
  auto* new_cmd = app.add_subcommand("new-plugin", "Make a new plugin folder from a template");
  new_cmd->add_option("kind", new_plugin.kind, "robot, mechanics, task or optimizer")
      ->required()
      ->check(CLI::IsMember({"robot", "mechanics", "task", "optimizer"}));
  new_cmd->add_option("name", new_plugin.name, "The plugin id, [a-z][a-z0-9_]*")->required();
  new_cmd->add_option("--dest", new_plugin.destination, "Where to create the folder <name> (default: .)");
  new_cmd->add_option("--urdf", new_plugin.urdf,
                      "robot only: a hand from this URDF with no C++, as a task file for the urdf_hand robot plugin "
                      "(its leaf links the fingertips)");

  bool markdown = false;
  auto* options_cmd = app.add_subcommand("search-options", "List every key of a task file's search: map, with its "
                                                            "type, default and meaning");
  options_cmd->add_flag("--markdown", markdown, "As the Markdown table of docs/task-files.md");

  try {
    dexplan::cli::CheckCommandName(app, argc, argv);
  } catch (const dexplan::Error& e) {
    std::cerr << "dexplan: " << dexplan::ErrorKindName(e.kind()) << ": " << e.what() << "\n";
    return e.exit_code();
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  try {
    dexplan::cli::CheckNoEmptyValues(app);
    // Numbers read strictly here, before anything runs or is written.
    using dexplan::cli::WholeArgument;
    if (*plan_seed_opt) plan.seed = dexplan::cli::SeedArgument("--seed", plan_seed);
    if (*plan_threads_opt) plan.threads = static_cast<int>(WholeArgument("--threads", plan_threads, 1, 256));
    if (*bench_seeds_opt) bench.seeds = static_cast<int>(WholeArgument("--seeds", bench_seeds, 1, 1000000));
    if (*bench_jobs_opt) bench.jobs = static_cast<int>(WholeArgument("--jobs", bench_jobs, 0, 4096));
    if (*bench_threads_opt) bench.threads = static_cast<int>(WholeArgument("--threads", bench_threads, 1, 256));
    if (*batch_jobs_opt) batch.jobs = static_cast<int>(WholeArgument("--jobs", batch_jobs, 1, 4096));
    if (*batch_index_opt) {
      batch.index = WholeArgument("--index", batch_index, 0, std::numeric_limits<std::size_t>::max());
    }
    if (*plan_budget_opt) plan.time_budget_s = dexplan::cli::SecondsArgument("--time-budget", plan_budget, 0.001, 1e6);
    if (*bench_budget_opt) {
      bench.time_budget_s = dexplan::cli::SecondsArgument("--time-budget", bench_budget, 0.001, 1e6);
    }
    if (*bench_timeout_opt) bench.timeout_s = dexplan::cli::SecondsArgument("--timeout", bench_timeout, 1.0, 1e7);
    if (*plugins_cmd) return dexplan::cli::RunPlugins(plugins);
    if (*plan_cmd) return dexplan::cli::RunPlan(plan);
    if (*verify_cmd) return dexplan::cli::RunVerify(verify);
    if (*new_cmd) return dexplan::cli::RunNewPlugin(new_plugin);
    if (*view_cmd) return dexplan::cli::RunView(view);
    if (*bench_cmd) return dexplan::cli::RunBench(bench);
    if (*batch_cmd) return dexplan::cli::RunBatch(batch);
    if (*options_cmd) return dexplan::cli::RunSearchOptions(markdown);
  } catch (const dexplan::Error& e) {
    std::cerr << "dexplan: " << dexplan::ErrorKindName(e.kind()) << ": " << e.what() << "\n";
    return e.exit_code();
  } catch (const std::filesystem::filesystem_error& e) {
    // A file or folder the system refused: the user's to fix (a path, its permissions, the disk).
    std::cerr << "dexplan: input error: cannot use " << (e.path1().empty() ? std::string("a file") : e.path1().string())
              << ": " << e.code().message() << "; check the path, its permissions and the disk\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "dexplan: internal error: " << e.what() << "\n"
              << "This is a bug in dexplan; please report it with the command and task file.\n";
    return 3;
  }
  return 2;
}
