#include "commands.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "dexplan/config/hidex_import.h"
#include "dexplan/config/task_file.h"
#include "dexplan/config/task_source.h"
#include "dexplan/plan/plan_io.h"
#include "dexplan/session/session.h"
#include "dexplan/sdk/errors.h"
#include "dexplan/sdk/math.h"
#include "dexplan/plugin_host/plugin_host.h"
#include "dexplan/session/task_plugins.h"
#include "dexplan/world/world.h"
#include "urdf_hand_task.h"
#if DEXPLAN_HAVE_VIEWER
#include "dexplan/viewer/view.h"
#endif

extern char** environ;

namespace dexplan::cli {

namespace fs = std::filesystem;

namespace {

std::string Pad(const std::string& s, std::size_t width) {
  return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}

std::string PoseText(const Pose& p) {
  const Vector7 v = p.ToVector();
  std::ostringstream s;
  s << "position (" << v[0] << ", " << v[1] << ", " << v[2] << "), quaternion (" << v[3] << ", " << v[4] << ", "
    << v[5] << ", " << v[6] << ")";
  return s.str();
}

void PrintParameters(const ParameterSchema& schema, const std::string& indent) {
  if (schema.empty()) {
    std::cout << indent << "(no parameters)\n";
    return;
  }
  std::size_t width = 0;
  for (const auto& p : schema.parameters()) width = std::max(width, p.name.size());
  for (const auto& p : schema.parameters()) {
    std::cout << indent << Pad(p.name, width + 2) << p.Describe() << "\n"
              << indent << std::string(width + 2, ' ') << p.doc << "\n";
  }
}

std::string Describe(const Plugin& plugin, const PluginHost& host) {
  std::string library;
  for (const auto& e : host.index()) {
    if (e.id == plugin.plugin_id()) library = e.library_path;
  }
  return plugin.plugin_id() + "  " + plugin.config().ToString() + "\n                (" + library + ")";
}

}  // namespace

int RunPlugins(const PluginsOptions& options) {
  std::vector<PluginSearchPath> first;
  for (const auto& p : options.paths) first.push_back({p, "--path"});
  PluginHost host(std::move(first));
  const auto libraries = host.LoadAll();

  struct Row {
    std::string kind, id, version, library;
    const ParameterSchema* schema;
    PluginPtr<Plugin> object;
  };
  std::vector<Row> rows;
  std::vector<std::string> errors;
  std::map<std::string, std::vector<std::string>> libraries_of_id;
  for (const auto& status : libraries) {
    if (!status.library) {
      errors.push_back(status.error);
      continue;
    }
    for (const auto& info : status.library->plugins()) {
      libraries_of_id[info.id].push_back(info.library_path);
      Row row{info.kind, info.id, info.version, info.library_path, nullptr, nullptr};
      if (options.verbose) {
        try {
          row.object = status.library->Create(info.id);
          row.schema = &row.object->Schema();
        } catch (const Error& e) {
          errors.push_back(e.what());
        }
      }
      rows.push_back(std::move(row));
    }
  }
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    const auto& kinds = PluginKinds();
    const auto ka = std::find(kinds.begin(), kinds.end(), a.kind) - kinds.begin();
    const auto kb = std::find(kinds.begin(), kinds.end(), b.kind) - kinds.begin();
    return ka != kb ? ka < kb : a.id < b.id;
  });

  std::cout << "dexplan " << DEXPLAN_VERSION << " (plugin SDK " << DEXPLAN_SDK_VERSION_STRING << "): " << rows.size()
            << " plugin" << (rows.size() == 1 ? "" : "s") << " in " << (libraries.size() - errors.size() > 0 ? libraries.size() : 0)
            << " librar" << (libraries.size() == 1 ? "y" : "ies") << "\n";
  if (!rows.empty()) {
    std::size_t wid = 2, wver = 7;
    for (const auto& r : rows) {
      wid = std::max(wid, r.id.size());
      wver = std::max(wver, r.version.size());
    }
    std::cout << "\n" << Pad("KIND", 11) << Pad("ID", wid + 2) << Pad("VERSION", wver + 2) << "LIBRARY\n";
    for (const auto& r : rows) {
      std::cout << Pad(r.kind, 11) << Pad(r.id, wid + 2) << Pad(r.version, wver + 2) << r.library << "\n";
      if (options.verbose && r.schema != nullptr) {
        PrintParameters(*r.schema, "    ");
        std::cout << "\n";
      }
    }
  }
  std::cout << "\nSearched:";
  for (const auto& p : host.search_paths()) {
    std::error_code ec;
    std::cout << "\n  " << p.path << " (" << p.origin << ")" << (fs::exists(p.path, ec) ? "" : " [does not exist]");
  }
  std::cout << "\n";
  for (const auto& w : host.warnings()) std::cerr << "dexplan: warning: " << w << "\n";
  for (const auto& p : host.index_problems()) std::cerr << "dexplan: warning: skipped " << p << "\n";
  int status = 0;
  for (const auto& [id, libs] : libraries_of_id) {
    if (libs.size() > 1) {
      std::cerr << "dexplan: duplicate plugin: id '" << id << "' is offered by " << libs.size()
                << " libraries: " << JoinNames(libs) << "; task files naming it will fail until one is removed\n";
      status = 3;
    }
  }
  for (const auto& e : errors) {
    std::cerr << "dexplan: plugin error: " << e << "\n";
    status = 3;
  }
  return status;
}

