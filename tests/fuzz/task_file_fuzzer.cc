// Fuzz target: the task-file reader. The input is a task file (YAML), written as task.yaml into a scratch folder
// holding small files a task may name (cube.obj, cube.stl, points.csv, plugins/), and loaded as `dexplan plan`
// loads it: LoadTaskSource, then, when it loads, the world it describes is built (meshes and surface-point CSVs
// read) and the environment contacts at its start and goal are found.
#include <filesystem>

#include "dexplan/config/task_source.h"
#include "dexplan/sdk/random.h"
#include "dexplan/world/world.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = dexplan::fuzz;
  static const std::filesystem::path folder = fuzz::FixtureFolder("task");
  const std::filesystem::path file = folder / "input.yaml";
  fuzz::WriteFile(file, fuzz::AsText(data, size));
  fuzz::ExpectOnlyDexplanErrors("task_file", [&] {
    const dexplan::TaskSpec task = dexplan::LoadTaskSource(file.string());
    dexplan::Rng rng(task.search.seed);
    const std::unique_ptr<dexplan::World> world = dexplan::World::Build(task.world, rng);
    world->EnvironmentContacts(task.start);
    world->EnvironmentContacts(task.goal);
  });
  return 0;
}
