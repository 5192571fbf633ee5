// dexplan._dexplan: the Python module's compiled part, binding the framework's public API (dexplan/config,
// dexplan/session, dexplan/plan, dexplan/plugin_host, dexplan/viewer). The package dexplan (dexplan/__init__.py)
// is what users import; it re-exports these with the exception classes of dexplan/_errors.py.
//
// Planning runs on a thread of its own with the GIL released; the calling thread waits for it, waking every 20 ms
// to let Python handle signals, so that Ctrl-C cancels the search's deadline and raises KeyboardInterrupt.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <functional>
#include <future>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <unistd.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "dexplan/config/task_file.h"
#include "dexplan/config/task_source.h"
#include "dexplan/plan/plan_io.h"
#include "dexplan/plan/plan_json.h"
#include "dexplan/plugin_host/plugin_host.h"
#include "dexplan/sdk/errors.h"
#include "dexplan/sdk/version.h"
#include "dexplan/search/options.h"
#include "dexplan/search/planner.h"
#include "dexplan/session/session.h"
#include "dexplan/session/task_plugins.h"
#if DEXPLAN_HAVE_VIEWER
#include "dexplan/viewer/view.h"
#endif

namespace py = pybind11;
namespace fs = std::filesystem;

namespace dexplan {
namespace {

// Where values given from Python are said to come from, in ConfigError: the overrides of load_task, and the dicts
// of Task.from_dict. Relative paths among them are relative to the folder of this name: the working directory
// (or Task.from_dict's base_dir).
constexpr const char* kOverrides = "<overrides>";
constexpr const char* kDict = "<dict>";

// ---- Python values and Config trees ----

py::object ToPython(const Config& c) {
  switch (c.type()) {
    case Config::Type::kNull: return py::none();
    case Config::Type::kBool: return py::bool_(c.AsBool());
    case Config::Type::kInt: return py::int_(c.AsInt());
    case Config::Type::kDouble: return py::float_(c.AsDouble());
    case Config::Type::kString: return py::str(c.AsString());
    case Config::Type::kList: {
      py::list list;
      for (const Config& item : c.AsList()) list.append(ToPython(item));
      return std::move(list);
    }
    case Config::Type::kMap: {
      py::dict dict;
      for (const auto& [key, value] : c.Entries()) dict[py::str(key)] = ToPython(value);
      return std::move(dict);
    }
  }
  return py::none();
}

// Sets `value` at `path` in the map `tree`: maps on the way are created, and a map given where the tree has a map
// is merged into it key by key (so that {"search": {"seed": 2}} and {"search.time_budget_s": 3} both hold).
void Insert(Config& tree, const std::vector<std::string>& path, std::size_t i, Config value, const SourceLocation& where) {
  const std::string& key = path[i];
  if (i + 1 < path.size()) {
    const Config* existing = tree.Find(key);
    Config child = existing != nullptr && existing->IsMap() ? *existing : Config::Map({}, where);
    Insert(child, path, i + 1, std::move(value), where);
    tree.Set(key, std::move(child), where);
    return;
  }
  const Config* existing = tree.Find(key);
  if (existing != nullptr && existing->IsMap() && value.IsMap()) {
    Config merged = *existing;
    for (const auto& [k, v] : value.Entries()) Insert(merged, {k}, 0, v, where);
    tree.Set(key, std::move(merged), where);
    return;
  }
  tree.Set(key, std::move(value), where);
}

std::vector<std::string> SplitDots(const std::string& key, const SourceLocation& where, const std::string& context) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (parts.back().empty()) {
      throw ConfigError(where, context + ": the key '" + key + "' has an empty part; dotted keys read a.b.c");
    }
    if (dot == std::string::npos) return parts;
    start = dot + 1;
  }
}

// A Python value as a Config tree: None, bool, int, float, str, lists and tuples, dicts with str keys (a key
// a.b.c is the nested {a: {b: {c: ...}}}), and NumPy arrays and scalars (through tolist()).
Config ToConfig(py::handle value, const SourceLocation& where, const std::string& context) {
  if (value.is_none()) {
    Config null;
    null.set_location(where);
    return null;
  }
  if (py::isinstance<py::bool_>(value)) return Config::Bool(value.cast<bool>(), where);
  if (py::isinstance<py::int_>(value)) {
    try {
      return Config::Int(value.cast<std::int64_t>(), where);
    } catch (const py::cast_error&) {
      throw ConfigError(where, context + ": the integer " + py::str(value).cast<std::string>() +
                                   " is out of range (a task's integers are 64-bit)");
    }
  }
  if (py::isinstance<py::float_>(value)) return Config::Double(value.cast<double>(), where);
  if (py::isinstance<py::str>(value)) return Config::String(value.cast<std::string>(), where);
  if (py::isinstance<py::dict>(value)) {
    Config map = Config::Map({}, where);
    for (const auto& [k, v] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k)) {
        throw ConfigError(where, context + ": the key " + py::repr(k).cast<std::string>() +
                                     " is not a string; a task's keys are strings");
      }
      const std::string key = k.cast<std::string>();
      const std::string inner = context.empty() ? key : context + "." + key;
      Insert(map, SplitDots(key, where, context.empty() ? "the task" : context), 0, ToConfig(v, where, inner), where);
    }
    return map;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    Config list = Config::List({}, where);
    std::size_t i = 0;
    for (const py::handle item : value) {
      list.Append(ToConfig(item, where, context + "[" + std::to_string(i++) + "]"));
    }
    return list;
  }
  if (py::hasattr(value, "tolist")) return ToConfig(value.attr("tolist")(), where, context);  // NumPy
  throw ConfigError(where, context + ": a value of type " +
                               py::str(value.get_type().attr("__name__")).cast<std::string>() +
                               " cannot be in a task; give numbers, strings, booleans, lists or dicts");
}