namespace {

// The default output folder: beside the task file (or the original's task folder), named after it:
// configs/pushing.yaml -> configs/pushing.plan, tasks/wall/ -> tasks/wall.plan.
std::string DefaultOutputFolder(const std::string& path) {
  fs::path p = fs::absolute(fs::path(path)).lexically_normal();
  if (p.filename() == "setup.yaml") p = p.parent_path();
  if (p.filename().empty()) p = p.parent_path();  // a trailing slash
  const std::string name = p.stem().string().empty() ? "task" : p.stem().string();
  return (p.parent_path() / (name + ".plan")).string();
}

void PrintTask(const TaskSpec& task, const TaskPlugins& plugins) {
  std::cout << "task         " << task.file << "\n";
  const ObjectDescription& object = task.world.object;
  std::cout << "object       " << DescribeGeometry(object.geometry) << ", mass " << NumberText(object.mass) << ", "
            << (object.surface_points_file.empty()
                    ? NumberText(object.surface_points) + " surface points sampled on the shape"
                    : "surface points from " + object.surface_points_file + " (at most " +
                          NumberText(object.surface_points) + ")")
            << "\n";
  const auto& environment = task.world.environment;
  std::cout << "environment  " << environment.size() << " bod" << (environment.size() == 1 ? "y" : "ies");
  for (const auto& b : environment) {
    std::cout << "\n               " << DescribeGeometry(b.geometry) << " at (" << NumberText(b.pose.position.x()) << ", "
              << NumberText(b.pose.position.y()) << ", " << NumberText(b.pose.position.z()) << ")";
  }
  std::cout << "\n";
  const PhysicsDescription& physics = task.world.physics;
  std::cout << "physics      friction robot " << NumberText(physics.robot_friction) << ", environment "
            << NumberText(physics.environment_friction) << "; weight [" << physics.weight.transpose()
            << "]; contact threshold " << NumberText(physics.contact_threshold) << "\n";
  std::cout << "robot        " << Describe(*plugins.robot, *plugins.host) << "\n";
  std::cout << "mechanics    " << Describe(*plugins.mechanics, *plugins.host) << "\n";
  std::cout << "task         " << Describe(*plugins.task, *plugins.host) << "\n";
  std::cout << "optimizer    " << (plugins.optimizer ? Describe(*plugins.optimizer, *plugins.host) : "none") << "\n";
  std::cout << "start        " << PoseText(task.start) << "\n";
  std::cout << "goal         " << PoseText(task.goal) << "\n";
  // Every search option with its value, as the option table declares them.
  const Config search = SearchOptionsToConfig(task.search);
  auto line = [](const Config& map, bool skip_sections) {
    std::string text;
    for (const auto& [key, value] : map.Entries()) {
      if (skip_sections && value.IsMap()) continue;
      text += (text.empty() ? "" : ", ") + key + " " + (value.IsString() ? value.AsString() : value.ToString());
    }
    return text;
  };
  std::cout << "search       " << line(search, true) << "\n";
  for (const auto& [key, value] : search.Entries()) {
    if (value.IsMap()) std::cout << "  " << Pad(key, 11) << line(value, false) << "\n";
  }
}

std::string Fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

// "12 checked; refused: 3 unreachable (finger 0: 2, finger 2: 1 of 3 sampled), 5 in collision, ..." (what was
// refused only).
std::string RefusalText(const RejectionCounts& c) {
  auto by_finger = [&](const std::vector<std::uint64_t>& counts) {
    std::string text;
    for (std::size_t f = 0; f < counts.size(); ++f) {
      if (counts[f] == 0) continue;
      text += (text.empty() ? "" : ", ") + std::string("finger ") + std::to_string(f) + ": " + std::to_string(counts[f]);
    }
    return text.empty() ? text : " (" + text + " of " + std::to_string(c.sampled) + " sampled)";
  };
  std::string text = std::to_string(c.checked) + " checked";
  if (c.refused() == 0) return text + ", none refused";
  std::vector<std::string> parts;
  if (c.unreachable > 0) parts.push_back(std::to_string(c.unreachable) + " unreachable" + by_finger(c.unreachable_by_finger));
  if (c.in_collision > 0) parts.push_back(std::to_string(c.in_collision) + " in collision" + by_finger(c.collision_by_finger));
  if (c.mechanics > 0) parts.push_back(std::to_string(c.mechanics) + " mechanics infeasible");
  if (c.relocation_not_held > 0) parts.push_back(std::to_string(c.relocation_not_held) + " regrasps not held still");
  if (c.relocation_no_path > 0) parts.push_back(std::to_string(c.relocation_no_path) + " regrasps without a finger path");
  text += "; refused: ";
  for (std::size_t i = 0; i < parts.size(); ++i) text += (i > 0 ? ", " : "") + parts[i];
  return text;
}

// A number to 4 decimals, for reading (-0 as 0).
std::string Rounded(double v) { return NumberText(std::round(v * 1e4) / 1e4 + 0.0); }

// "[x, y, z, qx, qy, qz, qw]" to 4 decimals (a pose for reading, not for copying back exactly).
std::string RoundedPoseText(const Pose& pose) {
  const Vector7 v = pose.ToVector();
  std::string text = "[";
  for (int i = 0; i < 7; ++i) text += (i > 0 ? ", " : "") + Rounded(v[i]);
  return text + "]";
}

// "at best 40 % of a path held".
std::string HeldText(const SearchDiagnosis& d) {
  return "at best " + std::to_string(std::lround(100 * d.level2_best_held)) + " % of a path held";
}

}  // namespace

