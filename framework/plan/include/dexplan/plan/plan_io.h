#pragma once
/// @file
/// Writing and reading plans: plan.json (plan_json.h), output.csv and execution.csv (plan_csv.h), each written
/// whole or not at all (atomic_file.h), and all of them into one folder.

#include <string>

#include "dexplan/plan/atomic_file.h"
#include "dexplan/plan/plan.h"
#include "dexplan/plan/plan_csv.h"
#include "dexplan/plan/plan_json.h"

namespace dexplan {

/// Writes plan.json, output.csv and (robots with a joint export) execution.csv into `folder` (created if needed).
void WritePlanFiles(const Plan& plan, const std::string& folder);

}  // namespace dexplan