// ---- NumPy arrays ----

py::array_t<double> Array(std::vector<py::ssize_t> shape, double fill = 0.0) {
  py::array_t<double> a(shape);
  std::fill(a.mutable_data(), a.mutable_data() + a.size(), fill);
  return a;
}

py::array_t<double> PoseArray(const Pose& pose) {
  py::array_t<double> a(7);
  const Vector7 v = pose.ToVector();
  for (int i = 0; i < 7; ++i) a.mutable_at(i) = v[i];
  return a;
}

Pose PoseFromPython(py::handle value, const char* name) {
  const std::string usage = std::string(name) + " must be 7 numbers [x, y, z, qx, qy, qz, qw]";
  std::vector<double> v;
  try {
    v = py::cast<std::vector<double>>(value);
  } catch (const py::cast_error&) {
    throw py::value_error(usage);
  }
  if (v.size() != 7) throw py::value_error(usage + ", not " + std::to_string(v.size()));
  Vector7 p;
  for (int i = 0; i < 7; ++i) p[i] = v[static_cast<std::size_t>(i)];
  if (!p.allFinite() || p.tail<4>().norm() < 1e-9) {
    throw py::value_error(std::string(name) + " must be finite, with a quaternion (the last 4) that is not zero");
  }
  return Pose::FromVector(p);
}

// ---- running the planner with the GIL released, interruptible ----

// The threads plans run on, kept for the next plan: a new thread per plan cost about 0.5 ms of a 30 ms plan (its
// stack and allocator arena start cold), a kept one nothing. A plan takes an idle one, or starts one when all are
// busy (plans from several Python threads at once). They are never ended or freed (the process's end ends them,
// idle); a child process forked from this one starts its own.
class PlanThread {
 public:
  // An idle thread, this caller's until Release.
  static PlanThread& Acquire() {
    std::lock_guard<std::mutex> lock(PoolMutex());
    std::vector<PlanThread*>& idle = Idle();
    if (idle.empty()) return *new PlanThread();  // never freed: a detached thread serves it
    PlanThread* thread = idle.back();
    idle.pop_back();
    return *thread;
  }
  void Release() {
    std::lock_guard<std::mutex> lock(PoolMutex());
    if (pid_ == getpid()) Idle().push_back(this);
  }
  // Runs `job` on this thread (one job at a time); `job` must not throw.
  void Start(std::function<void()> job) {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = std::move(job);
    done_ = false;
    changed_.notify_all();
  }
  // Whether the job has returned, waiting for it up to `timeout`.
  bool WaitFor(std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, timeout, [this] { return done_; });
  }

 private:
  PlanThread() : pid_(getpid()) { std::thread([this] { Serve(); }).detach(); }
  void Serve() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      changed_.wait(lock, [this] { return static_cast<bool>(job_); });
      std::function<void()> job = std::move(job_);
      job_ = nullptr;
      lock.unlock();
      job();
      job = nullptr;  // destroyed before the caller is told, so that it holds nothing of the caller's
      lock.lock();
      done_ = true;
      changed_.notify_all();
    }
  }
  // The pool, per process: a fork's child has none of its parent's threads, so the idle list starts again there.
  static std::mutex& PoolMutex() {
    static auto* mutex = new std::mutex();
    return *mutex;
  }
  static std::vector<PlanThread*>& Idle() {
    static auto* idle = new std::vector<PlanThread*>();
    static pid_t owner = getpid();
    if (owner != getpid()) {
      idle = new std::vector<PlanThread*>();  // the parent's threads are not in this process (their list is left)
      owner = getpid();
    }
    return *idle;
  }

  const pid_t pid_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::function<void()> job_;
  bool done_ = true;
};

// Runs `work` on a plan thread while this thread, without the GIL, waits for it, every 20 ms letting Python run its
// signal handlers. When one raises (Ctrl-C: KeyboardInterrupt), `stop` is cancelled, the work is waited for, and
// the handler's exception is raised here. The work's own exception is rethrown here.
// The task stays in this frame, so that what `work` holds is destroyed here, with the GIL.
template <class Result, class Work>
Result RunInterruptibly(Work work, const Deadline& stop) {
  std::packaged_task<Result()> task(std::move(work));
  std::future<Result> result = task.get_future();
  std::optional<py::error_already_set> interrupt;
  {
    py::gil_scoped_release release;
    PlanThread& thread = PlanThread::Acquire();
    thread.Start([&task] { task(); });
    while (!thread.WaitFor(std::chrono::milliseconds(20))) {
      py::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) {
        interrupt.emplace();  // takes the exception the handler raised
        stop.Cancel();
        break;
      }
    }
    while (!thread.WaitFor(std::chrono::milliseconds(1000))) {
    }
    thread.Release();
  }
  if (interrupt) throw *interrupt;
  return result.get();
}

