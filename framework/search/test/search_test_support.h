#pragma once
// What the search's unit tests share: a tiny world (a unit cube on a floor) and small test doubles of the three
// plugin interfaces whose verdicts the tests decide, so that every outcome of the search on them can be predicted.
#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "dexplan/sdk/math.h"
#include "dexplan/sdk/mechanics.h"
#include "dexplan/sdk/robot.h"
#include "dexplan/sdk/task.h"
#include "dexplan/sdk/termination.h"
#include "dexplan/sdk/world.h"
#include "dexplan/modes/contact_modes.h"
#include "dexplan/search/checks.h"
#include "dexplan/search/rrt.h"

namespace dexplan::search_test {

inline Pose At(double x, double y, double z) { return Pose(Vector3(x, y, z), Eigen::Quaterniond::Identity()); }

/// The six face centres of the unit cube (object frame, normals into the cube): +x, -x, +y, -y, +z, -z.
inline std::vector<ContactPoint> FaceCentres() {
  std::vector<ContactPoint> points;
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {1.0, -1.0}) {
      Vector3 p = Vector3::Zero();
      p[axis] = 0.5 * sign;
      points.emplace_back(p, -p.normalized());
    }
  }
  return points;
}
enum Face { kPlusX = 0, kMinusX = 1, kPlusY = 2, kMinusY = 3, kTop = 4, kBottom = 5 };

/// A unit cube (centred on its frame) above a floor occupying z < 0. Its environment contacts are the corners
/// within 0.02 of the floor; a sphere collides with the environment when it reaches below z = 0.
class CubeOnFloor : public WorldView {
 public:
  explicit CubeOnFloor(std::vector<ContactPoint> surface_points = FaceCentres()) : points_(std::move(surface_points)) {}

  bool ShapeCollidesWithEnvironment(const Shape& shape, const Pose& pose) const override {
    return pose.position.z() - shape.size.x() < 0.0;
  }
  bool ShapeCollidesWithObject(const Shape&, const Pose&, const Pose&) const override { return false; }
  double DistanceToEnvironment(const Shape& shape, const Pose& pose) const override {
    return pose.position.z() - shape.size.x();
  }
  std::vector<ContactPoint> EnvironmentContacts(const Pose& pose) const override {
    std::vector<ContactPoint> out;
    const Vector3 normal = pose.Rotation().transpose() * Vector3::UnitZ();
    for (double x : {-0.5, 0.5}) {
      for (double y : {-0.5, 0.5}) {
        for (double z : {-0.5, 0.5}) {
          const Vector3 p(x, y, z);
          const double gap = pose.TransformPoint(p).z();
          if (gap < 0.02) out.emplace_back(p, normal, gap);
        }
      }
    }
    return out;
  }
  const std::vector<ContactPoint>& ObjectSurfacePoints() const override { return points_; }
  Vector3 ObjectCenter() const override { return Vector3::Zero(); }

 private:
  std::vector<ContactPoint> points_;
};

/// Point fingertips that can be anywhere `reach` allows (a finger and the world position of its contact), and
/// that collide with the environment when a ball of `radius` at the contact does.
class Fingertips : public Robot {
 public:
  using Reach = std::function<bool(int finger, const Vector3& world_point)>;
  explicit Fingertips(int fingers, Reach reach = {}, double radius = 0.05)
      : fingers_(fingers), reach_(std::move(reach)), radius_(radius) {
    Configure(Config());
  }

