#include "dexplan/bench/runner.h"

#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fcntl.h>
#include <map>
#include <sstream>
#include <thread>

#include "dexplan/sdk/errors.h"
#include "dexplan/sdk/version.h"
#include "dexplan/plan/plan_io.h"
#include "dexplan/session/session.h"
#include "dexplan/session/task_plugins.h"
#if DEXPLAN_HAVE_VIEWER
#include "dexplan/viewer/view.h"
#endif

extern char** environ;

namespace dexplan::bench {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double SecondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double PeakMemoryMib(int who) {
  rusage usage{};
  if (getrusage(who, &usage) != 0) return 0.0;
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

std::string ResultFile(const std::string& out) { return (fs::path(out) / "result.json").string(); }
std::string ResultFile(const Problem& p) { return ResultFile(p.out); }

RunRecord RecordOf(const Problem& p) {
  RunRecord r;
  r.id = p.id;
  r.group = p.group;
  r.task = p.task;
  r.seed = p.seed;
  r.out = p.out;
  r.dexplan_version = DEXPLAN_FRAMEWORK_VERSION;
  r.sdk_version = DEXPLAN_SDK_VERSION_STRING;
  if (p.time_budget_s) r.time_budget_s = *p.time_budget_s;
  return r;
}

const char* const kOtherOut = "give the problem another 'out' in its manifest line";

void Store(const RunRecord& r) {
  CreateOutputFolder(r.out, kOtherOut);
  WriteFileAtomically(ResultFile(r.out), RunRecordLine(r) + "\n");
}

double TimeLimit(const Problem& p) {
  if (p.timeout_s > 0) return p.timeout_s;
  return DefaultTimeout(p.time_budget_s.value_or(60.0));
}

}  // namespace

RunRecord RunProblemInProcess(const Problem& problem) {
  const auto started = Clock::now();
  RunRecord r = RecordOf(problem);
  try {
    const TaskSpec task = LoadProblemTask(problem);
    r.time_budget_s = task.search.time_budget_s;
    const TaskPlugins plugins = CreateTaskPlugins(task);
    std::string described;
    for (const PluginRecord& p : PluginRecords(plugins)) {
      described += (described.empty() ? "" : ", ") + p.kind + " " + p.id + " " + p.version;
    }
    r.plugins = described;
    const PlanningSetup setup = PlanningSetup::Build(task, plugins);
    const Plan plan = setup.MakePlan(task);
    PlanningSetup::MoreFiles page;
#if DEXPLAN_HAVE_VIEWER
    page = [&setup](const Plan& p) { return std::vector<OutputFile>{PlanHtmlFile(p, setup.world())}; };
#endif
    r.total_time_s = plan.stats.total_time_s;
    if (!plan.found) {
      r.status = RunStatus::kNoPlan;
      r.exit_code = 1;
      r.message = "no plan within the budget: " + plan.stats.diagnosis.Cause();
      WriteNoPlanFile(plan, problem.out);
    } else if (const PlanningSetup::Written written = setup.VerifyAndWrite(plan, problem.out, page); !written.ok) {
      r.status = RunStatus::kPluginError;
      r.exit_code = 3;
      r.message = "the plan found fails verification (" + written.report.Summary(3) + "); kept as rejected-plan.json";
    } else {
      r.status = RunStatus::kFound;
      r.exit_code = 0;
      r.time_to_first_plan_s = plan.stats.time_to_first_plan_s;
      r.steps = static_cast<int>(plan.steps.size());
      r.relocations = plan.relocations;
      r.environment_contact_changes = plan.environment_contact_changes;
      r.reward = plan.level1_reward;
      if (plan.level3.ran) {
        auto metrics = [](const TrajectoryMetrics& m) {
          return TrajectoryRecord{m.execution_s, m.linear_acceleration, m.angular_acceleration, m.joint_acceleration,
                                  m.min_cone_margin};
        };
        Level3Record l3;
        l3.kept = plan.level3.kept;
        l3.seconds = plan.level3.seconds;
        l3.before = metrics(plan.level3.before);
        if (plan.level3.after) l3.after = metrics(*plan.level3.after);
        l3.message = plan.optimizer_message;
        r.level3 = l3;
      }
    }
  } catch (const Error& e) {
    r.exit_code = e.exit_code();
    r.status = r.exit_code == 2 ? RunStatus::kInvalidInput : RunStatus::kPluginError;
    r.message = std::string(ErrorKindName(e.kind())) + ": " + e.what();
  } catch (const std::exception& e) {
    r.exit_code = 3;
    r.status = RunStatus::kPluginError;
    r.message = std::string("internal error: ") + e.what();
  }
  r.wall_time_s = SecondsSince(started);
  r.peak_memory_mib = PeakMemoryMib(RUSAGE_SELF);
  Store(r);
  return r;
}

std::vector<std::size_t> ShardIndices(std::size_t count, const std::string& shard) {
  const auto slash = shard.find('/');
  std::size_t i = 0, n = 0;
  bool ok = slash != std::string::npos;
  if (ok) {
    try {
      std::size_t used = 0;
      i = std::stoul(shard.substr(0, slash), &used);
      ok = used == slash;
      const std::string rest = shard.substr(slash + 1);
      n = std::stoul(rest, &used);
      ok = ok && used == rest.size() && n > 0 && i < n;
    } catch (const std::exception&) {
      ok = false;
    }
  }
  if (!ok) {
    throw InputError("--shard " + shard + " is not a shard; give i/n with 0 <= i < n, e.g. --shard 0/4 for the first of 4");
  }
  std::vector<std::size_t> indices;
  for (std::size_t k = i; k < count; k += n) indices.push_back(k);
  return indices;
}

std::vector<RunRecord> RunProblemsIsolated(const std::string& manifest, const std::vector<Problem>& problems,
                                           const std::vector<std::size_t>& indices, const PoolOptions& options) {
  const std::string executable = options.executable.empty() ? fs::read_symlink("/proc/self/exe").string()
                                                            : options.executable;
  const int jobs = options.jobs > 0 ? options.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  std::vector<RunRecord> records(indices.size());
  // Every run's folder can be made before any worker starts: a bad one fails the whole run now, not half way.
  for (const std::size_t k : indices) CheckOutputFolder(problems[k].out, kOtherOut);

  struct Worker {
    std::size_t slot;  // into indices / records
    Clock::time_point started;
    double limit_s;
    bool killed = false;
  };
  std::map<pid_t, Worker> running;
  std::size_t next = 0;

  auto finish = [&](std::size_t slot, RunRecord record, bool skipped) {
    records[slot] = std::move(record);
    if (options.on_done) options.on_done(records[slot], skipped);
  };

  auto start = [&](std::size_t slot) {
    const Problem& p = problems[indices[slot]];
    CreateOutputFolder(p.out, kOtherOut);
    std::error_code ec;
    fs::remove(ResultFile(p), ec);
    const std::string log = (fs::path(p.out) / "log.txt").string();
    const std::string index = std::to_string(indices[slot]);
    std::vector<std::string> args = {executable, "batch", manifest, "--index", index, "--in-process"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    posix_spawn_file_actions_addclose(&actions, STDIN_FILENO);
    pid_t pid = 0;
    const int error = posix_spawn(&pid, executable.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (error != 0) {
      throw InputError("cannot start a worker process (" + executable + "): " + std::strerror(error));
    }
    running[pid] = Worker{slot, Clock::now(), TimeLimit(p)};
  };

  while (next < indices.size() || !running.empty()) {
    while (next < indices.size() && static_cast<int>(running.size()) < jobs) {
      const std::size_t slot = next++;
      const Problem& p = problems[indices[slot]];
      std::error_code ec;
      if (options.resume && fs::is_regular_file(ResultFile(p), ec)) {
        try {
          auto stored = ReadRunRecords(ResultFile(p));
          if (stored.size() == 1) {
            finish(slot, std::move(stored.front()), true);
            continue;
          }
        } catch (const InputError&) {
          // An unreadable result is run again.
        }
      }
      start(slot);
    }
    if (running.empty()) continue;

    int status = 0;
    rusage usage{};
    const pid_t pid = wait4(-1, &status, WNOHANG, &usage);
    if (pid > 0 && running.count(pid) != 0) {
      const Worker w = running[pid];
      running.erase(pid);
      const Problem& p = problems[indices[w.slot]];
      RunRecord r = RecordOf(p);
      bool have = false;
      if (WIFEXITED(status)) {
        try {
          auto stored = ReadRunRecords(ResultFile(p));
          if (stored.size() == 1) {
            r = std::move(stored.front());
            have = true;
          }
        } catch (const InputError&) {
        }
        if (!have) {
          r.status = RunStatus::kCrash;
          r.exit_code = WEXITSTATUS(status);
          r.message = "the worker exited with status " + std::to_string(r.exit_code) + " without a result (see " +
                      (fs::path(p.out) / "log.txt").string() + ")";
        }
      } else if (WIFSIGNALED(status)) {
        r.signal = WTERMSIG(status);
        r.exit_code = 128 + r.signal;
        if (w.killed) {
          r.status = RunStatus::kTimeout;
          r.message = "still running after " + std::to_string(static_cast<int>(w.limit_s)) + " s; killed";
        } else {
          r.status = RunStatus::kCrash;
          r.message = std::string("killed by signal ") + std::to_string(r.signal) + " (" + strsignal(r.signal) +
                      "); see " + (fs::path(p.out) / "log.txt").string();
        }
      }
      if (!have) {
        // The worker could not say: the kernel's count for it.
        r.peak_memory_mib = static_cast<double>(usage.ru_maxrss) / 1024.0;
        r.wall_time_s = SecondsSince(w.started);
        Store(r);
      }
      finish(w.slot, std::move(r), false);
      continue;
    }
    // Nothing ended: kill the workers past their limit, then wait a little.
    for (auto& [worker_pid, w] : running) {
      if (!w.killed && SecondsSince(w.started) > w.limit_s) {
        kill(worker_pid, SIGKILL);
        w.killed = true;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return records;
}

}  // namespace dexplan::bench
