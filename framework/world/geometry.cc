#include "dexplan/world/geometry.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "dexplan/sdk/errors.h"
#include "shapes.h"

namespace dexplan {

using world_internal::kPi;

double TriangleMesh::Area() const {
  double area = 0.0;
  for (const auto& t : triangles) {
    area += 0.5 * (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]).norm();
  }
  return area;
}

double TriangleMesh::Volume() const {
  double volume = 0.0;
  for (const auto& t : triangles) volume += vertices[t[0]].dot(vertices[t[1]].cross(vertices[t[2]]));
  return volume / 6.0;
}

Vector3 TriangleMesh::Min() const {
  if (vertices.empty()) return Vector3::Zero();
  Vector3 m = vertices.front();
  for (const auto& v : vertices) m = m.cwiseMin(v);
  return m;
}

Vector3 TriangleMesh::Max() const {
  if (vertices.empty()) return Vector3::Zero();
  Vector3 m = vertices.front();
  for (const auto& v : vertices) m = m.cwiseMax(v);
  return m;
}

TriangleMesh LoadMesh(const std::string& file, double scale) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw InputError("cannot read the mesh file " + file + ": it does not exist or is not a file");
  }
  if (!(scale > 0.0) || !std::isfinite(scale)) {
    throw InputError("the mesh file " + file + " is scaled by " + NumberText(scale) + "; a mesh's scale must be > 0");
  }
  std::string extension = std::filesystem::path(file).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  Assimp::Importer importer;
  // Only positions are used: dropping normals (STL stores one per face, which splits every vertex), texture
  // coordinates and colours before joining makes the joined vertex set watertight.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                                          aiComponent_COLORS | aiComponent_TEXCOORDS);
  unsigned int flags = static_cast<unsigned int>(aiProcess_Triangulate) |
                       static_cast<unsigned int>(aiProcess_JoinIdenticalVertices) |
                       static_cast<unsigned int>(aiProcess_PreTransformVertices) |
                       static_cast<unsigned int>(aiProcess_RemoveComponent);
  if (extension == ".stl") flags |= static_cast<unsigned int>(aiProcess_DropNormals);
  const aiScene* scene = importer.ReadFile(file, flags);
  if (scene == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0) {
    const std::string detail = importer.GetErrorString();
    throw InputError("cannot read the mesh file " + file + ": it is damaged or not in a mesh format dexplan reads "
                     "(STL, OBJ, PLY, OFF, glTF and the other formats of assimp)" +
                     (detail.empty() ? std::string() : "; the importer stopped with: " + detail));
  }
  TriangleMesh mesh;
  // Merge every sub-mesh, joining vertices at identical positions across sub-meshes too.
  std::map<std::array<double, 3>, int> index_of;
  for (unsigned int m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* sub = scene->mMeshes[m];
    if (sub == nullptr) continue;
    if (sub->mNumVertices > 0 && sub->mVertices == nullptr) {
      throw InputError("the mesh file " + file + " is damaged: a part of it has no vertex positions");
    }
    std::vector<int> remap(sub->mNumVertices);
    for (unsigned int v = 0; v < sub->mNumVertices; ++v) {
      const aiVector3D& a = sub->mVertices[v];
      if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(a.z) ||
          std::abs(scale * static_cast<double>(a.x)) > kMaxMeshCoordinate ||
          std::abs(scale * static_cast<double>(a.y)) > kMaxMeshCoordinate ||
          std::abs(scale * static_cast<double>(a.z)) > kMaxMeshCoordinate) {
        throw InputError("the mesh file " + file + " has a vertex at (" + NumberText(a.x) + ", " + NumberText(a.y) +
                         ", " + NumberText(a.z) + "), which is not finite or (scaled) further than " +
                         NumberText(kMaxMeshCoordinate) + " from the origin; fix or re-export the mesh");
      }
      const std::array<double, 3> key = {scale * static_cast<double>(a.x), scale * static_cast<double>(a.y),
                                         scale * static_cast<double>(a.z)};
      auto [it, inserted] = index_of.try_emplace(key, static_cast<int>(mesh.vertices.size()));
      if (inserted) mesh.vertices.emplace_back(key[0], key[1], key[2]);
      remap[v] = it->second;
    }
    for (unsigned int f = 0; f < sub->mNumFaces; ++f) {
      const aiFace& face = sub->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines
      if (face.mIndices == nullptr || face.mIndices[0] >= sub->mNumVertices || face.mIndices[1] >= sub->mNumVertices ||
          face.mIndices[2] >= sub->mNumVertices) {
        throw InputError("the mesh file " + file + " is damaged: a triangle refers to a vertex it does not have");
      }
      const Eigen::Vector3i t(remap[face.mIndices[0]], remap[face.mIndices[1]], remap[face.mIndices[2]]);
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;  // degenerate
      mesh.triangles.push_back(t);
    }
  }
  if (mesh.triangles.empty()) throw InputError("the mesh file " + file + " has no triangles");
  if (mesh.triangles.size() > kMaxMeshTriangles) {
    throw InputError("the mesh file " + file + " has " + std::to_string(mesh.triangles.size()) +
                     " triangles; dexplan takes at most " + std::to_string(kMaxMeshTriangles) +
                     ": simplify the mesh (a few thousand triangles are plenty for planning)");
  }
  if (!(mesh.Area() > 0.0)) {
    throw InputError("the mesh file " + file + " has no area: all its triangles are degenerate (zero area)");
  }
  // Triangles must be counter-clockwise seen from outside; a closed mesh with a negative volume is inside out.
  if (mesh.Volume() < 0.0 && world_internal::IsClosedMesh(mesh)) {
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  }
  return mesh;
}

