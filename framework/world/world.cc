#include "dexplan/world/world.h"

#include <utility>

#include "fcl_util.h"

namespace dexplan {

// The object's FCL geometry (its primitive, or an OBBRSS BVH of its mesh), built once and only read afterwards.
struct World::ObjectCollision {
  world_internal::FclGeometry geometry;
};

World::World(ObjectModel object, Environment environment, ContactDetectionOptions options)
    : object_(std::move(object)), environment_(std::move(environment)), options_(options) {
  auto collision = std::make_shared<ObjectCollision>();
  collision->geometry = world_internal::MakeFclGeometry(object_.geometry(), object_.mesh());
  object_collision_ = std::move(collision);
}

std::unique_ptr<World> World::Build(const WorldDescription& description, Rng& rng) {
  ObjectModel object = ObjectModel::Build(description.object, description.physics, rng);
  Environment environment(description.environment);
  return std::make_unique<World>(std::move(object), std::move(environment),
                                 ContactDetectionOptions::ForThreshold(description.physics.contact_threshold));
}

bool World::ShapeCollidesWithEnvironment(const Shape& shape, const Pose& shape_pose) const {
  return environment_.Collides(shape, shape_pose);
}

bool World::ShapeCollidesWithObject(const Shape& shape, const Pose& shape_pose, const Pose& object_pose) const {
  // Cheap rejection by bounding spheres before FCL.
  const double reach = world_internal::ShapeBoundingRadius(shape) + object_.bounding_radius();
  if ((shape_pose.position - object_pose.position).squaredNorm() > reach * reach) return false;
  const world_internal::FclGeometry query = world_internal::MakeFclShape(shape);
  return world_internal::FclCollide(*query, world_internal::ToFcl(shape_pose), *object_collision_->geometry,
                                    world_internal::ToFcl(object_pose));
}

double World::DistanceToEnvironment(const Shape& shape, const Pose& shape_pose) const {
  return environment_.Distance(shape, shape_pose);
}

std::vector<ContactPoint> World::EnvironmentContacts(const Pose& object_pose) const {
  return DetectEnvironmentContacts(object_, environment_, object_pose, options_);
}

const std::vector<ContactPoint>& World::ObjectSurfacePoints() const { return object_.surface_points(); }

Vector3 World::ObjectCenter() const { return object_.center(); }

}  // namespace dexplan
