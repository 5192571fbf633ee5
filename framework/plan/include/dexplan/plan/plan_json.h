#pragma once
/// @file
/// plan.json, the plan with everything in it: writing it and reading it back.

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

}  // namespace dexplan
