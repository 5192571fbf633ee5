#pragma once
/// @file
/// What the robot tier's checks (robot_tier.cc) probe a robot with: the candidate contacts at two object poses, an
/// empty world around them, and what a first configured robot reaches among them, computed once for all the checks.
///
/// The candidates are a fixed cloud (seeded Rng): points uniform in cubes of half-size 0.05, 0.5, 5 and 50 around
/// the origin, each with a random unit normal, and each of these projected onto the planes x = 0, y = 0 and z = 0
/// (normal projected too), for planar robots that move in a coordinate plane. The same world points are expressed
/// in the object frame at the identity and at a turned and shifted object pose, so that a robot which ignores the
/// object pose somewhere disagrees with itself.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dexplan/sdk/plugin_library.h"
#include "dexplan/sdk/robot.h"
#include "dexplan/sdk/world.h"

namespace dexplan::conformance {

/// Half-size of the largest cube the candidates are drawn from.
inline constexpr double kLargestScale = 50.0;

/// One object pose and the candidate contacts at it: the same world points and normals for every pose, expressed in
/// the object frame.
struct Pass {
  std::string name;  ///< for messages: "at the identity object pose" or "at object pose [...]"
  Pose pose;
  std::vector<ContactPoint> points;  ///< object frame
  std::vector<Vector3> world;        ///< the same points, world frame
  std::vector<int> near_origin;      ///< the points within 0.05 of the origin on every axis
};

/// The two passes of the tier: the identity object pose, and a turned and shifted one.
std::vector<Pass> MakePasses();

/// Candidate i of a pass, for messages: its index and world position.
std::string Candidate(const Pass& pass, int i);

/// Where a finger's reference point (what InverseKinematics places and ForwardKinematics returns) is when it holds
/// candidate i of a pass: its world position moved out by the finger's standoff along the outward normal.
Vector3 ReferencePoint(const Pass& pass, int i, double standoff);

/// An empty world around the candidate cloud: nothing collides, everything is far from the environment, the object's
/// surface is the candidates near the origin and its centre the world origin.
class EmptyWorld final : public WorldView {
 public:
  explicit EmptyWorld(const Pass& pass);
  bool ShapeCollidesWithEnvironment(const Shape&, const Pose&) const override { return false; }
  bool ShapeCollidesWithObject(const Shape&, const Pose&, const Pose&) const override { return false; }
  double DistanceToEnvironment(const Shape&, const Pose&) const override { return 1e6; }
  std::vector<ContactPoint> EnvironmentContacts(const Pose&) const override { return {}; }
  const std::vector<ContactPoint>& ObjectSurfacePoints() const override { return surface_; }
  Vector3 ObjectCenter() const override { return center_; }

 private:
  std::vector<ContactPoint> surface_;
  Vector3 center_;
};

/// At most `cap` of `items`, evenly spread and in order.
std::vector<int> Spread(const std::vector<int>& items, std::size_t cap);

/// What a configured robot reaches: per pass, per finger, the candidates ReachableSurfacePoints lists.
struct Reach {
  int fingers = 0;
  int joints = 0;
  Robot::Capabilities capabilities;
  std::vector<std::vector<std::vector<int>>> reachable;  ///< [pass][finger] -> candidate indices
  std::vector<std::vector<std::vector<char>>> listed;    ///< [pass][finger][candidate] -> listed or not

  bool Listed(std::size_t pass, int finger, int i) const {
    return listed[pass][static_cast<std::size_t>(finger)][static_cast<std::size_t>(i)] != 0;
  }
  /// The candidates `finger` does not reach.
  std::vector<int> Unreached(std::size_t pass, int finger) const;
  /// At most `cap` of `indices` (candidates of `finger` at `pass`), evenly spread, but first those whose listing
  /// differs at another pass: the same world point, so where a robot's handling of the object pose shows.
  std::vector<int> Pick(std::size_t pass, int finger, const std::vector<int>& indices, std::size_t cap) const;
};

/// The checks' shared state: the passes (fixed) and the reach of a first configured robot, computed on first use so
/// that every check, run alone or with the others, sees the same.
struct TierData {
  std::vector<Pass> passes = MakePasses();
  bool computed = false;
  std::optional<Reach> reach;
  std::string error;
};

/// The reach of the robot `id` configured with its defaults (computed on the first call); nullptr, after a reported
/// failure, when creating, configuring or probing it failed.
const Reach* GetReach(TierData& data, const std::shared_ptr<const PluginLibrary>& library, const std::string& id);

}  // namespace dexplan::conformance