// ---- sessions: a task with its plugins and world, as a plan and its checks need them ----

struct Session {
  TaskSpec task;
  TaskPlugins plugins;
  std::optional<PlanningSetup> setup;
  std::vector<std::string> warnings;
  std::mutex mutex;  // a plugin instance is used by one thread at a time (docs/parallel.md)
};

std::shared_ptr<Session> MakeSession(const TaskSpec& task) {
  auto session = std::make_shared<Session>();
  session->task = task;
  session->plugins = CreateTaskPlugins(session->task);
  session->warnings = session->plugins.host->warnings();
  session->setup.emplace(PlanningSetup::Build(session->task, session->plugins));
  return session;
}

// Python warnings (RuntimeWarning), one per line: a warning filter may turn them into errors.
void Warn(const std::vector<std::string>& lines) {
  for (const std::string& line : lines) {
    if (PyErr_WarnEx(PyExc_RuntimeWarning, ("dexplan: " + line).c_str(), 2) < 0) throw py::error_already_set();
  }
}

// A plan, with the task and plugins it was made with (or, for one read from plan.json, those made on first need
// from its task file or the task given).
struct PyPlan {
  Plan plan;
  std::shared_ptr<Session> session;
  std::optional<TaskSpec> task;  // for a plan read from a file: the task to check it with
  std::string source;            // the plan.json it was read from

  Session& EnsureSession() {
    if (session) return *session;
    TaskSpec spec;
    if (task) {
      spec = *task;
    } else {
      const std::string& file = plan.task_file;
      if (file.empty() || file.find(kDict) != std::string::npos || !fs::exists(file)) {
        throw InputError((source.empty() ? std::string("the plan") : source) + " names no task file that exists (" +
                         (file.empty() ? std::string("none") : "'" + file + "'") +
                         "), and its task is needed here: give it, as dexplan.load_plan(path, task=...) or "
                         "dexplan.verify(plan, task=...)");
      }
      spec = LoadTaskSource(file);
    }
    spec.search.seed = plan.seed;  // the world is built from the run's seed (surface point subsampling)
    session = MakeSession(spec);
    return *session;
  }
};

py::dict Counts(const RejectionCounts& r) {
  py::dict d;
  d["checked"] = r.checked;
  d["unreachable"] = r.unreachable;
  d["in_collision"] = r.in_collision;
  d["mechanics"] = r.mechanics;
  d["relocation_not_held"] = r.relocation_not_held;
  d["relocation_no_path"] = r.relocation_no_path;
  d["unreachable_by_finger"] = r.unreachable_by_finger;
  d["collision_by_finger"] = r.collision_by_finger;
  d["collision_between_fingers"] = r.collision_between_fingers;
  return d;
}

py::dict Diagnosis(const SearchDiagnosis& d) {
  py::dict out;
  out["closest_distance"] = d.closest_distance;
  out["closest_pose"] = PoseArray(d.closest_pose);
  out["goal_threshold"] = d.goal_threshold;
  out["goal_paths"] = d.goal_paths;
  out["level2_searches"] = d.level2_searches;
  out["level2_best_held"] = d.level2_best_held;
  out["rrt"] = Counts(d.rrt);
  out["level2"] = Counts(d.level2);
  out["cause"] = d.Cause();
  return out;
}

py::dict Stats(const SearchStats& s) {
  py::dict d;
  d["time_to_first_plan_s"] = s.time_to_first_plan_s;
  d["total_time_s"] = s.total_time_s;
  d["level1_iterations"] = s.level1_iterations;
  d["level1_nodes"] = s.level1_nodes;
  d["rrt_nodes"] = s.rrt_nodes;
  d["level2_searches"] = s.level2_searches;
  d["mechanics_checks"] = s.mechanics_checks;
  d["stopped_by_budget"] = s.stopped_by_budget;
  d["threads"] = s.threads;
  d["worker"] = s.worker;
  d["restarts"] = s.restarts;
  return d;
}

std::size_t Fingers(const Plan& p) {
  std::size_t n = static_cast<std::size_t>(std::max(p.num_fingers, 0));
  for (const PlanStep& s : p.steps) n = std::max(n, s.robot_contacts.fingers.size());
  return n;
}

// Per step and finger, three numbers from each contact (NaN where a finger touches nothing).
template <class Get>
py::array_t<double> PerFinger(const Plan& p, Get get) {
  const std::size_t n = p.steps.size(), f = Fingers(p);
  py::array_t<double> a = Array({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(f), 3},
                                std::numeric_limits<double>::quiet_NaN());
  auto m = a.mutable_unchecked<3>();
  for (std::size_t i = 0; i < n; ++i) {
    const PlanStep& step = p.steps[i];
    for (std::size_t k = 0; k < step.robot_contacts.fingers.size(); ++k) {
      const auto& c = step.robot_contacts.fingers[k];
      if (!c) continue;
      const Vector3 v = get(step, *c, k);
      for (int j = 0; j < 3; ++j) m(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(k), j) = v[j];
    }
  }
  return a;
}

py::array_t<double> Rows(const std::vector<Vector3>& v) {
  py::array_t<double> a = Array({static_cast<py::ssize_t>(v.size()), 3});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < v.size(); ++i) {
    for (int j = 0; j < 3; ++j) m(static_cast<py::ssize_t>(i), j) = v[i][j];
  }
  return a;
}