namespace {

// Orients every triangle of a tessellation of a convex shape containing the origin outward.
void OrientOutward(TriangleMesh& mesh) {
  for (auto& t : mesh.triangles) {
    const Vector3& a = mesh.vertices[t[0]];
    const Vector3& b = mesh.vertices[t[1]];
    const Vector3& c = mesh.vertices[t[2]];
    if ((b - a).cross(c - a).dot(a + b + c) < 0.0) std::swap(t[1], t[2]);
  }
}

TriangleMesh TessellateBox(const Vector3& size) {
  TriangleMesh mesh;
  const Vector3 h = 0.5 * size;
  for (int i = 0; i < 8; ++i) {
    mesh.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  }
  // Each face as a quad of corner indices, in cyclic order.
  const int quads[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
  for (const auto& q : quads) {
    mesh.triangles.emplace_back(q[0], q[1], q[2]);
    mesh.triangles.emplace_back(q[0], q[2], q[3]);
  }
  OrientOutward(mesh);
  return mesh;
}

TriangleMesh TessellateCylinder(double radius, double height, int n) {
  TriangleMesh mesh;
  const double hh = 0.5 * height;
  for (int ring = 0; ring < 2; ++ring) {
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * kPi * i / n;
      mesh.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), ring == 0 ? -hh : hh);
    }
  }
  const int bottom = 2 * n, top = 2 * n + 1;
  mesh.vertices.emplace_back(0.0, 0.0, -hh);
  mesh.vertices.emplace_back(0.0, 0.0, hh);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    mesh.triangles.emplace_back(i, j, n + j);
    mesh.triangles.emplace_back(i, n + j, n + i);
    mesh.triangles.emplace_back(bottom, j, i);
    mesh.triangles.emplace_back(top, n + i, n + j);
  }
  OrientOutward(mesh);
  return mesh;
}

TriangleMesh TessellateEllipsoid(const Vector3& axes, int n) {
  TriangleMesh mesh;
  const int stacks = std::max(2, n / 2);
  mesh.vertices.emplace_back(0.0, 0.0, axes.z());  // north pole
  for (int s = 1; s < stacks; ++s) {
    const double polar = kPi * s / stacks;
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * kPi * i / n;
      mesh.vertices.emplace_back(axes.x() * std::sin(polar) * std::cos(a), axes.y() * std::sin(polar) * std::sin(a),
                                 axes.z() * std::cos(polar));
    }
  }
  const int south = static_cast<int>(mesh.vertices.size());
  mesh.vertices.emplace_back(0.0, 0.0, -axes.z());
  auto ring = [n](int s, int i) { return 1 + (s - 1) * n + (i % n); };
  for (int i = 0; i < n; ++i) {
    mesh.triangles.emplace_back(0, ring(1, i), ring(1, i + 1));
    for (int s = 1; s + 1 < stacks; ++s) {
      mesh.triangles.emplace_back(ring(s, i), ring(s + 1, i), ring(s + 1, i + 1));
      mesh.triangles.emplace_back(ring(s, i), ring(s + 1, i + 1), ring(s, i + 1));
    }
    mesh.triangles.emplace_back(south, ring(stacks - 1, i + 1), ring(stacks - 1, i));
  }
  OrientOutward(mesh);
  return mesh;
}

// A uniformly random unit vector (Archimedes: z uniform in [-1, 1], the azimuth uniform).
Vector3 UniformOnSphere(Rng& rng) {
  const double z = rng.Uniform(-1.0, 1.0);
  const double a = rng.Uniform(0.0, 2.0 * kPi);
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return Vector3(r * std::cos(a), r * std::sin(a), z);
}

}  // namespace

TriangleMesh TessellatePrimitive(const Geometry& geometry, int resolution) {
  const int n = std::max(3, resolution);
  switch (geometry.kind) {
    case Geometry::Kind::kBox: return TessellateBox(geometry.size);
    case Geometry::Kind::kCylinder: return TessellateCylinder(geometry.size.x(), geometry.size.z(), n);
    case Geometry::Kind::kSphere: return TessellateEllipsoid(Vector3::Constant(geometry.size.x()), n);
    case Geometry::Kind::kEllipsoid: return TessellateEllipsoid(geometry.size, n);
    case Geometry::Kind::kMesh: return LoadMesh(geometry.mesh_file, geometry.size.x());
  }
  return {};
}

