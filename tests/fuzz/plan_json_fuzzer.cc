// Fuzz target: the plan.json reader (`dexplan verify` and `dexplan view` start with it). The input is written as
// plan.json and read with ReadPlanFile; a plan that reads must also give its output.csv and execution.csv, and
// must write back to plan.json text that reads again (a plan that cannot be written back is one the reader should
// have refused).
#include <filesystem>
#include <string>

#include "dexplan/plan/plan_csv.h"
#include "dexplan/plan/plan_json.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = dexplan::fuzz;
  static const std::filesystem::path folder = fuzz::ScratchFolder() / "plan";
  const std::filesystem::path file = folder / "plan.json";
  fuzz::WriteFile(file, fuzz::AsText(data, size));
  std::string text;
  fuzz::ExpectOnlyDexplanErrors("plan_json", [&] {
    const dexplan::Plan plan = dexplan::ReadPlanFile(file.string());
    dexplan::OutputCsv(plan);
    dexplan::ExecutionCsv(plan);
    text = dexplan::PlanJsonText(plan);
  });
  if (text.empty()) return 0;
  const std::filesystem::path again = folder / "again.json";
  fuzz::WriteFile(again, text);
  try {
    dexplan::ReadPlanFile(again.string());
  } catch (const dexplan::Error& e) {
    fuzz::Finding("plan_json", std::string("a plan that was read does not read again once written: ") + e.what());
  } catch (const std::exception& e) {
    fuzz::Finding("plan_json", "a plan written back escapes the reader: " + fuzz::Describe(e));
  }
  return 0;
}