// The page plan.save writes as plan.html.
std::string HtmlPage(PyPlan& p) {
#if DEXPLAN_HAVE_VIEWER
  Session& s = p.EnsureSession();
  std::lock_guard<std::mutex> lock(s.mutex);
  return PlanHtmlFile(p.plan, s.setup->world()).text;
#else
  (void)p;
  throw InputError("this dexplan was built without the viewer (DEXPLAN_BUILD_VIEWER=OFF): no plan page");
#endif
}

// The page in an iframe, as a notebook shows it (_repr_html_).
std::string PageInFrame(PyPlan& p) {
#if DEXPLAN_HAVE_VIEWER
  return "<iframe style=\"width: 100%; height: 640px; border: 0\" srcdoc=\"" + EscapeHtml(HtmlPage(p)) +
         "\"></iframe>";
#else
  return HtmlPage(p);  // raises: this dexplan has no viewer
#endif
}

// ---- the module's functions ----

TaskSpec LoadTask(const std::string& path, py::handle overrides) {
  Config set;
  if (!overrides.is_none()) set = ToConfig(overrides, SourceLocation{kOverrides, 0, 0}, "");
  if (!set.IsNull() && !set.IsMap()) throw py::type_error("overrides must be a dict");
  if (set.IsMap() && set.size() == 0) set = Config();
  return LoadTaskSource(path, set);
}

TaskSpec TaskFromDict(py::handle dict, py::handle base_dir) {
  if (!py::isinstance<py::dict>(dict)) throw py::type_error("Task.from_dict takes a dict, in a task file's layout");
  const std::string file =
      base_dir.is_none() ? std::string(kDict)
                         : (fs::absolute(fs::path(py::str(base_dir).cast<std::string>())) / kDict).string();
  const Config root = ToConfig(dict, SourceLocation{file, 0, 0}, "");
  return ReadTaskSpec(root, file);
}

PyPlan MakePlanFromPython(const TaskSpec& task_in, std::optional<std::uint64_t> seed, std::optional<double> budget,
                          std::optional<int> threads, std::optional<bool> anytime, py::object progress) {
  TaskSpec task = task_in;
  if (seed) task.search.seed = *seed;
  if (budget) {
    if (!(*budget > 0.0) || !std::isfinite(*budget)) throw py::value_error("time_budget must be a number of seconds above 0");
    task.search.time_budget_s = *budget;
  }
  if (threads) {
    if (*threads < 1 || *threads > 256) throw py::value_error("threads must be from 1 to 256 (None: the task's, else one per core)");
    task.search.threads = *threads;
  }
  if (anytime) task.search.anytime = *anytime;
  ResolveThreads(task.search.threads);  // a bad DEXPLAN_THREADS fails now, in this thread

  const Deadline stop = Deadline::Never();
  // The progress callback runs on the planning thread; it takes the GIL for the call, and an exception it raises
  // stops the search and is raised from plan().
  auto failure = std::make_shared<std::optional<py::error_already_set>>();
  ProgressCallback callback;
  std::shared_ptr<py::object> callable;
  if (!progress.is_none()) {
    callable = std::make_shared<py::object>(progress);
    auto next = std::make_shared<double>(0.0);
    callback = [callable, next, failure, stop](const SearchProgress& p) {
      if (p.elapsed_s < *next || failure->has_value()) return;
      *next = std::floor(p.elapsed_s / 0.5) * 0.5 + 0.5;
      py::gil_scoped_acquire acquire;
      try {
        py::dict d;
        d["elapsed_s"] = p.elapsed_s;
        d["level1_iterations"] = p.level1_iterations;
        d["rrt_nodes"] = p.rrt_nodes;
        d["plans_evaluated"] = p.plans_evaluated;
        d["best_reward"] = p.best_reward;
        d["goal_paths"] = p.diagnosis.goal_paths;
        d["closest_distance"] = p.diagnosis.closest_distance;
        (*callable)(d);
      } catch (py::error_already_set& e) {
        failure->emplace(std::move(e));
        stop.Cancel();
      }
    };
  }
  auto work = [task, callback, stop]() {
    PyPlan out;
    out.session = MakeSession(task);
    Session& s = *out.session;
    std::lock_guard<std::mutex> lock(s.mutex);
    out.plan = s.setup->MakePlan(s.task, callback, &stop);
    if (out.plan.found) {
      // Every plan is checked, as `dexplan plan` checks it before writing it.
      const VerifyReport report = s.setup->Verify(out.plan);
      if (!report.ok) {
        throw ContractError("the plan found fails its verification (" + report.Summary(5) +
                            "): a planner bug; please report it with the task and seed " +
                            std::to_string(s.task.search.seed));
      }
    }
    return out;
  };
  PyPlan result = RunInterruptibly<PyPlan>(work, stop);
  if (failure->has_value()) throw **failure;
  Warn(result.session->warnings);
  return result;
}