namespace {

std::string ThreadsText(const SearchOptions& search) {
  const int threads = ResolveThreads(search.threads);
  if (threads == 1) return "1 thread";
  return std::to_string(threads) + " threads" + (search.anytime ? " (anytime: the first plan, not reproducible)" : "");
}

}  // namespace

int RunPlan(const PlanOptions& options) {
  std::vector<std::string> notes;
  TaskSpec task = LoadTaskSource(options.task, Config(), &notes);
  if (options.seed) task.search.seed = *options.seed;
  if (options.time_budget_s) task.search.time_budget_s = *options.time_budget_s;  // checked by main.cc
  if (options.threads) task.search.threads = *options.threads;
  if (options.anytime) task.search.anytime = true;
  const TaskPlugins plugins = CreateTaskPlugins(task);
  for (const auto& w : plugins.host->warnings()) std::cerr << "dexplan: warning: " << w << "\n";
  // Everything up to the search, for a dry run too: "valid" means the plan would start.
  const PlanningSetup setup = PlanningSetup::Build(task, plugins);

  if (options.dry_run) {
    PrintTask(task, plugins);
    for (const auto& n : notes) std::cout << "note         " << n << "\n";
    std::cout << "\nThe task and its plugins are valid.\n";
    return 0;
  }

  const std::string out = options.out.empty() ? DefaultOutputFolder(options.task) : options.out;
  // Before the search, so that a folder the plan cannot be written into fails now, not after the budget.
  CheckOutputFolder(out, options.out.empty() ? "give --out a folder you can write into"
                                             : "give --out a folder you can write into (it is created if needed)");
  std::cout << "dexplan " << DEXPLAN_VERSION << ": planning " << task.file << "\n"
            << "  object " << DescribeGeometry(task.world.object.geometry) << " with " << setup.world().ObjectSurfacePoints().size()
            << " surface points; robot " << plugins.robot->plugin_id() << " (" << plugins.robot->NumFingers()
            << " finger" << (plugins.robot->NumFingers() == 1 ? "" : "s") << "), mechanics "
            << plugins.mechanics->plugin_id() << ", task " << plugins.task->plugin_id() << "\n"
            << "  seed " << task.search.seed << ", time budget " << NumberText(task.search.time_budget_s) << " s, "
            << ThreadsText(task.search) << "\n"
            << std::flush;

  // Progress on one line, rewritten, only on a terminal (never in files or pipes).
  const bool show_progress = !options.quiet && !options.explain && isatty(STDOUT_FILENO) != 0;
  ProgressCallback progress;
  if (options.explain) {
    auto next = std::make_shared<double>(1.0);
    progress = [next](const SearchProgress& p) {
      if (p.elapsed_s < *next) return;
      *next = std::floor(p.elapsed_s) + 1.0;
      const SearchDiagnosis& d = p.diagnosis;
      std::cout << "  " << Fixed(p.elapsed_s, 1) << " s: " << p.rrt_nodes << " RRT nodes, " << d.goal_paths
                << " at the goal, closest " << Rounded(d.closest_distance) << "; level 2: " << d.level2_searches
                << " searches, " << HeldText(d) << "\n"
                << "      RRT contacts " << RefusalText(d.rrt) << "\n"
                << "      level-2 candidates " << RefusalText(d.level2) << "\n"
                << std::flush;
    };
  } else if (show_progress) {
    progress = [](const SearchProgress& p) {
      std::cout << "\r  " << Fixed(p.elapsed_s, 1) << " s: " << p.level1_iterations << " level-1 iterations, "
                << p.rrt_nodes << " RRT nodes, " << p.plans_evaluated << " paths evaluated, best reward "
                << Fixed(p.best_reward, 3) << "   " << std::flush;
    };
  }
  const Plan plan = setup.MakePlan(task, progress);
  if (show_progress) std::cout << "\r" << std::string(100, ' ') << "\r" << std::flush;

  const SearchStats& st = plan.stats;
  std::cout << "\nsearch       " << Fixed(st.total_time_s, 2) << " s, " << st.level1_iterations << " level-1 iterations, "
            << st.level1_nodes << " level-1 nodes, " << st.rrt_nodes << " RRT nodes, " << st.level2_searches
            << " level-2 searches, " << plan.stats.mechanics_checks << " mechanics checks"
            << (st.restarts > 0 ? ", " + std::to_string(st.restarts) + " restart" + (st.restarts == 1 ? "" : "s") : "")
            << (st.stopped_by_budget ? " (stopped by the time budget)" : "") << "\n";
  if (st.threads > 1) {
    std::cout << "threads      " << st.threads << " workers; "
              << (plan.found ? "the plan is worker " + std::to_string(st.worker) + "'s, the counts above its own"
                             : "the counts above are their sums")
              << "\n";
  }
  if (!plan.found) {
    const SearchDiagnosis& d = st.diagnosis;
    std::cout << "result       no plan found within " << NumberText(task.search.time_budget_s) << " s\n"
              << "closest      " << Rounded(d.closest_distance) << " from the goal (goal threshold "
              << NumberText(d.goal_threshold) << "), at " << RoundedPoseText(d.closest_pose) << "\n"
              << "rrt          " << d.goal_paths << " path" << (d.goal_paths == 1 ? "" : "s")
              << " reached the goal region; contacts " << RefusalText(d.rrt) << "\n"
              << "level 2      " << d.level2_searches << " search" << (d.level2_searches == 1 ? "" : "es")
              << ", " << HeldText(d) << "; candidates " << RefusalText(d.level2) << "\n"
              << "cause        " << d.Cause() << "\n";
    const std::string file = WriteNoPlanFile(plan, out);
    std::cout << "written      " << file;
    if (fs::exists(fs::path(out) / "plan.json")) std::cout << " (the plan.json there is an earlier run's)";
    std::cout << "\n";
    return 1;
  }
  PlanningSetup::MoreFiles page;
#if DEXPLAN_HAVE_VIEWER
  page = [&setup](const Plan& p) { return std::vector<OutputFile>{PlanHtmlFile(p, setup.world())}; };
#endif
  const PlanningSetup::Written written = setup.VerifyAndWrite(plan, out, page);
  const VerifyReport& report = written.report;
  if (!written.ok) {
    std::cout << "result       the plan found fails verification (" << report.Summary(5)
              << ")\n             kept as " << written.rejected_file << " for a bug report; no plan was written\n";
    return 3;
  }
  std::cout << "result       plan found: " << plan.steps.size() << " steps, " << plan.relocations
            << " finger relocation" << (plan.relocations == 1 ? "" : "s") << ", "
            << plan.environment_contact_changes << " environment contact change"
            << (plan.environment_contact_changes == 1 ? "" : "s") << "; first plan after "
            << Fixed(st.time_to_first_plan_s, 2) << " s\n"
            << "reward       level 1 " << Fixed(plan.level1_reward, 4) << ", level 2 " << Fixed(plan.level2_reward, 4)
            << "\n"
            << "verified     " << report.Summary() << "\n";
  if (!plan.optimizer_message.empty()) std::cout << "optimizer    " << plan.optimizer_message << "\n";
  std::vector<std::string> files = {"plan.json", "output.csv"};
  if (!plan.execution.empty()) files.push_back("execution.csv");
#if DEXPLAN_HAVE_VIEWER
  files.push_back("plan.html");
#endif
  std::cout << "written      ";
  for (std::size_t i = 0; i < files.size(); ++i) std::cout << (i > 0 ? ", " : "") << (fs::path(out) / files[i]).string();
  std::cout << "\n";
#if !DEXPLAN_HAVE_VIEWER
  std::cout << "viewer       no plan.html: this dexplan was built without the viewer (DEXPLAN_BUILD_VIEWER=OFF)\n";
#endif
  return 0;
}

