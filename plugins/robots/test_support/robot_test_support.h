#pragma once
// What the robot plugins' tests share: the plugin under test loaded through the real loader (its library is
// DEXPLAN_ROBOT_LIBRARY, set by dexplan_robot_plugin_tests in plugins/robots/CMakeLists.txt), configs from
// key-value lists, and a world that is only a floor.
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include <dexplan/sdk/plugin_library.h>
#include <dexplan/sdk/robot.h>

namespace dexplan::robot_test {

/// The robot `id` of the library under test, configured with `config`.
inline PluginPtr<Robot> Make(const std::string& id, const Config& config) {
  auto robot = PluginLibrary::Load(DEXPLAN_ROBOT_LIBRARY)->CreateAs<Robot>(id);
  robot->Configure(config);
  return robot;
}

/// A config map of these entries.
inline Config With(std::initializer_list<std::pair<std::string, Config>> entries) {
  Config c = Config::Map();
  for (const auto& [k, v] : entries) c.Set(k, v);
  return c;
}

/// A world with a floor occupying z < 0 and nothing else (shapes are tested by their first size, a sphere's
/// radius).
class FloorWorld : public WorldView {
 public:
  bool ShapeCollidesWithEnvironment(const Shape& shape, const Pose& pose) const override {
    return pose.position.z() - shape.size.x() < 0.0;
  }
  bool ShapeCollidesWithObject(const Shape&, const Pose&, const Pose&) const override { return false; }
  double DistanceToEnvironment(const Shape& shape, const Pose& pose) const override {
    return pose.position.z() - shape.size.x();
  }
  std::vector<ContactPoint> EnvironmentContacts(const Pose&) const override { return {}; }
  const std::vector<ContactPoint>& ObjectSurfacePoints() const override { return points_; }
  Vector3 ObjectCenter() const override { return Vector3::Zero(); }

 private:
  std::vector<ContactPoint> points_;
};

}  // namespace dexplan::robot_test
