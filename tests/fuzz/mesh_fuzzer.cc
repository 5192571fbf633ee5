// Fuzz target: mesh loading (assimp through the world module). The input is written as mesh.obj and as mesh.stl
// (ASCII or binary STL; assimp picks its reader by extension, then by content) and each is built as the object
// of a task, as a task file's `mesh: {file: ...}` or an original folder's mesh_object: loaded, its surface
// sampled, its contact-detection samples and mass properties computed.
#include <filesystem>

#include "dexplan/sdk/random.h"
#include "dexplan/world/object.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = dexplan::fuzz;
  static const std::filesystem::path folder = fuzz::ScratchFolder() / "mesh";
  for (const char* name : {"mesh.obj", "mesh.stl"}) {
    const std::filesystem::path file = folder / name;
    fuzz::WriteFile(file, fuzz::AsText(data, size));
    fuzz::ExpectOnlyDexplanErrors("mesh", [&] {
      dexplan::ObjectDescription object;
      object.geometry.kind = dexplan::Geometry::Kind::kMesh;
      object.geometry.size = dexplan::Vector3::Ones();
      object.geometry.mesh_file = file.string();
      object.surface_points = 20;
      dexplan::Rng rng(1);
      const dexplan::ObjectModel model = dexplan::ObjectModel::Build(object, dexplan::PhysicsDescription(), rng);
      for (const dexplan::ContactPoint& c : model.surface_points()) {
        if (!c.IsValid(1e-6)) fuzz::Finding("mesh", "a sampled surface point is not finite or its normal not unit");
      }
    });
  }
  return 0;
}