int RunVerify(const VerifyOptions& options) {
  const Plan plan = ReadPlanFile(options.plan);
  const std::string task_path = options.task.empty() ? plan.task_file : options.task;
  if (task_path.empty()) throw InputError(options.plan + " names no task file; give it with --task");
  TaskSpec task = LoadTaskSource(task_path);
  task.search.seed = plan.seed;  // the world is built from the run's seed (surface point subsampling)
  const TaskPlugins plugins = CreateTaskPlugins(task);
  for (const std::string& line : PluginMismatches(plan, plugins)) std::cerr << "dexplan: warning: " << line << "\n";
  const PlanningSetup setup = PlanningSetup::Build(task, plugins);
  if (!plan.found) {
    std::cout << options.plan << ": holds no plan (the search found none)\n";
    return 1;
  }
  // A task given with --task is the one to check against: its start, goal and goal threshold, not the ones the
  // plan records (which hold any overrides of the run, from a manifest, say, and are used without --task).
  Plan checked = plan;
  if (!options.task.empty()) {
    bool differs = false;
    checked = PlanForTask(plan, task, &differs);
    if (differs) {
      std::cout << options.plan << ": made for another start, goal or goal threshold than " << options.task
                << "'s; checking it against the task's\n";
    }
  }
  const VerifyReport report = setup.Verify(checked);
  std::cout << options.plan << ": " << report.Summary() << "\n";
  return report.ok ? 0 : 1;
}

