// Benchmarks of the world module's hot paths: environment-contact detection and signed distances.
//   dexplan_world_bench [--benchmark_filter=...]

#include <fstream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "dexplan/world/contacts.h"
#include "dexplan/world/environment.h"
#include "dexplan/world/object.h"

namespace dexplan {
namespace {

Geometry MakeGeometry(Geometry::Kind kind, const Vector3& size) {
  Geometry g;
  g.kind = kind;
  g.size = size;
  return g;
}

EnvironmentBody BoxBody(const Vector3& size, const Vector3& at,
                            const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  EnvironmentBody b;
  b.geometry = MakeGeometry(Geometry::Kind::kBox, size);
  b.pose = Pose(at, q);
  return b;
}

// A table (top at z = 0) among three more boxes: a wall 0.3 from the object (inside its bounding sphere, so it is
// not culled), a block and a shelf farther away.
Environment FourBoxes() {
  return Environment({BoxBody(Vector3(10, 10, 1), Vector3(0, 0, -0.5)), BoxBody(Vector3(1, 10, 3), Vector3(-1.3, 0, 1.5)),
                      BoxBody(Vector3(1, 1, 1), Vector3(3, 2, 0.5)),
                      BoxBody(Vector3(4, 1, 0.2), Vector3(0, 4, 2), Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Vector3::UnitZ())))});
}

ObjectModel Object(Geometry::Kind kind, const Vector3& size) {
  ObjectDescription spec;
  spec.geometry = MakeGeometry(kind, size);
  Rng rng(1);
  return ObjectModel::Build(spec, PhysicsDescription(), rng);
}

void RunContacts(benchmark::State& state, const ObjectModel& object, const Environment& env, const Pose& pose) {
  std::size_t contacts = 0;
  for (auto _ : state) {
    std::vector<ContactPoint> c = DetectEnvironmentContacts(object, env, pose);
    contacts = c.size();
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["samples"] = static_cast<double>(object.contact_samples().size());
  state.counters["contacts"] = static_cast<double>(contacts);
}

void BM_Contacts_BoxRestingOnTable(benchmark::State& state) {
  const ObjectModel box = Object(Geometry::Kind::kBox, Vector3(1, 1, 1));
  const Environment env = FourBoxes();
  RunContacts(state, box, env, Pose(Vector3(0.1, 0.2, 0.5), Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Vector3::UnitZ()))));
}
BENCHMARK(BM_Contacts_BoxRestingOnTable);

void BM_Contacts_BoxAgainstTableAndWall(benchmark::State& state) {
  const ObjectModel box = Object(Geometry::Kind::kBox, Vector3(1, 1, 1));
  const Environment env = FourBoxes();
  RunContacts(state, box, env, Pose(Vector3(-0.3, 0.0, 0.5), Eigen::Quaterniond::Identity()));
}
BENCHMARK(BM_Contacts_BoxAgainstTableAndWall);

void BM_Contacts_BoxTiltedOnEdge(benchmark::State& state) {
  const ObjectModel box = Object(Geometry::Kind::kBox, Vector3(1, 1, 1));
  const Environment env = FourBoxes();
  const double a = 0.2;
  RunContacts(state, box, env,
              Pose(Vector3(0.5, 0, 0.5 * (std::sin(a) + std::cos(a))), Eigen::Quaterniond(Eigen::AngleAxisd(a, Vector3::UnitX()))));
}
BENCHMARK(BM_Contacts_BoxTiltedOnEdge);

void BM_Contacts_BoxInTheAir(benchmark::State& state) {
  const ObjectModel box = Object(Geometry::Kind::kBox, Vector3(1, 1, 1));
  const Environment env = FourBoxes();
  RunContacts(state, box, env, Pose(Vector3(0.5, 0, 1.5), Eigen::Quaterniond::Identity()));
}
BENCHMARK(BM_Contacts_BoxInTheAir);