py::object VerifyFromPython(PyPlan& p, py::object task) {
  std::shared_ptr<Session> session;
  Plan checked = p.plan;
  if (task.is_none()) {
    p.EnsureSession();
    session = p.session;
  } else {
    TaskSpec spec = py::isinstance<TaskSpec>(task) ? task.cast<TaskSpec>()
                                                   : LoadTaskSource(py::str(task).cast<std::string>());
    spec.search.seed = p.plan.seed;
    session = MakeSession(spec);
    bool differs = false;
    checked = PlanForTask(p.plan, spec, &differs);
    if (differs) Warn({"the plan was made for another start, goal or goal threshold; checking it against the task's"});
  }
  Warn(PluginMismatches(p.plan, session->plugins));
  VerifyReport report;
  if (!p.plan.found) {
    report.issues.push_back({-1, "the plan holds no steps: its search found none"});
  } else {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(session->mutex);
    report = session->setup->Verify(checked);
  }
  return py::cast(report);
}

py::list Plugins(py::object plugin_paths) {
  std::vector<PluginSearchPath> first;
  if (!plugin_paths.is_none()) {
    if (py::isinstance<py::str>(plugin_paths)) plugin_paths = py::make_tuple(plugin_paths);
    for (const py::handle p : plugin_paths) {
      first.push_back({fs::absolute(fs::path(py::str(p).cast<std::string>())).string(), "plugin_paths"});
    }
  }
  PluginHost host(std::move(first));
  const auto libraries = host.LoadAll();
  py::list out;
  std::vector<std::string> problems = host.warnings();
  for (const auto& status : libraries) {
    if (!status.library) {
      problems.push_back(status.error);
      continue;
    }
    for (const auto& info : status.library->plugins()) {
      py::dict d;
      d["kind"] = info.kind;
      d["id"] = info.id;
      d["version"] = info.version;
      d["library"] = info.library_path;
      py::list parameters;
      try {
        const PluginPtr<Plugin> plugin = status.library->Create(info.id);
        for (const Parameter& param : plugin->Schema().parameters()) {
          py::dict q;
          q["name"] = param.name;
          q["type"] = ParameterTypeName(param.type);
          q["default"] = ToPython(param.default_value);
          q["required"] = param.IsRequired();
          q["unit"] = param.unit;
          q["minimum"] = param.minimum;
          q["maximum"] = param.maximum;
          q["doc"] = param.doc;
          q["description"] = param.Describe();
          parameters.append(q);
        }
      } catch (const Error& e) {
        problems.push_back(e.what());
      }
      d["parameters"] = parameters;
      out.append(d);
    }
  }
  Warn(problems);
  return out;
}

// The C++ API's cost of `count` plans of `task` (plugins, world, search, verification), in seconds, for the
// Python overhead benchmark (framework/python/bench/overhead.py).
double PlanManyInCpp(const TaskSpec& task, int count) {
  py::gil_scoped_release release;
  const auto started = std::chrono::steady_clock::now();
  for (int i = 0; i < count; ++i) {
    const TaskPlugins plugins = CreateTaskPlugins(task);
    const PlanningSetup setup = PlanningSetup::Build(task, plugins);
    const Plan plan = setup.MakePlan(task);
    if (plan.found && !setup.Verify(plan).ok) throw ContractError("a plan failed its verification");
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
}

// ---- errors: dexplan's C++ errors as the Python classes of dexplan/_errors.py ----

void RaisePython(const char* name, const std::string& message, const char* kind, py::dict extra = py::dict()) {
  const py::object cls = py::module_::import("dexplan._errors").attr(name);
  extra["kind"] = kind;
  const py::object error = cls(message, **extra);
  PyErr_SetObject(cls.ptr(), error.ptr());
}

void TranslateErrors(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const ConfigError& e) {
    py::dict extra;
    extra["file"] = e.location().file;
    extra["line"] = e.location().line;
    extra["column"] = e.location().column;
    extra["problem"] = e.problem();
    RaisePython("ConfigError", e.what(), ErrorKindName(e.kind()), extra);
  } catch (const InputError& e) {
    RaisePython("InputError", e.what(), ErrorKindName(e.kind()));
  } catch (const PluginError& e) {
    RaisePython("PluginError", e.what(), ErrorKindName(e.kind()));
  } catch (const Error& e) {
    RaisePython("PlanningError", e.what(), ErrorKindName(e.kind()));
  }
}

}  // namespace
}  // namespace dexplan

