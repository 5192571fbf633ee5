// Fuzz target: the batch manifest reader. The input is written as manifest.jsonl into a scratch folder that also
// holds a valid task file (task.yaml) and an original task folder (original/setup.yaml), and read with
// ReadManifest as `dexplan batch MANIFEST` does; the task of each of its first problems is loaded with its
// overrides (LoadProblemTask) as the problem's worker does, and the problems must write back to a manifest that
// reads as the same problems.
#include <algorithm>
#include <filesystem>
#include <vector>

#include "dexplan/bench/suite.h"
#include "fuzz_support.h"
#include "manifest_round_trip.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = dexplan::fuzz;
  constexpr std::size_t kTasksLoaded = 4;
  static const std::filesystem::path folder = fuzz::FixtureFolder("manifest");
  const std::filesystem::path manifest = folder / "manifest.jsonl";
  fuzz::WriteFile(manifest, fuzz::AsText(data, size));
  std::vector<dexplan::bench::Problem> problems;
  fuzz::ExpectOnlyDexplanErrors("manifest", [&] { problems = dexplan::bench::ReadManifest(manifest.string()); });
  for (std::size_t i = 0; i < std::min(problems.size(), kTasksLoaded); ++i) {
    fuzz::ExpectOnlyDexplanErrors("manifest", [&] { dexplan::bench::LoadProblemTask(problems[i]); });
  }
  if (!problems.empty()) fuzz::CheckManifestRoundTrip("manifest", problems, (folder / "again.jsonl").string());
  return 0;
}