namespace {
std::string TemplatesDir() {
  // <prefix>/bin/dexplan and <prefix>/share/dexplan/templates, installed or in the build tree (which mirrors it).
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path templates = exe.parent_path().parent_path() / DEXPLAN_INSTALL_TEMPLATES_SUBDIR;
  if (ec || !fs::exists(templates / "new_plugin.cmake", ec)) {
    throw InputError("cannot find dexplan's plugin templates in " + templates.string() +
                     " (beside this dexplan, in <prefix>/" DEXPLAN_INSTALL_TEMPLATES_SUBDIR "); reinstall dexplan");
  }
  return templates.string();
}
}  // namespace

int RunNewPlugin(const NewPluginOptions& options) {
  if (!options.urdf.empty()) {
    if (options.kind != "robot") {
      throw InputError("new-plugin: --urdf makes a hand, so a robot: give `dexplan new-plugin robot " + options.name +
                       " --urdf " + options.urdf + "`");
    }
    return RunNewUrdfHand(options.name, options.urdf, options.destination);
  }
  const std::string script = (fs::path(TemplatesDir()) / "new_plugin.cmake").string();
  const std::string dest = options.destination.empty() ? "." : options.destination;
  std::vector<std::string> args = {"cmake", "-DKIND=" + options.kind, "-DNAME=" + options.name, "-DDEST=" + dest, "-P",
                                   script};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, "cmake", nullptr, nullptr, argv.data(), environ) != 0) {
    throw InputError("cannot run cmake (needed to instantiate the template); install cmake");
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? 0 : 2;
}

