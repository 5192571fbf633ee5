#pragma once
/// @file
/// Writing and reading plans: plan.json (everything), output.csv (the original planner's object-centric layout,
/// algorithm.md 10.1), written whole or not at all.

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "dexplan/plan/plan.h"

namespace dexplan {

/// A Config tree as JSON (maps keep their key order).
nlohmann::json ConfigToJson(const Config& config);

/// plan.json as a JSON value. With `include_timings` false, the fields that differ between runs of the same seed
/// (timings) are left out, so that the same seed gives the same bytes.
nlohmann::json PlanToJson(const Plan& plan, bool include_timings = true);

/// PlanToJson as the text plan.json holds.
std::string PlanJsonText(const Plan& plan, bool include_timings = true);

/// Reads plan.json. @throws InputError naming the file and the field when it is not a dexplan plan.
Plan PlanFromJson(const nlohmann::json& json, const std::string& file);
Plan ReadPlanFile(const std::string& file);

/// output.csv: per row, for each finger its contact position and normal in the object frame (nan nan nan 0 0 0
/// when not in contact), then the object pose [x y z qx qy qz qw]; a relocation adds 5 rows at the pose (none at
/// the very start). Values below 1e-6 in magnitude are written as 0.
std::string OutputCsv(const Plan& plan);

/// Writes `text` to `path` through a temporary file in the same folder and a rename, so that the file is either
/// complete or absent. @throws InputError when the folder cannot be written.
void WriteFileAtomically(const std::string& path, const std::string& text);

/// execution.csv (robots with a joint export): a header `step,travelling,<joint names>`, then one row per row of
/// the execution trajectory: the plan step, 1 for a relocation waypoint (0 for a step on the contacts), the joints.
std::string ExecutionCsv(const Plan& plan);

/// Writes plan.json, output.csv and (robots with a joint export) execution.csv into `folder` (created if needed).
void WritePlanFiles(const Plan& plan, const std::string& folder);

}  // namespace dexplan