PYBIND11_MODULE(_dexplan, module) {
  using namespace dexplan;
  module.doc() = "dexplan's compiled core; use the package dexplan.";
  module.attr("__version__") = DEXPLAN_VERSION;
  module.attr("sdk_version") = DEXPLAN_SDK_VERSION_STRING;
#if DEXPLAN_HAVE_VIEWER
  module.attr("has_viewer") = true;
#else
  module.attr("has_viewer") = false;
#endif
  py::register_exception_translator(&TranslateErrors);

  py::class_<TaskSpec>(module, "Task", R"doc(A planning problem: a task file's object, environment, robot, mechanics, task design, start, goal and
search settings, loaded and checked.

Make one with dexplan.load_task(path, **overrides) or Task.from_dict(dict). The start, goal, seed, time budget
and threads can be changed afterwards; anything else is set by overrides when loading.)doc")
      .def_static("from_dict", &TaskFromDict, py::arg("task"), py::arg("base_dir") = py::none(),
                  R"doc(A task from a dict in a task file's layout (docs/task-files.md), checked as strictly as a file:
an unknown key, a wrong type or an out-of-range value raises dexplan.ConfigError. Keys may be dotted
("search.seed"). Relative paths in it (meshes, plugin_paths) are relative to base_dir, else to the
working directory.)doc")
      .def_property_readonly("file", [](const TaskSpec& t) { return t.file; },
                             "The task file (absolute), or <dict> for a task made from a dict.")
      .def_property(
          "seed", [](const TaskSpec& t) { return t.search.seed; },
          [](TaskSpec& t, std::uint64_t s) { t.search.seed = s; }, "The search's seed (search.seed).")
      .def_property(
          "time_budget", [](const TaskSpec& t) { return t.search.time_budget_s; },
          [](TaskSpec& t, double s) {
            if (!(s > 0.0) || !std::isfinite(s)) throw py::value_error("time_budget must be a number of seconds above 0");
            t.search.time_budget_s = s;
          },
          "The search's time budget in seconds (search.time_budget_s).")
      .def_property(
          "threads", [](const TaskSpec& t) { return t.search.threads; },
          [](TaskSpec& t, int n) {
            if (n < 0 || n > 256) throw py::value_error("threads must be from 1 to 256, or 0 for one per core");
            t.search.threads = n;
          },
          "The parallel search's workers (search.threads; 0: one per core).")
      .def_property(
          "start", [](const TaskSpec& t) { return PoseArray(t.start); },
          [](TaskSpec& t, py::handle v) { t.start = PoseFromPython(v, "start"); },
          "The object's start pose, [x, y, z, qx, qy, qz, qw].")
      .def_property(
          "goal", [](const TaskSpec& t) { return PoseArray(t.goal); },
          [](TaskSpec& t, py::handle v) { t.goal = PoseFromPython(v, "goal"); },
          "The object's goal pose, [x, y, z, qx, qy, qz, qw].")
      .def_property_readonly("goal_threshold", [](const TaskSpec& t) { return t.search.rrt.goal_threshold; },
                             "How close to the goal a plan must end (search.rrt.goal_threshold, pose metric).")
      .def_property_readonly("robot", [](const TaskSpec& t) { return t.robot.id; }, "The robot plugin's id.")
      .def_property_readonly("mechanics", [](const TaskSpec& t) { return t.mechanics.id; },
                             "The mechanics plugin's id.")
      .def_property_readonly("task_design", [](const TaskSpec& t) { return t.task.id; },
                             "The task plugin's id (task: in the file).")
      .def_property_readonly("optimizer", [](const TaskSpec& t) -> py::object {
            return t.optimizer ? py::object(py::str(t.optimizer->id)) : py::object(py::none());
          }, "The Level-3 optimiser plugin's id, or None.")
      .def_property_readonly("plugin_paths", [](const TaskSpec& t) { return t.plugin_paths; },
                             "Where the task's plugins are looked for first (absolute).")
      .def_property_readonly("search", [](const TaskSpec& t) { return ToPython(SearchOptionsToConfig(t.search)); },
                             "The search: section, every option with its value, as a dict.")
      .def("copy", [](const TaskSpec& t) { return TaskSpec(t); }, "A copy of the task.")
      .def("__repr__", [](const TaskSpec& t) {
        return "<dexplan.Task " + t.file + ": robot " + t.robot.id + ", mechanics " + t.mechanics.id + ", task " +
               t.task.id + ", seed " + std::to_string(t.search.seed) + ", budget " + NumberText(t.search.time_budget_s) +
               " s>";
      });

  py::class_<VerifyReport>(module, "VerifyReport", "What dexplan.verify found: ok, and the problems with their step numbers.")
      .def_readonly("ok", &VerifyReport::ok, "True when every check passed.")
      .def_readonly("steps_checked", &VerifyReport::steps_checked)
      .def_property_readonly("problems", [](const VerifyReport& r) {
            py::list out;
            for (const VerifyIssue& i : r.issues) out.append(py::make_tuple(i.step, i.problem));
            return out;
          }, "The problems found, as (step, text) pairs; step -1 for the plan as a whole.")
      .def("summary", [](const VerifyReport& r, std::size_t n) { return r.Summary(n); }, py::arg("max_problems") = 10,
           "\"ok: N steps\", or the first problems, one per line.")
      .def("__bool__", [](const VerifyReport& r) { return r.ok; })
      .def("__repr__", [](const VerifyReport& r) { return "<dexplan.VerifyReport " + r.Summary(3) + ">"; });

  py::class_<PyPlan>(module, "Plan", R"doc(A manipulation plan: the object's poses step by step, where the fingers touch it, the forces, the
robot's joints and how the search found it. Arrays are NumPy copies, one row per step.)doc")
      .def_property_readonly("found", [](const PyPlan& p) { return p.plan.found; }, "Whether the search found a plan.")
      .def_property_readonly("steps", [](const PyPlan& p) { return p.plan.steps.size(); }, "The number of steps.")
      .def("__len__", [](const PyPlan& p) { return p.plan.steps.size(); })
      .def_property_readonly("num_fingers", [](const PyPlan& p) { return Fingers(p.plan); })
      .def_property_readonly("seed", [](const PyPlan& p) { return p.plan.seed; })
      .def_property_readonly("time_budget", [](const PyPlan& p) { return p.plan.time_budget_s; })
      .def_property_readonly("task_file", [](const PyPlan& p) { return p.plan.task_file; })
      .def_property_readonly("start", [](const PyPlan& p) { return PoseArray(p.plan.start); })
      .def_property_readonly("goal", [](const PyPlan& p) { return PoseArray(p.plan.goal); })
      .def_property_readonly("goal_threshold", [](const PyPlan& p) { return p.plan.goal_threshold; })
      .def_property_readonly("relocations", [](const PyPlan& p) { return p.plan.relocations; },
                             "Relocation steps that lift or move a finger holding the object (regrasps).")
      .def_property_readonly("environment_contact_changes",
                             [](const PyPlan& p) { return p.plan.environment_contact_changes; })
      .def_property_readonly("level1_reward", [](const PyPlan& p) { return p.plan.level1_reward; })
      .def_property_readonly("level2_reward", [](const PyPlan& p) { return p.plan.level2_reward; })
      .def_property_readonly("object_poses", [](const PyPlan& p) {
            py::array_t<double> a = Array({static_cast<py::ssize_t>(p.plan.steps.size()), 7});
            auto m = a.mutable_unchecked<2>();
            for (std::size_t i = 0; i < p.plan.steps.size(); ++i) {
              const Vector7 v = p.plan.steps[i].object_pose.ToVector();
              for (int j = 0; j < 7; ++j) m(static_cast<py::ssize_t>(i), j) = v[j];
            }
            return a;
          }, "The object's pose at each step, N x 7: [x, y, z, qx, qy, qz, qw].")
      .def_property_readonly("relocation", [](const PyPlan& p) {
            py::array_t<bool> a(static_cast<py::ssize_t>(p.plan.steps.size()));
            for (std::size_t i = 0; i < p.plan.steps.size(); ++i) a.mutable_at(static_cast<py::ssize_t>(i)) = p.plan.steps[i].relocation;
            return a;
          }, "N booleans: the steps at which fingers relocate (the object holds still).")
      .def_property_readonly("in_contact", [](const PyPlan& p) {
            const std::size_t n = p.plan.steps.size(), f = Fingers(p.plan);
            py::array_t<bool> a({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(f)});
            auto m = a.mutable_unchecked<2>();
            for (std::size_t i = 0; i < n; ++i) {
              const auto& fingers = p.plan.steps[i].robot_contacts.fingers;
              for (std::size_t k = 0; k < f; ++k) m(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(k)) = k < fingers.size() && fingers[k].has_value();
            }
            return a;
          }, "N x fingers booleans: which fingers touch the object at each step.")
      .def_property_readonly("finger_contacts", [](const PyPlan& p) {
            return PerFinger(p.plan, [](const PlanStep&, const ContactPoint& c, std::size_t) { return c.position; });
          }, "N x fingers x 3: where each finger touches the object, in the object's frame (NaN: no contact).")
      .def_property_readonly("finger_normals", [](const PyPlan& p) {
            return PerFinger(p.plan, [](const PlanStep&, const ContactPoint& c, std::size_t) { return c.normal; });
          }, "N x fingers x 3: the contact normals (into the object, object frame; NaN: no contact).")
      .def_property_readonly("finger_positions", [](const PyPlan& p) {
            return PerFinger(p.plan, [](const PlanStep& s, const ContactPoint& c, std::size_t) {
              return s.object_pose.TransformPoint(c.position);
            });
          }, "N x fingers x 3: the contact points in the world frame (NaN: no contact).")
      .def_property_readonly("robot_forces", [](const PyPlan& p) {
            return PerFinger(p.plan, [](const PlanStep& s, const ContactPoint&, std::size_t k) -> Vector3 {
              // robot_forces holds one force per active finger, in finger order.
              std::size_t active = 0;
              for (std::size_t j = 0; j < k; ++j) active += s.robot_contacts.fingers[j].has_value() ? 1 : 0;
              return active < s.robot_forces.size() ? s.robot_forces[active]
                                                    : Vector3::Constant(std::numeric_limits<double>::quiet_NaN());
            });
          }, "N x fingers x 3: each finger's contact force on the object, object frame (NaN: none recorded).")
      .def_property_readonly("environment_contacts", [](const PyPlan& p) {
            py::list out;
            for (const PlanStep& s : p.plan.steps) {
              std::vector<Vector3> points;
              for (const ContactPoint& c : s.environment_contacts) points.push_back(c.position);
              out.append(Rows(points));
            }
            return out;
          }, "Per step, a K x 3 array of the environment contact points (object frame).")
      .def_property_readonly("environment_forces", [](const PyPlan& p) {
            py::list out;
            for (const PlanStep& s : p.plan.steps) out.append(Rows(s.environment_forces));
            return out;
          }, "Per step, a K x 3 array of the environment's contact forces (object frame; empty when none recorded).")
      .def_property_readonly("placements", [](const PyPlan& p) {
            const std::size_t n = p.plan.placements.size(), f = Fingers(p.plan);
            py::array_t<int> a({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(f)});
            auto m = a.mutable_unchecked<2>();
            for (std::size_t i = 0; i < n; ++i) {
              for (std::size_t k = 0; k < f; ++k) {
                m(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(k)) =
                    k < p.plan.placements[i].size() ? p.plan.placements[i][k] : -1;
              }
            }
            return a;
          }, "N x fingers: the object surface point each finger touches (-1: none).")
      .def_property_readonly("joint_names", [](const PyPlan& p) { return p.plan.joints.joint_names; })
      .def_property_readonly("joints", [](const PyPlan& p) {
            const auto& rows = p.plan.joints.positions;
            const std::size_t j = p.plan.joints.joint_names.size();
            py::array_t<double> a = Array({static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(j)});
            auto m = a.mutable_unchecked<2>();
            for (std::size_t i = 0; i < rows.size(); ++i) {
              for (std::size_t k = 0; k < j && k < static_cast<std::size_t>(rows[i].size()); ++k) {
                m(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(k)) = rows[i][static_cast<Eigen::Index>(k)];
              }
            }
            return a;
          }, "N x joints: the robot's joint values per step (N x 0 for a robot without joints).")
      .def_property_readonly("times", [](const PyPlan& p) -> py::object {
            if (p.plan.step_times.empty()) return py::none();
            return py::array_t<double>(static_cast<py::ssize_t>(p.plan.step_times.size()), p.plan.step_times.data());
          }, "Seconds from the start per step, where a Level-3 optimiser timed the plan; else None.")
      .def_property_readonly("stats", [](const PyPlan& p) { return Stats(p.plan.stats); },
                             "How the search went: its counts and timings, as a dict.")
      .def_property_readonly("diagnosis", [](const PyPlan& p) -> py::object {
            if (p.plan.found) return py::none();
            return Diagnosis(p.plan.stats.diagnosis);
          }, "For a search that found no plan: why (closest pose, refusals by cause, the cause), as a dict; else None.")
      .def_property_readonly("optimizer_message", [](const PyPlan& p) { return p.plan.optimizer_message; })
      .def("to_json", [](const PyPlan& p, bool timings) { return PlanJsonText(p.plan, timings); },
           py::arg("timings") = true,
           "The plan as the text of plan.json; without timings, the same for the same seed and task, byte for byte.")
      .def("save", [](PyPlan& p, py::handle path) {
            const std::string folder = py::module_::import("os").attr("fspath")(path).cast<std::string>();
            std::vector<std::string> files;
            if (!p.plan.found) {
              files.push_back(WriteNoPlanFile(p.plan, folder));
              return files;
            }
            Session& s = p.EnsureSession();
            py::gil_scoped_release release;
            std::lock_guard<std::mutex> lock(s.mutex);
            PlanningSetup::MoreFiles page;
#if DEXPLAN_HAVE_VIEWER
            page = [&s](const Plan& plan) { return std::vector<OutputFile>{PlanHtmlFile(plan, s.setup->world())}; };
#endif
            const PlanningSetup::Written written = s.setup->VerifyAndWrite(p.plan, folder, page);
            if (!written.ok) {
              throw ContractError("the plan fails its verification (" + written.report.Summary(5) +
                                  "); it was kept as " + written.rejected_file + ", and no plan was written");
            }
            for (const char* name : {"plan.json", "output.csv", "execution.csv", "plan.html"}) {
              const fs::path f = fs::path(folder) / name;
              if (fs::exists(f)) files.push_back(f.string());
            }
            return files;
          }, py::arg("folder"),
          R"doc(Writes the plan into `folder` (created if needed) as `dexplan plan` does: plan.json, output.csv,
execution.csv (robots with joints) and plan.html, all of them or none, after checking the plan. A plan
with no steps writes no-plan.json, the search's diagnosis. Returns the paths written.)doc")
      .def("html", &HtmlPage, "The plan viewer's page (plan.html) as a string: self-contained, no network needed.")
      .def("_repr_html_", [](PyPlan& p) -> py::object {
            if (!p.plan.found) return py::none();
            return py::str(PageInFrame(p));
          })
      .def("__repr__", [](const PyPlan& p) {
        if (!p.plan.found) {
          return "<dexplan.Plan not found: " + p.plan.stats.diagnosis.Cause() + ">";
        }
        return "<dexplan.Plan " + std::to_string(p.plan.steps.size()) + " steps, " + std::to_string(p.plan.relocations) +
               " relocations, first plan after " + NumberText(p.plan.stats.time_to_first_plan_s) + " s>";
      });

  module.def("_load_task", &LoadTask, py::arg("path"), py::arg("overrides") = py::none());
  module.def("_plan", &MakePlanFromPython, py::arg("task"), py::arg("seed") = py::none(),
        py::arg("time_budget") = py::none(), py::arg("threads") = py::none(), py::arg("anytime") = py::none(),
        py::arg("progress") = py::none());
  module.def("_verify", &VerifyFromPython, py::arg("plan"), py::arg("task") = py::none());
  module.def("_load_plan", [](const std::string& path, py::object task) {
        PyPlan p;
        const fs::path file = fs::is_directory(path) ? fs::path(path) / "plan.json" : fs::path(path);
        p.source = file.string();
        p.plan = ReadPlanFile(p.source);
        if (!task.is_none()) {
          p.task = py::isinstance<TaskSpec>(task) ? task.cast<TaskSpec>() : LoadTaskSource(py::str(task).cast<std::string>());
        }
        return p;
      }, py::arg("path"), py::arg("task") = py::none());
  module.def("_plugins", &Plugins, py::arg("plugin_paths") = py::none());
  module.def("_plan_many_in_cpp", &PlanManyInCpp, py::arg("task"), py::arg("count"));
}
