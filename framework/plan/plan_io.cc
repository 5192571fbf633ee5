#include "dexplan/plan/plan_io.h"

#include <filesystem>
#include <system_error>

#include "dexplan/sdk/errors.h"

namespace dexplan {

namespace fs = std::filesystem;

void WritePlanFiles(const Plan& plan, const std::string& folder) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw InputError("cannot create the output folder " + folder + ": " + ec.message());
  WriteFileAtomically((fs::path(folder) / "plan.json").string(), PlanJsonText(plan));
  WriteFileAtomically((fs::path(folder) / "output.csv").string(), OutputCsv(plan));
  const fs::path execution = fs::path(folder) / "execution.csv";
  if (!plan.execution.empty()) {
    WriteFileAtomically(execution.string(), ExecutionCsv(plan));
  } else {
    fs::remove(execution, ec);  // a stale one from an earlier run with another robot
  }
}

}  // namespace dexplan
