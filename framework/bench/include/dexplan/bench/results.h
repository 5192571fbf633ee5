#pragma once
/// @file
/// The record of one benchmark or batch run (one task, one seed), as one JSON line of a results JSONL file, and
/// reading such files back (a JSONL file, or a folder holding result.json files).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace dexplan::bench {

/// How a run ended.
enum class RunStatus {
  kFound,         ///< a plan was found, verified and written (exit 0)
  kNoPlan,        ///< no plan within the budget (exit 1)
  kInvalidInput,  ///< the task or its overrides are invalid (exit 2)
  kPluginError,   ///< a plugin failed to load or misbehaved, or the plan failed verification (exit 3)
  kCrash,         ///< the run's process died of a signal
  kTimeout,       ///< the run's process was still going at its time limit and was killed
};
const char* RunStatusName(RunStatus status);  ///< "found", "no_plan", "invalid_input", "plugin_error", "crash", "timeout"
/// @throws InputError for an unknown name.
RunStatus RunStatusFromName(const std::string& name);

/// A timed plan's metrics (dexplan::TrajectoryMetrics) as a run record holds them.
struct TrajectoryRecord {
  double execution_s = 0.0;
  double linear_acceleration = 0.0;
  double angular_acceleration = 0.0;
  std::optional<double> joint_acceleration;
  std::optional<double> min_cone_margin_rad;
};

/// What Level 3 did in a found run (dexplan::Level3Report).
struct Level3Record {
  bool kept = false;       ///< the optimizer's result verified and is the plan
  double seconds = 0.0;    ///< the optimizer's own time
  TrajectoryRecord before;  ///< the search's plan at the template's fixed-speed timing
  std::optional<TrajectoryRecord> after;
  std::string message;     ///< the optimizer's line in plan.json
};

struct RunRecord {
  /// Unique within a suite or manifest: "<group>/<seed>" by default.
  std::string id;
  /// What reports group runs by: the suite entry's name (the task file's stem by default).
  std::string group;
  /// The task file or original task folder, as an absolute path.
  std::string task;
  std::uint64_t seed = 0;
  RunStatus status = RunStatus::kNoPlan;
  int exit_code = 0;
  /// The signal that ended the process (kCrash, kTimeout), else 0.
  int signal = 0;
  /// Seconds from the start of the search to the first plan (found runs only).
  std::optional<double> time_to_first_plan_s;
  /// Seconds the search ran (0 when it did not run).
  double total_time_s = 0.0;
  /// Seconds the run's process took, start to exit (includes loading plugins and writing files).
  double wall_time_s = 0.0;
  /// The search's time budget for this run (seconds).
  double time_budget_s = 0.0;
  int steps = 0;
  int relocations = 0;
  int environment_contact_changes = 0;
  /// The plan's Level-1 reward (0 without a plan).
  double reward = 0.0;
  /// Peak resident memory of the run's process, MiB.
  double peak_memory_mib = 0.0;
  std::string dexplan_version;
  std::string sdk_version;
  /// "robot free_spheres 1.0.0, mechanics quasistatic 0.1.0, ..." (empty when the plugins did not load).
  std::string plugins;
  /// The folder the run wrote its plan files and result.json to.
  std::string out;
  /// For failed runs: the error message, or what killed the process.
  std::string message;
  /// Found runs of a task with an optimizer.
  std::optional<Level3Record> level3;
};

nlohmann::json RunRecordToJson(const RunRecord& record);
/// The record as one line of JSON (no newline).
std::string RunRecordLine(const RunRecord& record);
/// @param where the file (and line) it came from, for messages
/// @throws InputError naming `where` and the field when a required field is missing or has the wrong type.
RunRecord RunRecordFromJson(const nlohmann::json& json, const std::string& where);

/// Reads run records from a results JSONL file (blank lines skipped), or from a folder: every result.json below
/// it, in sorted path order. @throws InputError for unreadable files or malformed lines (file:line).
std::vector<RunRecord> ReadRunRecords(const std::string& path);

}  // namespace dexplan::bench
