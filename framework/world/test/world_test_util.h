#pragma once
// Helpers shared by the world module's tests.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "dexplan/world/description.h"
#include "dexplan/sdk/types.h"
#include "dexplan/world/geometry.h"

namespace dexplan {
namespace test {

constexpr double kPi = 3.14159265358979323846;

inline Geometry Box(const Vector3& size) {
  Geometry g;
  g.kind = Geometry::Kind::kBox;
  g.size = size;
  return g;
}
inline Geometry Cylinder(double radius, double height) {
  Geometry g;
  g.kind = Geometry::Kind::kCylinder;
  g.size = Vector3(radius, radius, height);
  return g;
}
inline Geometry Sphere(double radius) {
  Geometry g;
  g.kind = Geometry::Kind::kSphere;
  g.size = Vector3::Constant(radius);
  return g;
}
inline Geometry Ellipsoid(const Vector3& axes) {
  Geometry g;
  g.kind = Geometry::Kind::kEllipsoid;
  g.size = axes;
  return g;
}
inline Geometry Mesh(const std::string& file, double scale) {
  Geometry g;
  g.kind = Geometry::Kind::kMesh;
  g.size = Vector3::Constant(scale);
  g.mesh_file = file;
  return g;
}

inline EnvironmentBody Body(const Geometry& g, const Vector3& at,
                                const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  EnvironmentBody b;
  b.geometry = g;
  b.pose = Pose(at, q);
  return b;
}

/// A 10 x 10 x 1 table whose top is the plane z = 0.
inline EnvironmentBody Table() { return Body(Box(Vector3(10, 10, 1)), Vector3(0, 0, -0.5)); }

inline Eigen::Quaterniond AxisAngle(double degrees, const Vector3& axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(degrees * kPi / 180.0, axis.normalized()));
}

/// A fresh temporary folder for one test.
inline std::filesystem::path TempDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("dexplan_world_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Writes a mesh as a Wavefront OBJ file.
inline void WriteObj(const TriangleMesh& mesh, const std::filesystem::path& file) {
  std::ofstream out(file);
  out.precision(17);
  for (const auto& v : mesh.vertices) out << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto& t : mesh.triangles) out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
}

/// The folder of the original planner's tasks, or "" (and the test should skip) when ../shared is absent.
inline std::string HidexTasks() {
  const std::filesystem::path dir = std::filesystem::path(DEXPLAN_SHARED_DIR) / "hidex-tasks";
  std::error_code ec;
  return std::filesystem::is_directory(dir, ec) ? dir.string() : std::string();
}

#define DEXPLAN_REQUIRE_SHARED(dir)                                                                          \
  const std::string dir = ::dexplan::test::HidexTasks();                                                     \
  if (dir.empty()) {                                                                                         \
    GTEST_SKIP() << "the shared folder " DEXPLAN_SHARED_DIR "/hidex-tasks does not exist; this test reads " \
                    "the original planner's task folders from it";                                           \
  }

/// Every mesh file (STL, OBJ) under a folder, sorted.
inline std::vector<std::string> MeshFilesUnder(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    std::string ext = entry.path().extension().string();
    for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".stl" || ext == ".obj") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace test
}  // namespace dexplan
