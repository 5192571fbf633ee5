#pragma once
/// @file
/// The world of a task: the object and the environment, and the SDK's WorldView over them for plugins.

#include <memory>

#include "dexplan/world/description.h"
#include "dexplan/sdk/world.h"
#include "dexplan/world/contacts.h"
#include "dexplan/world/environment.h"
#include "dexplan/world/object.h"

namespace dexplan {

class World : public WorldView {
 public:
  World(ObjectModel object, Environment environment, ContactDetectionOptions options);
  /// Builds the object (with `rng` for subsampling and sampling) and the environment a description gives.
  static std::unique_ptr<World> Build(const WorldDescription& description, Rng& rng);

  const ObjectModel& object() const { return object_; }
  const Environment& environment() const { return environment_; }
  const ContactDetectionOptions& contact_options() const { return options_; }

  // WorldView
  bool ShapeCollidesWithEnvironment(const Shape& shape, const Pose& shape_pose) const override;
  bool ShapeCollidesWithObject(const Shape& shape, const Pose& shape_pose, const Pose& object_pose) const override;
  double DistanceToEnvironment(const Shape& shape, const Pose& shape_pose) const override;
  std::vector<ContactPoint> EnvironmentContacts(const Pose& object_pose) const override;
  const std::vector<ContactPoint>& ObjectSurfacePoints() const override;
  Vector3 ObjectCenter() const override;

 private:
  ObjectModel object_;
  Environment environment_;
  ContactDetectionOptions options_;
  struct ObjectCollision;
  std::shared_ptr<const ObjectCollision> object_collision_;
};

}  // namespace dexplan
