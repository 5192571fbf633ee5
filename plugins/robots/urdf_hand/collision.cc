#include "collision.h"

#include <algorithm>
#include <cmath>

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>

namespace urdf_hand {

namespace {

dexplan::Shape SdkShape(const Geometry& g, double scale) {
  switch (g.kind) {
    case Geometry::Kind::kSphere: return dexplan::Shape::Sphere(scale * g.size.x());
    case Geometry::Kind::kCylinder: return dexplan::Shape::Cylinder(scale * g.size.x(), scale * g.size.z());
    case Geometry::Kind::kBox:
    case Geometry::Kind::kMesh: break;
  }
  // A mesh is its bounding box; a zero side would make a degenerate box, so keep a sliver.
  return dexplan::Shape::Box((scale * g.size).cwiseMax(1e-9));
}

std::shared_ptr<fcl::CollisionGeometry<double>> FclShape(const dexplan::Shape& s) {
  switch (s.kind) {
    case dexplan::Shape::Kind::kSphere: return std::make_shared<fcl::Sphere<double>>(s.size.x());
    case dexplan::Shape::Kind::kCylinder: return std::make_shared<fcl::Cylinder<double>>(s.size.x(), s.size.z());
    default: return std::make_shared<fcl::Box<double>>(s.size);
  }
}

// The radius of a sphere about the shape's centre that holds it.
double BoundingRadius(const dexplan::Shape& s) {
  switch (s.kind) {
    case dexplan::Shape::Kind::kSphere: return s.size.x();
    case dexplan::Shape::Kind::kCylinder:
    case dexplan::Shape::Kind::kCapsule: return std::hypot(s.size.x(), 0.5 * s.size.z()) + (s.kind == dexplan::Shape::Kind::kCapsule ? s.size.x() : 0.0);
    case dexplan::Shape::Kind::kEllipsoid: return s.size.maxCoeff();
    case dexplan::Shape::Kind::kBox: break;
  }
  return 0.5 * s.size.norm();
}

}  // namespace

HandCollision::HandCollision(const Kinematics& kinematics, const std::vector<std::pair<int, int>>& allowed,
                             const dexplan::Pose& base, double scale)
    : base_(base), scale_(scale) {
  const Model& model = kinematics.model();
  // A link belongs to the finger whose own joint is above it (the nearest such joint).
  group_.assign(model.links.size(), -1);
  std::vector<int> joint_finger(model.joints.size(), -1);
  for (int f = 0; f < kinematics.NumFingers(); ++f) {
    for (const int j : kinematics.finger(f).joints) joint_finger[static_cast<std::size_t>(j)] = f;
  }
  for (std::size_t l = 0; l < model.links.size(); ++l) {
    const int j = model.links[l].parent_joint;
    if (j < 0) continue;
    const int parent = model.joints[static_cast<std::size_t>(j)].parent_link;
    group_[l] = joint_finger[static_cast<std::size_t>(j)] >= 0 ? joint_finger[static_cast<std::size_t>(j)]
                                                                : group_[static_cast<std::size_t>(parent)];
  }
  for (std::size_t l = 0; l < model.links.size(); ++l) {
    for (std::size_t k = 0; k < model.links[l].collisions.size(); ++k) {
      shape_of_.emplace_back(static_cast<int>(l), static_cast<int>(k));
      const dexplan::Shape shape = SdkShape(model.links[l].collisions[k], scale);
      geometry_.push_back(FclShape(shape));
      bound_.push_back(BoundingRadius(shape));
    }
  }
  // Adjacent: joined by a joint, or through links without collision geometry (a knuckle link between the palm
  // and a proximal link, say), as the nearest ancestor with geometry.
  auto geometric_parent = [&](int link) {
    int l = link;
    while (true) {
      const int j = model.links[static_cast<std::size_t>(l)].parent_joint;
      if (j < 0) return -1;
      l = model.joints[static_cast<std::size_t>(j)].parent_link;
      if (!model.links[static_cast<std::size_t>(l)].collisions.empty()) return l;
    }
  };
  auto adjacent = [&](int a, int b) { return geometric_parent(a) == b || geometric_parent(b) == a; };
  auto exempt = [&](int a, int b) {
    for (const auto& p : allowed) {
      if ((p.first == a && p.second == b) || (p.first == b && p.second == a)) return true;
    }
    return false;
  };
  for (std::size_t i = 0; i < shape_of_.size(); ++i) {
    for (std::size_t k = i + 1; k < shape_of_.size(); ++k) {
      const int a = shape_of_[i].first, b = shape_of_[k].first;
      if (a == b) continue;
      const int ga = group_[static_cast<std::size_t>(a)], gb = group_[static_cast<std::size_t>(b)];
      if (ga == gb) continue;  // one finger's own links, or two palm links: they do not move against each other
      if (adjacent(a, b) || exempt(a, b)) continue;
      pairs_.emplace_back(i, k);
    }
  }
}

std::vector<PlacedShape> HandCollision::Place(const Kinematics& kinematics, const VectorX& model_values) const {
  const Model& model = kinematics.model();
  const std::vector<Transform> frames = kinematics.LinkFrames(model_values);
  std::vector<PlacedShape> placed;
  placed.reserve(shape_of_.size());
  for (const auto& [link, k] : shape_of_) {
    const Geometry& g = model.links[static_cast<std::size_t>(link)].collisions[static_cast<std::size_t>(k)];
    const Transform local = frames[static_cast<std::size_t>(link)] * g.BoxPose();
    PlacedShape s;
    s.link = link;
    s.shape = SdkShape(g, scale_);
    s.pose = base_ * dexplan::Pose(scale_ * local.translation(), Eigen::Quaterniond(local.linear()).normalized());
    placed.push_back(s);
  }
  return placed;
}

std::optional<std::pair<int, int>> HandCollision::SelfCollision(const std::vector<PlacedShape>& placed) const {
  if (pairs_.empty()) return std::nullopt;
  std::vector<std::unique_ptr<fcl::CollisionObject<double>>> objects(placed.size());
  auto object = [&](std::size_t i) -> fcl::CollisionObject<double>& {
    if (!objects[i]) {
      objects[i] = std::make_unique<fcl::CollisionObject<double>>(geometry_[i], placed[i].pose.Rotation(),
                                                                  placed[i].pose.position);
    }
    return *objects[i];
  };
  for (const auto& [i, k] : pairs_) {
    // Far apart: no need to ask FCL.
    if ((placed[i].pose.position - placed[k].pose.position).norm() > bound_[i] + bound_[k]) continue;
    fcl::CollisionRequest<double> request;
    fcl::CollisionResult<double> result;
    if (fcl::collide(&object(i), &object(k), request, result) > 0) {
      return std::make_pair(placed[i].link, placed[k].link);
    }
  }
  return std::nullopt;
}

}  // namespace urdf_hand
