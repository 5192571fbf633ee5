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
/// Removes a no-plan.json left by an earlier run.
void WritePlanFiles(const Plan& plan, const std::string& folder, const std::vector<OutputFile>& more = {});

/// Writes no-plan.json (NoPlanToJson) into `folder` (created if needed), for a search that found no plan; the
/// files of an earlier plan there are left as they are. Returns the file's path.
std::string WriteNoPlanFile(const Plan& plan, const std::string& folder);

}  // namespace dexplan
