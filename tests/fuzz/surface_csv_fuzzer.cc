// Fuzz target: the surface-point CSV reader (the original planner's `x, y, z, nx, ny, nz` rows). The input is the
// CSV, read as the object's surface points of a 1 x 2 x 3 box (scaled per axis, with a disabled normal direction,
// and subsampled to at most 50 points), as a task file's surface_points_file or an original folder's contact_file.
#include <filesystem>

#include "dexplan/sdk/random.h"
#include "dexplan/world/object.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = dexplan::fuzz;
  static const std::filesystem::path file = fuzz::ScratchFolder() / "csv" / "points.csv";
  fuzz::WriteFile(file, fuzz::AsText(data, size));
  fuzz::ExpectOnlyDexplanErrors("surface_csv", [&] {
    dexplan::ObjectDescription object;
    object.geometry.kind = dexplan::Geometry::Kind::kBox;
    object.geometry.size = dexplan::Vector3(1, 2, 3);
    object.surface_points = 50;
    object.surface_points_file = file.string();
    object.disabled_normal_directions = {dexplan::Vector3(0, 0, -1)};
    dexplan::Rng rng(1);
    const dexplan::ObjectModel model = dexplan::ObjectModel::Build(object, dexplan::PhysicsDescription(), rng);
    for (const dexplan::ContactPoint& c : model.surface_points()) {
      if (!c.IsValid(1e-6)) fuzz::Finding("surface_csv", "a surface point read is not finite or its normal not unit");
    }
  });
  return 0;
}