void BM_Contacts_CylinderStanding(benchmark::State& state) {
  const ObjectModel cyl = Object(Geometry::Kind::kCylinder, Vector3(0.5, 0.5, 1));
  const Environment env = FourBoxes();
  RunContacts(state, cyl, env, Pose(Vector3(0.5, 0, 0.5), Eigen::Quaterniond::Identity()));
}
BENCHMARK(BM_Contacts_CylinderStanding);

void BM_Contacts_SphereOnTable(benchmark::State& state) {
  const ObjectModel sphere = Object(Geometry::Kind::kSphere, Vector3::Constant(0.5));
  const Environment env = FourBoxes();
  RunContacts(state, sphere, env, Pose(Vector3(0.5, 0, 0.5), Eigen::Quaterniond::Identity()));
}
BENCHMARK(BM_Contacts_SphereOnTable);

// A YCB mesh from the original planner's in-hand task (skipped when ../shared is absent).
void BM_Contacts_MugMeshOnTable(benchmark::State& state) {
  ObjectDescription spec;
  spec.geometry.kind = Geometry::Kind::kMesh;
  spec.geometry.mesh_file = std::string(DEXPLAN_SHARED_DIR) + "/hidex-tasks/inhand/assets/mug.stl";
  spec.geometry.size = Vector3::Constant(0.2);
  if (!std::ifstream(spec.geometry.mesh_file).good()) {
    state.SkipWithError("../shared/hidex-tasks is absent");
    return;
  }
  Rng rng(1);
  const ObjectModel mug = ObjectModel::Build(spec, PhysicsDescription(), rng);
  const Environment env = FourBoxes();
  RunContacts(state, mug, env, Pose(Vector3(0.5, 0, -mug.mesh().Min().z()), Eigen::Quaterniond::Identity()));
}
BENCHMARK(BM_Contacts_MugMeshOnTable);

// Query points around a body, cycled through.
std::vector<Vector3> QueryPoints(double extent) {
  std::vector<Vector3> points;
  Rng rng(3);
  for (int i = 0; i < 1024; ++i) {
    points.emplace_back(rng.Uniform(-extent, extent), rng.Uniform(-extent, extent), rng.Uniform(-extent, extent));
  }
  return points;
}

void RunSignedDistance(benchmark::State& state, const EnvironmentBody& body) {
  const Environment env({body});
  const std::vector<Vector3> points = QueryPoints(2.0);
  std::size_t i = 0;
  for (auto _ : state) {
    Vector3 n;
    const double d = env.SignedDistance(0, points[i++ & 1023], &n);
    benchmark::DoNotOptimize(d);
    benchmark::DoNotOptimize(n.data());
  }
}

void BM_SignedDistance_Box(benchmark::State& state) {
  RunSignedDistance(state, BoxBody(Vector3(1, 2, 0.5), Vector3(0.1, 0.2, 0.3),
                                   Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Vector3(1, 2, 3).normalized()))));
}
BENCHMARK(BM_SignedDistance_Box);

void BM_SignedDistance_Cylinder(benchmark::State& state) {
  EnvironmentBody b;
  b.geometry = MakeGeometry(Geometry::Kind::kCylinder, Vector3(0.5, 0.5, 2));
  RunSignedDistance(state, b);
}
BENCHMARK(BM_SignedDistance_Cylinder);

void BM_SignedDistance_Ellipsoid(benchmark::State& state) {
  EnvironmentBody b;
  b.geometry = MakeGeometry(Geometry::Kind::kEllipsoid, Vector3(1, 0.5, 0.2));
  RunSignedDistance(state, b);
}
BENCHMARK(BM_SignedDistance_Ellipsoid);

void BM_Collides_SphereAgainstFourBoxes(benchmark::State& state) {
  const Environment env = FourBoxes();
  const std::vector<Vector3> points = QueryPoints(1.5);
  std::size_t i = 0;
  for (auto _ : state) {
    const bool c = env.Collides(Shape::Sphere(0.1), Pose(points[i++ & 1023], Eigen::Quaterniond::Identity()));
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_Collides_SphereAgainstFourBoxes);

}  // namespace
}  // namespace dexplan

BENCHMARK_MAIN();
