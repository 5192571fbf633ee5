#include "dexplan/world/geometry.h"

#include <array>
#include <cmath>

#include <gtest/gtest.h>

#include "dexplan/sdk/errors.h"
#include "shapes.h"
#include "world_test_util.h"

namespace dexplan {
namespace {

using namespace dexplan::test;
using world_internal::MeshDistance;
using world_internal::PrimitiveSignedDistance;

TEST(WorldGeometry, BoxTessellationIsClosedAndOutward) {
  const TriangleMesh m = TessellatePrimitive(Box(Vector3(1, 2, 3)));
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_NEAR(m.Area(), 2 * (2 + 3 + 6), 1e-12);
  EXPECT_NEAR(m.Volume(), 6.0, 1e-12);
  EXPECT_TRUE(m.Min().isApprox(Vector3(-0.5, -1, -1.5)));
  EXPECT_TRUE(m.Max().isApprox(Vector3(0.5, 1, 1.5)));
  EXPECT_TRUE(world_internal::IsClosedMesh(m));
}

TEST(WorldGeometry, CurvedTessellationsApproachTheShape) {
  const TriangleMesh c = TessellatePrimitive(Cylinder(0.5, 2), 256);
  EXPECT_TRUE(world_internal::IsClosedMesh(c));
  EXPECT_NEAR(c.Volume(), kPi * 0.25 * 2, 1e-3);
  EXPECT_NEAR(c.Area(), 2 * kPi * 0.5 * 2 + 2 * kPi * 0.25, 1e-3);
  const TriangleMesh s = TessellatePrimitive(Sphere(1.0), 256);
  EXPECT_TRUE(world_internal::IsClosedMesh(s));
  EXPECT_NEAR(s.Volume(), 4.0 / 3.0 * kPi, 2e-3);
  EXPECT_NEAR(s.Area(), 4 * kPi, 2e-3);
  const TriangleMesh e = TessellatePrimitive(Ellipsoid(Vector3(1, 2, 0.5)), 256);
  EXPECT_TRUE(world_internal::IsClosedMesh(e));
  EXPECT_NEAR(e.Volume(), 4.0 / 3.0 * kPi * 1.0, 2e-3);
  // Every triangle faces outward.
  for (const TriangleMesh* m : {&c, &s, &e}) {
    for (const auto& t : m->triangles) {
      const Vector3& a = m->vertices[t[0]];
      const Vector3& b = m->vertices[t[1]];
      const Vector3& d = m->vertices[t[2]];
      EXPECT_GT((b - a).cross(d - a).dot(a + b + d), 0.0);
    }
  }
}

void ExpectOnSurfaceWithInwardNormals(const Geometry& g, int count) {
  Rng rng(3);
  const std::vector<ContactPoint> pts = SampleSurfaceByArea(g, TriangleMesh(), count, rng);
  ASSERT_EQ(pts.size(), static_cast<std::size_t>(count));
  for (const ContactPoint& p : pts) {
    Vector3 outward;
    const double d = PrimitiveSignedDistance(g, p.position, &outward);
    EXPECT_LT(std::abs(d), 1e-9) << DescribeGeometry(g) << " at " << p.position.transpose();
    EXPECT_NEAR(p.normal.norm(), 1.0, 1e-12);
    // Into the body: a step along the normal goes inside.
    EXPECT_LT(PrimitiveSignedDistance(g, p.position + 1e-4 * p.normal, nullptr), 0.0);
    if (g.kind != Geometry::Kind::kBox && g.kind != Geometry::Kind::kCylinder) {
      EXPECT_NEAR(p.normal.dot(-outward), 1.0, 1e-9);  // the exact normal of a smooth surface
    }
  }
}

TEST(WorldGeometry, SamplesLieOnPrimitivesWithInwardUnitNormals) {
  ExpectOnSurfaceWithInwardNormals(Box(Vector3(1, 2, 3)), 2000);
  ExpectOnSurfaceWithInwardNormals(Cylinder(0.5, 2), 2000);
  ExpectOnSurfaceWithInwardNormals(Sphere(0.7), 2000);
  ExpectOnSurfaceWithInwardNormals(Ellipsoid(Vector3(1, 2, 0.5)), 2000);
  ExpectOnSurfaceWithInwardNormals(Ellipsoid(Vector3(1, 0.8, 0.01)), 2000);
}

TEST(WorldGeometry, BoxFacesAreSampledInProportionToTheirArea) {
  const Vector3 size(1, 2, 3);
  const int n = 60000;
  Rng rng(11);
  const auto pts = SampleSurfaceByArea(Box(size), TriangleMesh(), n, rng);
  std::array<int, 3> per_axis = {0, 0, 0};
  for (const auto& p : pts) {
    for (int a = 0; a < 3; ++a) per_axis[static_cast<std::size_t>(a)] += std::abs(p.normal[a]) > 0.5 ? 1 : 0;
  }
  const double total = 2 * (2 + 3 + 6);
  const double share[3] = {2 * 6 / total, 2 * 3 / total, 2 * 2 / total};
  for (int a = 0; a < 3; ++a) {
    const double expected = n * share[a];
    const double sigma = std::sqrt(n * share[a] * (1 - share[a]));
    EXPECT_NEAR(per_axis[static_cast<std::size_t>(a)], expected, 4 * sigma) << "axis " << a;
  }
}

TEST(WorldGeometry, CylinderSideAndCapsAreSampledByArea) {
  const int n = 40000;
  Rng rng(5);
  const auto pts = SampleSurfaceByArea(Cylinder(0.5, 2), TriangleMesh(), n, rng);
  int side = 0;
  for (const auto& p : pts) side += std::abs(p.normal.z()) < 0.5 ? 1 : 0;
  const double share = (2 * kPi * 0.5 * 2) / (2 * kPi * 0.5 * 2 + 2 * kPi * 0.25);
  EXPECT_NEAR(side, n * share, 4 * std::sqrt(n * share * (1 - share)));
}

TEST(WorldGeometry, EllipsoidSamplesAreUniformByArea) {
  // The share of samples in a band compared with the band's area on a fine tessellation.
  for (const Vector3& axes : {Vector3(1, 2, 0.5), Vector3(1, 0.8, 0.05)}) {
    const TriangleMesh fine = TessellatePrimitive(Ellipsoid(axes), 512);
    double band = 0.0;
    for (const auto& t : fine.triangles) {
      const Vector3 c = (fine.vertices[t[0]] + fine.vertices[t[1]] + fine.vertices[t[2]]) / 3.0;
      if (c.x() > 0.6 * axes.x()) {
        band += 0.5 * (fine.vertices[t[1]] - fine.vertices[t[0]]).cross(fine.vertices[t[2]] - fine.vertices[t[0]]).norm();
      }
    }
    const double share = band / fine.Area();
    const int n = 50000;
    Rng rng(17);
    const auto pts = SampleSurfaceByArea(Ellipsoid(axes), TriangleMesh(), n, rng);
    int in_band = 0;
    for (const auto& p : pts) in_band += p.position.x() > 0.6 * axes.x() ? 1 : 0;
    EXPECT_NEAR(in_band, n * share, 4 * std::sqrt(n * share * (1 - share)) + 1e-3 * n) << axes.transpose();
  }
}

TEST(WorldGeometry, SamplingIsDeterministicForAGivenRngState) {
  for (const Geometry& g : {Box(Vector3(1, 2, 3)), Cylinder(1, 1), Sphere(1), Ellipsoid(Vector3(1, 2, 3))}) {
    Rng a(42), b(42);
    const auto pa = SampleSurfaceByArea(g, TriangleMesh(), 100, a);
    const auto pb = SampleSurfaceByArea(g, TriangleMesh(), 100, b);
    ASSERT_EQ(pa.size(), pb.size());
    for (std::size_t i = 0; i < pa.size(); ++i) {
      EXPECT_EQ(pa[i].position, pb[i].position);
      EXPECT_EQ(pa[i].normal, pb[i].normal);
    }
  }
}

TEST(WorldGeometry, MeshSamplingPicksTrianglesByArea) {
  // A tessellated box: samples on the mesh, and face shares by area.
  const TriangleMesh m = TessellatePrimitive(Box(Vector3(1, 2, 3)));
  Geometry g = Mesh("box.obj", 1.0);
  Rng rng(9);
  const int n = 30000;
  const auto pts = SampleSurfaceByArea(g, m, n, rng);
  const MeshDistance sdf(m);
  int z_faces = 0;
  for (const auto& p : pts) {
    Vector3 outward;
    EXPECT_LT(std::abs(sdf.SignedDistance(p.position, &outward)), 1e-9);
    EXPECT_NEAR(p.normal.norm(), 1.0, 1e-12);
    EXPECT_LT(PrimitiveSignedDistance(Box(Vector3(1, 2, 3)), p.position + 1e-4 * p.normal, nullptr), 0.0);
    z_faces += std::abs(p.normal.z()) > 0.5 ? 1 : 0;
  }
  const double share = 4.0 / 22.0;
  EXPECT_NEAR(z_faces, n * share, 4 * std::sqrt(n * share * (1 - share)));
  EXPECT_THROW(SampleSurfaceByArea(g, TriangleMesh(), 10, rng), InputError);
}

TEST(WorldGeometry, LoadMeshReadsObjAndScales) {
  const auto dir = TempDir("load_obj");
  const TriangleMesh box = TessellatePrimitive(Box(Vector3(1, 2, 3)));
  WriteObj(box, dir / "box.obj");
  const TriangleMesh m = LoadMesh((dir / "box.obj").string(), 2.0);
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_NEAR(m.Volume(), 48.0, 1e-9);
  EXPECT_TRUE(m.Max().isApprox(Vector3(1, 2, 3)));
  EXPECT_TRUE(world_internal::IsClosedMesh(m));
  // An inside-out closed mesh is turned outward.
  TriangleMesh flipped = box;
  for (auto& t : flipped.triangles) std::swap(t[1], t[2]);
  WriteObj(flipped, dir / "flipped.obj");
  EXPECT_NEAR(LoadMesh((dir / "flipped.obj").string(), 1.0).Volume(), 6.0, 1e-9);
}

TEST(WorldGeometry, LoadMeshErrorsNameTheFile) {
  const auto dir = TempDir("load_errors");
  const std::string missing = (dir / "missing.stl").string();
  try {
    LoadMesh(missing, 1.0);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  std::ofstream(dir / "garbage.obj") << "this is not a mesh\n";
  std::ofstream(dir / "garbage.stl") << "solid nothing\nendsolid nothing\n";
  for (const char* name : {"garbage.obj", "garbage.stl"}) {
    const std::string file = (dir / name).string();
    try {
      LoadMesh(file, 1.0);
      FAIL() << "no error for " << file;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    }
  }
}

// Damaged or hostile mesh files: each an InputError naming the file and the problem.
TEST(WorldGeometry, DamagedMeshesAreNamed) {
  const auto dir = TempDir("damaged_meshes");
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  struct Case {
    std::string name, text, says;
  };
  for (const Case& c : std::vector<Case>{
           {"nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "which is not finite"},
           {"far.obj", "v 0 0 0\nv 1e30 0 0\nv 0 1 0\nf 1 2 3\n", "further than 1e+09 from the origin"},
           {"flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n", "has no area"},
           {"lines.obj", tri + "l 1 2\n", "has no triangles"}}) {
    const std::string file = (dir / c.name).string();
    std::ofstream(file) << c.text;
    try {
      LoadMesh(file, 1.0);
      ADD_FAILURE() << c.name << ": no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << c.name << ": " << e.what();
    }
  }
  const std::string good = (dir / "good.obj").string();
  std::ofstream(good) << tri << "f 1 2 3\n";
  EXPECT_EQ(LoadMesh(good, 1.0).triangles.size(), 1u);
  for (const double scale : {0.0, -1.0, std::nan("")}) {
    try {
      LoadMesh(good, scale);
      ADD_FAILURE() << "scale " << scale << ": no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("a mesh's scale must be > 0"), std::string::npos) << e.what();
    }
  }
}

TEST(WorldGeometry, EveryOriginalMeshLoads) {
  DEXPLAN_REQUIRE_SHARED(tasks);
  const std::vector<std::string> files = MeshFilesUnder(tasks);
  ASSERT_FALSE(files.empty());
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    const TriangleMesh m = LoadMesh(file, 1.0);
    EXPECT_GT(m.Area(), 0.0);
    EXPECT_GT(m.Volume(), 0.0);
    EXPECT_TRUE(world_internal::IsClosedMesh(m)) << "not watertight";
    const TriangleMesh half = LoadMesh(file, 0.5);
    EXPECT_NEAR(half.Volume(), m.Volume() / 8.0, 1e-9 * m.Volume());
    // Samples lie on the mesh, with unit normals pointing inside.
    Rng rng(1);
    const auto pts = SampleSurfaceByArea(Mesh(file, 1.0), m, 200, rng);
    ASSERT_EQ(pts.size(), 200u);
    const MeshDistance sdf(m);
    for (const auto& p : pts) {
      EXPECT_LT(std::abs(sdf.SignedDistance(p.position, nullptr)), 1e-9);
      EXPECT_NEAR(p.normal.norm(), 1.0, 1e-9);
    }
  }
}

}  // namespace
}  // namespace dexplan