std::vector<ContactPoint> SampleSurfaceByArea(const Geometry& geometry, const TriangleMesh& mesh, int count,
                                              Rng& rng) {
  std::vector<ContactPoint> out;
  if (count <= 0) return out;
  out.reserve(static_cast<std::size_t>(count));
  switch (geometry.kind) {
    case Geometry::Kind::kBox: {
      const Vector3 h = 0.5 * geometry.size;
      const Vector3& s = geometry.size;
      const std::vector<double> areas = {s.y() * s.z(), s.y() * s.z(), s.x() * s.z(),
                                         s.x() * s.z(), s.x() * s.y(), s.x() * s.y()};
      for (int i = 0; i < count; ++i) {
        const int face = static_cast<int>(rng.Discrete(areas));
        const int axis = face / 2;
        const double side = (face % 2 == 0) ? -1.0 : 1.0;
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        Vector3 p;
        p[axis] = side * h[axis];
        p[u] = rng.Uniform(-h[u], h[u]);
        p[v] = rng.Uniform(-h[v], h[v]);
        Vector3 n = Vector3::Zero();
        n[axis] = -side;
        out.emplace_back(p, n);
      }
      break;
    }
    case Geometry::Kind::kCylinder: {
      const double r = geometry.size.x(), hh = 0.5 * geometry.size.z();
      const std::vector<double> areas = {2.0 * kPi * r * 2.0 * hh, kPi * r * r, kPi * r * r};
      for (int i = 0; i < count; ++i) {
        const std::size_t part = rng.Discrete(areas);
        const double a = rng.Uniform(0.0, 2.0 * kPi);
        if (part == 0) {
          const double z = rng.Uniform(-hh, hh);
          out.emplace_back(Vector3(r * std::cos(a), r * std::sin(a), z), Vector3(-std::cos(a), -std::sin(a), 0.0));
        } else {
          const double rho = r * std::sqrt(rng.Uniform01());
          const double side = part == 1 ? -1.0 : 1.0;
          out.emplace_back(Vector3(rho * std::cos(a), rho * std::sin(a), side * hh), Vector3(0.0, 0.0, -side));
        }
      }
      break;
    }
    case Geometry::Kind::kSphere: {
      const double r = geometry.size.x();
      for (int i = 0; i < count; ++i) {
        const Vector3 u = UniformOnSphere(rng);
        out.emplace_back(r * u, -u);
      }
      break;
    }
    case Geometry::Kind::kEllipsoid: {
      // Exact: a uniform direction u maps to the point A u; the area element there is abc |A^-1 u| times the
      // sphere's, so accepting u with probability |A^-1 u| / max |A^-1 u| = min(a) |A^-1 u| is uniform by area.
      // The acceptance rate is at least one half for any semi-axes.
      const Vector3& axes = geometry.size;
      const double min_axis = axes.minCoeff();
      while (static_cast<int>(out.size()) < count) {
        const Vector3 u = UniformOnSphere(rng);
        const Vector3 g = u.cwiseQuotient(axes);  // the outward normal direction at A u
        const double gn = g.norm();
        if (rng.Uniform01() >= min_axis * gn) continue;
        out.emplace_back(axes.cwiseProduct(u), -g / gn);
      }
      break;
    }
    case Geometry::Kind::kMesh: {
      if (mesh.empty()) throw InputError("cannot sample the surface of " + DescribeGeometry(geometry) + ": no mesh");
      std::vector<double> cumulative;
      cumulative.reserve(mesh.triangles.size());
      std::vector<Vector3> normals;
      normals.reserve(mesh.triangles.size());
      double total = 0.0;
      for (const auto& t : mesh.triangles) {
        const Vector3 c = (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
        const double n = c.norm();
        total += 0.5 * n;
        cumulative.push_back(total);
        normals.push_back(n > 0.0 ? Vector3(c / n) : Vector3::UnitZ());
      }
      if (!(total > 0.0)) throw InputError("cannot sample the surface of " + DescribeGeometry(geometry) + ": zero area");
      for (int i = 0; i < count; ++i) {
        const double r = rng.Uniform01() * total;
        std::size_t f = static_cast<std::size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), r) -
                                                 cumulative.begin());
        f = std::min(f, cumulative.size() - 1);
        const auto& t = mesh.triangles[f];
        const double s = std::sqrt(rng.Uniform01());
        const double w = rng.Uniform01();
        const Vector3 p = (1.0 - s) * mesh.vertices[t[0]] + s * (1.0 - w) * mesh.vertices[t[1]] +
                          s * w * mesh.vertices[t[2]];
        out.emplace_back(p, -normals[f]);
      }
      break;
    }
  }
  return out;
}

}  // namespace dexplan
