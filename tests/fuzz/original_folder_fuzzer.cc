// Fuzz target: the original planner's task folders. The input is a setup.yaml, optionally followed by a line
// `#@ contacts.csv` and the text of that file; both are written into a scratch folder (which also holds cube.obj,
// cube.stl and points.csv for mesh_object and contact_file keys) and the folder is loaded as `dexplan plan FOLDER`
// loads it: LoadTaskSource (the importer, with its notes), then the world it describes is built (the CSV and the
// mesh read) and the environment contacts at the start and goal are found.
#include <filesystem>
#include <string>
#include <vector>

#include "dexplan/config/task_source.h"
#include "dexplan/sdk/random.h"
#include "dexplan/world/world.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = dexplan::fuzz;
  namespace fs = std::filesystem;
  static const fs::path folder = fuzz::FixtureFolder("original");
  const auto [setup, csv] = fuzz::SplitAtMarkerLine(fuzz::AsText(data, size), "#@ contacts.csv");
  fuzz::WriteFile(folder / "setup.yaml", setup);
  fuzz::WriteFile(folder / "contacts.csv", csv);
  fuzz::ExpectOnlyDexplanErrors("original_folder", [&] {
    std::vector<std::string> notes;
    const dexplan::TaskSpec task = dexplan::LoadTaskSource(folder.string(), dexplan::Config(), &notes);
    dexplan::Rng rng(task.search.seed);
    const std::unique_ptr<dexplan::World> world = dexplan::World::Build(task.world, rng);
    world->EnvironmentContacts(task.start);
    world->EnvironmentContacts(task.goal);
  });
  return 0;
}