int RunSearchOptions(bool markdown) {
  if (markdown) {
    std::cout << SearchOptionsMarkdown();
    return 0;
  }
  std::size_t width = 0;
  for (const SearchOption& o : SearchOptionTable()) width = std::max(width, o.Key().size());
  std::cout << "The keys of a task file's search: map (rrt.x is search: {rrt: {x: ...}}):\n\n";
  for (const SearchOption& o : SearchOptionTable()) {
    std::cout << "  " << Pad(o.Key(), width + 2) << o.Describe() << "\n  " << std::string(width + 2, ' ')
              << o.parameter.doc << "\n";
  }
  return 0;
}

int RunView(const ViewOptions& options) {
#if !DEXPLAN_HAVE_VIEWER
  (void)options;
  throw InputError("dexplan view: this dexplan was built without the viewer (DEXPLAN_BUILD_VIEWER=OFF); configure "
                   "with -DDEXPLAN_BUILD_VIEWER=ON (it needs Node.js and the viewer's npm packages: ./setup.sh)");
#else
  const Plan plan = ReadPlanFile(options.plan);
  const std::string task_path = options.task.empty() ? plan.task_file : options.task;
  if (task_path.empty()) throw InputError(options.plan + " names no task file; give it with --task");
  TaskSpec task = LoadTaskSource(task_path);
  task.search.seed = plan.seed;  // the world of the run (surface points are drawn from its seed)
  Rng rng = WorldRng(task.search.seed);
  const std::unique_ptr<World> world = World::Build(task.world, rng);
  const std::string out =
      options.out.empty() ? (fs::path(options.plan).parent_path() / "plan.html").string() : options.out;
  WritePlanHtml(plan, *world, out);
  std::cout << "written      " << out << "\n";
  if (!options.open) return 0;
  const std::string url = "file://" + fs::absolute(out).string();
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((display == nullptr || *display == '\0') && (wayland == nullptr || *wayland == '\0')) {
    std::cout << "not opened   there is no display (DISPLAY and WAYLAND_DISPLAY are unset); open " << url
              << " in a browser\n";
    return 0;
  }
  // The desktop's browser, detached: dexplan does not wait for it, only for a quick failure of xdg-open.
  std::vector<std::string> args = {"xdg-open", out};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, "xdg-open", nullptr, nullptr, argv.data(), environ) != 0) {
    std::cout << "not opened   xdg-open is not available; open " << url << " in a browser\n";
    return 0;
  }
  for (int i = 0; i < 20; ++i) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) {
      if (WIFEXITED(status) && WEXITSTATUS(status) == 0) break;
      std::cout << "not opened   xdg-open failed"
                << (WIFEXITED(status) ? " (exit status " + std::to_string(WEXITSTATUS(status)) + ")" : std::string())
                << "; open " << url << " in a browser\n";
      return 0;
    }
    usleep(50000);
  }
  std::cout << "opened       " << url << " with xdg-open\n";
  return 0;
#endif
}

}  // namespace dexplan::cli
