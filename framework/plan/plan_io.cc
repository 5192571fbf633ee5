#include "dexplan/plan/plan_io.h"

#include <filesystem>

namespace dexplan {

void WritePlanFiles(const Plan& plan, const std::string& folder, const std::vector<OutputFile>& more) {
  std::vector<OutputFile> files = {{"plan.json", PlanJsonText(plan)}, {"output.csv", OutputCsv(plan)}};
  std::vector<std::string> stale = {"no-plan.json"};  // from an earlier run that found none
  if (!plan.execution.empty()) {
    files.push_back({"execution.csv", ExecutionCsv(plan)});
  } else {
    stale.push_back("execution.csv");  // a stale one from an earlier run with another robot
  }
  files.insert(files.end(), more.begin(), more.end());
  WriteFilesAtomically(folder, files, stale);
}

std::string WriteNoPlanFile(const Plan& plan, const std::string& folder) {
  CreateOutputFolder(folder, "give another output folder");
  const std::string file = (std::filesystem::path(folder) / "no-plan.json").string();
  WriteFileAtomically(file, NoPlanJsonText(plan));
  return file;
}

}  // namespace dexplan