 protected:
  int DoNumFingers() const override { return fingers_; }
  int DoNumJoints() const override { return 3 * fingers_; }
  ContactModel DoFingerContactModel(int) const override { return ContactModel::kPoint; }
  std::vector<ContactPoint> DoPointContacts(const RobotContacts& contacts, const Pose&) const override {
    std::vector<ContactPoint> points;
    for (const auto& f : contacts.fingers) {
      if (f) points.push_back(*f);
    }
    return points;
  }
  std::optional<VectorX> DoInverseKinematics(const RobotContacts& contacts, const Pose& pose) const override {
    if (!DoIsReachable(contacts, pose)) return std::nullopt;
    VectorX q = VectorX::Zero(3 * fingers_);
    for (int i = 0; i < fingers_; ++i) {
      const auto& f = contacts.fingers[static_cast<std::size_t>(i)];
      if (f) q.segment<3>(3 * i) = pose.TransformPoint(f->position);
    }
    return q;
  }
  std::vector<Vector3> DoForwardKinematics(const VectorX& joints) const override {
    std::vector<Vector3> tips;
    for (int i = 0; i < fingers_; ++i) tips.push_back(joints.segment<3>(3 * i));
    return tips;
  }
  bool DoIsReachable(const RobotContacts& contacts, const Pose& pose) const override {
    for (int i = 0; i < fingers_; ++i) {
      const auto& f = contacts.fingers[static_cast<std::size_t>(i)];
      if (f && reach_ && !reach_(i, pose.TransformPoint(f->position))) return false;
    }
    return true;
  }
  bool DoInCollision(const RobotContacts& contacts, const Pose& pose, const WorldView& world) const override {
    for (const auto& f : contacts.fingers) {
      if (f && world.SphereCollidesWithEnvironment(pose.TransformPoint(f->position), radius_)) return true;
    }
    return false;
  }

 private:
  int fingers_;
  Reach reach_;
  double radius_;
};

/// A kinematic stand-in for the mechanics: the object holds still when something touches it (the environment
/// or a finger); it moves only with a finger on it and, with `push_only`, only when some finger pushes it: its
/// normal (into the object) makes an angle of at most acos(push_cos) with the object's linear velocity. Counts
/// its calls.
class FingerMechanics : public Mechanics {
 public:
  explicit FingerMechanics(bool push_only = false, double push_cos = 0.5) : push_only_(push_only), push_cos_(push_cos) {
    Configure(Config());
  }

  /// The verdict this model gives a moving step, for the tests to recompute.
  bool Pushes(const Twist& body_twist, const std::vector<ContactPoint>& robot_contacts) const {
    const Vector3 v = body_twist.head<3>();
    for (const auto& c : robot_contacts) {
      if (c.normal.dot(v) >= push_cos_ * v.norm()) return true;
    }
    return false;
  }

  mutable int calls = 0;

 protected:
  MechanicsResult DoCheckStep(const MechanicsQuery& q, const ObjectProperties&) const override {
    ++calls;
    MechanicsResult r;
    r.resulting_twist = q.object_twist;
    if (q.object_twist.norm() < 1e-12) {
      r.feasible = !q.environment_contacts.empty() || !q.robot_contacts.empty();
    } else if (push_only_) {
      r.feasible = Pushes(q.object_twist, q.robot_contacts);
    } else {
      r.feasible = !q.robot_contacts.empty();
    }
    return r;
  }

 private:
  bool push_only_;
  double push_cos_;
};

/// A task whose rewards and priors the tests set: Level-1 reward `level1_reward` for every plan, Level-2 reward
/// 1 / (number of placements) (fewer relocations are better), the mode prior `mode_prior` where it has one entry
/// per mode (else uniform), uniform relocation-timestep weights, value estimate 0.1 for a node Level 2 got past,
/// and lambda 1 once a positive reward was found.
class ScriptedTask : public Task {
 public:
  ScriptedTask() { Configure(Config()); }

  double level1_reward = 0.5;
  std::vector<double> mode_prior;
  /// Every PathSummary Level1Features saw.
  mutable std::vector<PathSummary> level1_paths;
  /// When positive: ModeProbabilities cancels `to_cancel` on its call number `cancel_after_mode_queries`.
  int cancel_after_mode_queries = -1;
  Deadline to_cancel = Deadline::Never();
  mutable int mode_queries = 0;

