#pragma once
/// @file
/// Writing and reading plans: plan.json (plan_json.h), output.csv and execution.csv (plan_csv.h), each written
/// whole or not at all (atomic_file.h), and all of them into one folder as one set.

#include <string>
#include <vector>

#include "dexplan/plan/atomic_file.h"
#include "dexplan/plan/plan.h"
#include "dexplan/plan/plan_csv.h"
#include "dexplan/plan/plan_json.h"

namespace dexplan {

/// Writes plan.json, output.csv, (robots with a joint export) execution.csv and the files in `more` (the page,
/// plan.html, where the viewer is built) into `folder` (created if needed), as one set: all of them or none
/// (WriteFilesAtomically). @throws InputError naming the file or folder that cannot be written.
void WritePlanFiles(const Plan& plan, const std::string& folder, const std::vector<OutputFile>& more = {});

}  // namespace dexplan
