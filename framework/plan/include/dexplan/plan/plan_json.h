#pragma once
/// @file
/// plan.json, the plan with everything in it: writing it and reading it back.

#include <cstddef>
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

/// no-plan.json, what a search that found no plan writes where the plan would go: the task, the closest object
/// pose reached, the RRT's paths to the goal, Level 2's searches, the refusals of both by cause (per finger from a
/// sample), and one line naming the most common cause (SearchDiagnosis).
nlohmann::json NoPlanToJson(const Plan& plan);
std::string NoPlanJsonText(const Plan& plan);

/// A plan from plan.json's value, every field checked (type, size, range: num_fingers in [0, 1024], unit
/// quaternions and normals, a robot contact per finger, modes that match their contacts, indices in range).
/// @throws InputError "<file>: <JSON path> <problem>; <what to do>", e.g. "plan.json: steps[3].object_pose must be
/// an array of 7 numbers ...".
Plan PlanFromJson(const nlohmann::json& json, const std::string& file);
/// Reads and checks a plan.json file as PlanFromJson, with the line and column of the problem:
/// "<file>:<line>:<column>: <JSON path> <problem>; <what to do>". A missing file, a folder, text that is not JSON
/// are InputErrors too, in the same form.
Plan ReadPlanFile(const std::string& file);

/// Parses JSON text. @throws InputError "<where>:<line>:<column>: not valid JSON: <problem>; <what_to_do>" in
/// dexplan's words (without the library's "[json.exception.parse_error.101] ..." prefix), the line counted from
/// `first_line` (for a line of a JSONL file), or "<where>:1:1: it is empty, not JSON; <what_to_do>".
nlohmann::json ParseJsonText(const std::string& text, const std::string& where, const std::string& what_to_do,
                             int first_line = 1);

}  // namespace dexplan
