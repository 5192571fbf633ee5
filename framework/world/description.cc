#include "dexplan/world/description.h"

#include <filesystem>

namespace dexplan {

const char* GeometryKindName(Geometry::Kind kind) {
  switch (kind) {
    case Geometry::Kind::kBox: return "box";
    case Geometry::Kind::kCylinder: return "cylinder";
    case Geometry::Kind::kSphere: return "sphere";
    case Geometry::Kind::kEllipsoid: return "ellipsoid";
    case Geometry::Kind::kMesh: return "mesh";
  }
  return "?";
}

std::string DescribeGeometry(const Geometry& g) {
  switch (g.kind) {
    case Geometry::Kind::kBox: return "box " + NumberText(g.size.x()) + " x " + NumberText(g.size.y()) + " x " + NumberText(g.size.z());
    case Geometry::Kind::kCylinder: return "cylinder radius " + NumberText(g.size.x()) + " height " + NumberText(g.size.z());
    case Geometry::Kind::kSphere: return "sphere radius " + NumberText(g.size.x());
    case Geometry::Kind::kEllipsoid:
      return "ellipsoid semi-axes " + NumberText(g.size.x()) + ", " + NumberText(g.size.y()) + ", " + NumberText(g.size.z());
    case Geometry::Kind::kMesh:
      return "mesh " + std::filesystem::path(g.mesh_file).filename().string() + " (scale " + NumberText(g.size.x()) + ")";
  }
  return "?";
}

}  // namespace dexplan
