#include "fcl_util.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace dexplan {
namespace world_internal {

FclGeometry MakeFclShape(const Shape& shape) {
  const Vector3& s = shape.size;
  switch (shape.kind) {
    case Shape::Kind::kSphere: return std::make_shared<fcl::Sphered>(s.x());
    case Shape::Kind::kBox: return std::make_shared<fcl::Boxd>(s.x(), s.y(), s.z());
    case Shape::Kind::kCylinder: return std::make_shared<fcl::Cylinderd>(s.x(), s.z());
    case Shape::Kind::kCapsule: return std::make_shared<fcl::Capsuled>(s.x(), s.z());
    case Shape::Kind::kEllipsoid: return std::make_shared<fcl::Ellipsoidd>(s.x(), s.y(), s.z());
  }
  throw std::invalid_argument("unknown shape kind");
}

FclGeometry MakeFclGeometry(const Geometry& geometry, const TriangleMesh& mesh) {
  const Vector3& s = geometry.size;
  switch (geometry.kind) {
    case Geometry::Kind::kBox: return std::make_shared<fcl::Boxd>(s.x(), s.y(), s.z());
    case Geometry::Kind::kCylinder: return std::make_shared<fcl::Cylinderd>(s.x(), s.z());
    case Geometry::Kind::kSphere: return std::make_shared<fcl::Sphered>(s.x());
    case Geometry::Kind::kEllipsoid: return std::make_shared<fcl::Ellipsoidd>(s.x(), s.y(), s.z());
    case Geometry::Kind::kMesh: {
      auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
      std::vector<fcl::Vector3d> points(mesh.vertices.begin(), mesh.vertices.end());
      std::vector<fcl::Triangle> triangles;
      triangles.reserve(mesh.triangles.size());
      for (const auto& t : mesh.triangles) {
        triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                               static_cast<std::size_t>(t[2]));
      }
      model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
      model->addSubModel(points, triangles);
      model->endModel();
      model->computeLocalAABB();
      return model;
    }
  }
  throw std::invalid_argument("unknown geometry kind");
}

double ShapeBoundingRadius(const Shape& shape) {
  const Vector3& s = shape.size;
  switch (shape.kind) {
    case Shape::Kind::kSphere: return s.x();
    case Shape::Kind::kBox: return 0.5 * s.norm();
    case Shape::Kind::kCylinder: return std::hypot(s.x(), 0.5 * s.z());
    case Shape::Kind::kCapsule: return s.x() + 0.5 * s.z();
    case Shape::Kind::kEllipsoid: return s.maxCoeff();
  }
  return s.norm();
}

bool FclCollide(const fcl::CollisionGeometryd& a, const fcl::Transform3d& ta, const fcl::CollisionGeometryd& b,
                const fcl::Transform3d& tb) {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(&a, ta, &b, tb, request, result);
  return result.isCollision();
}

double FclDistance(const fcl::CollisionGeometryd& a, const fcl::Transform3d& ta, const fcl::CollisionGeometryd& b,
                   const fcl::Transform3d& tb) {
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  const double d = fcl::distance(&a, ta, &b, tb, request, result);
  return std::isfinite(d) && d > 0.0 ? d : 0.0;
}

}  // namespace world_internal
}  // namespace dexplan
