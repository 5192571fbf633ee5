// Fuzz target: the bench suite reader. The input is written as suite.yaml into a scratch folder that also holds a
// valid task file (task.yaml), an original task folder (original/setup.yaml) and a second suite (other.yaml) for
// `include:`, and expanded with ExpandSuite as `dexplan bench SUITE` does; the problems it gives must go through
// a manifest and back (WriteManifest, ReadManifest) as bench runs them.
#include <filesystem>
#include <vector>

#include "dexplan/bench/suite.h"
#include "fuzz_support.h"
#include "manifest_round_trip.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = dexplan::fuzz;
  static const std::filesystem::path folder = fuzz::FixtureFolder("suite");
  const std::filesystem::path suite = folder / "suite.yaml";
  fuzz::WriteFile(suite, fuzz::AsText(data, size));
  std::vector<dexplan::bench::Problem> problems;
  fuzz::ExpectOnlyDexplanErrors("suite", [&] {
    problems = dexplan::bench::ExpandSuite(suite.string(), (folder / "out").string(), dexplan::bench::ExpandOptions());
  });
  if (!problems.empty()) fuzz::CheckManifestRoundTrip("suite", problems, (folder / "out" / "manifest.jsonl").string());
  return 0;
}