 protected:
  Features DoLevel1Features(const PathSummary& p) const override {
    level1_paths.push_back(p);
    return {{"states", static_cast<double>(p.object_poses.size())},
            {"placements", static_cast<double>(p.robot_path.size())}};
  }
  double DoLevel1Reward(const Features&) const override { return level1_reward; }
  Features DoLevel2Features(const PathSummary& p) const override {
    return {{"placements", static_cast<double>(p.robot_path.size())}};
  }
  double DoLevel2Reward(const Features& f) const override { return 1.0 / std::max(1.0, FeatureValue(f, "placements")); }
  std::vector<double> DoModeProbabilities(int n, int) const override {
    if (++mode_queries == cancel_after_mode_queries) to_cancel.Cancel();
    if (static_cast<int>(mode_prior.size()) == n) return mode_prior;
    return std::vector<double>(static_cast<std::size_t>(n), 1.0 / n);
  }
  std::vector<double> DoRelocationTimestepWeights(int current, int last_feasible) const override {
    return std::vector<double>(static_cast<std::size_t>(last_feasible + 1 - current), 1.0);
  }
  double DoLevel1ValueEstimate(bool passed) const override { return passed ? 0.1 : 0.0; }
  double DoValueEstimateWeight(bool found) const override { return found ? 1.0 : 0.0; }
};

/// A world, the three doubles and the checker over them, kept together (the checker holds references).
struct Doubles {
  explicit Doubles(int fingers = 1, Fingertips::Reach reach = {}, bool push_only = false, double push_cos = 0.5,
                   std::vector<ContactPoint> surface_points = FaceCentres())
      : world(std::move(surface_points)), robot(fingers, std::move(reach)), mechanics(push_only, push_cos),
        checker(world, ObjectProperties{}, robot, mechanics, task) {}
  CubeOnFloor world;
  Fingertips robot;
  FingerMechanics mechanics;
  ScriptedTask task;
  FeasibilityChecker checker;
};

inline bool SamePose(const Pose& a, const Pose& b, double tolerance = 1e-9) {
  return (a.position - b.position).norm() <= tolerance && a.orientation.angularDistance(b.orientation) <= tolerance;
}

/// Every node of the tree is well formed: its parent exists and comes before it, its edge runs from the parent's
/// pose to its own with one placement per step and the environment contacts of every pose, it left the parent in
/// one of the parent's CS modes, and every step of the edge passes the feasibility check exactly as Level 2 and
/// the verifier derive it (the twist between the step's poses, in the mode of that motion) with the placement the
/// edge recorded for it; the node's placement is the one that held the last step and still holds at its pose.
inline void ExpectTreeWellFormed(ContactRrt& rrt, const FeasibilityChecker& checker) {
  ASSERT_GE(rrt.size(), 1);
  EXPECT_EQ(rrt.node(0).parent, -1);
  EXPECT_TRUE(rrt.node(0).edge_path.empty());
  for (int i = 1; i < rrt.size(); ++i) {
    SCOPED_TRACE("RRT node " + std::to_string(i));
    const RrtNode& n = rrt.node(i);
    ASSERT_GE(n.parent, 0);
    ASSERT_LT(n.parent, i);
    const RrtNode& parent = rrt.node(n.parent);
    ASSERT_GE(n.edge_path.size(), 2u);
    ASSERT_EQ(n.edge_placements.size() + 1, n.edge_path.size());
    ASSERT_EQ(n.edge_contacts.size(), n.edge_path.size());
    EXPECT_TRUE(SamePose(n.edge_path.front(), parent.pose));
    EXPECT_TRUE(SamePose(n.edge_path.back(), n.pose));
    EXPECT_EQ(n.edge_contacts.back().size(), n.contacts.size());
    EXPECT_GE(n.edge_cs_index, 0);
    EXPECT_LT(n.edge_cs_index, static_cast<int>(rrt.Modes(n.parent).size()));
    EXPECT_EQ(n.placement, n.edge_placements.back());
    EXPECT_TRUE(checker.RobotHolds(n.pose, n.placement));
    for (std::size_t j = 0; j + 1 < n.edge_path.size(); ++j) {
      const Twist twist = BodyTwistTowards(n.edge_path[j], n.edge_path[j + 1]);
      const ContactMode mode = ModeOfVelocity(n.edge_contacts[j], twist);
      EXPECT_TRUE(checker.StepFeasible(n.edge_path[j], twist, n.edge_contacts[j], mode, n.edge_placements[j]))
          << "step " << j << " of " << n.edge_path.size() - 1 << " with placement " << PlacementKey(n.edge_placements[j]);
    }
  }
}

}  // namespace dexplan::search_test
