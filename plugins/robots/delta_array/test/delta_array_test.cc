// delta_array through the real loader: delta kinematics, cylinder workspaces, world-frame spacing, force models,
// collision, reachable surface points, the relocation planner, the joint-trajectory export and the visual geometry.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <dexplan/sdk/plugin_library.h>
#include <dexplan/sdk/random.h>
#include <dexplan/sdk/robot.h>

#include "robot_test_support.h"

namespace dexplan {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Sphere-only world: a table whose top is at z = table_top, axis-aligned environment boxes, and a box object.
class BoxWorld : public WorldView {
 public:
  BoxWorld(const Vector3& object_size, double table_top) : half_(0.5 * object_size), table_top_(table_top) {
    // Surface points on a grid over every face, normals into the object.
    for (int axis = 0; axis < 3; ++axis) {
      for (const double side : {-1.0, 1.0}) {
        const int u = (axis + 1) % 3;
        const int v = (axis + 2) % 3;
        for (int i = 0; i <= 20; ++i) {
          for (int j = 0; j <= 4; ++j) {
            Vector3 p;
            p[axis] = side * half_[axis];
            p[u] = half_[u] * (-1.0 + 2.0 * i / 20.0);
            p[v] = half_[v] * (-1.0 + 2.0 * j / 4.0);
            Vector3 n = Vector3::Zero();
            n[axis] = -side;
            points_.emplace_back(p, n);
          }
        }
      }
    }
  }
  void AddObstacle(const Vector3& lower, const Vector3& upper) { obstacles_.push_back({lower, upper}); }

  bool ShapeCollidesWithEnvironment(const Shape& shape, const Pose& pose) const override {
    const double r = shape.size.x();
    const Vector3& c = pose.position;
    if (c.z() - r < table_top_) return true;
    for (const auto& [lower, upper] : obstacles_) {
      if ((c - c.cwiseMax(lower).cwiseMin(upper)).norm() < r) return true;
    }
    return false;
  }
  bool ShapeCollidesWithObject(const Shape& shape, const Pose& pose, const Pose& object_pose) const override {
    return SphereObjectDistance(pose.position, object_pose) < shape.size.x();
  }
  double DistanceToEnvironment(const Shape& shape, const Pose& pose) const override {
    return pose.position.z() - shape.size.x() - table_top_;
  }
  std::vector<ContactPoint> EnvironmentContacts(const Pose&) const override { return {}; }
  const std::vector<ContactPoint>& ObjectSurfacePoints() const override { return points_; }
  Vector3 ObjectCenter() const override { return Vector3::Zero(); }

  double SphereObjectDistance(const Vector3& center, const Pose& object_pose) const {
    const Vector3 local = object_pose.Inverse().TransformPoint(center);
    return (local - local.cwiseMax(-half_).cwiseMin(half_)).norm();
  }
  double table_top() const { return table_top_; }

 private:
  Vector3 half_;
  double table_top_;
  std::vector<std::pair<Vector3, Vector3>> obstacles_;
  std::vector<ContactPoint> points_;
};

using robot_test::FloorWorld;
using robot_test::With;

PluginPtr<Robot> Make(const Config& config) { return robot_test::Make("delta_array", config); }

Config Locations(const std::vector<Vector3>& bases) {
  std::vector<Eigen::VectorXd> list;
  for (const auto& b : bases) list.emplace_back(b);
  return Config::VectorList(list);
}

// The contact at a world point with a world normal (into the object), in the object frame.
ContactPoint ContactAt(const Pose& object_pose, const Vector3& point, const Vector3& normal) {
  const Pose inverse = object_pose.Inverse();
  return ContactPoint(inverse.TransformPoint(point), inverse.RotateVector(normal).normalized());
}

// ../shared/hidex-tasks/delta_array_tasks/planar_reorient: five robots, a 20 x 2.5 x 2.5 box on a table.
const std::vector<Vector3> kPlanarBases = {{4.3301, -3.75, 0},  {4.3301, -7.5, 0}, {4.3301, -11.25, 0},
                                           {8.6602, -5.915, 0}, {8.6602, -9.665, 0}};
const Vector3 kBoxSize(20, 2.5, 2.5);
constexpr double kTableTop = 0.0001;
constexpr double kFingerRadius = 0.75;
constexpr double kWorkspaceRadius = 2.4;
constexpr double kWorkspaceHeight = 6.0;

Config PlanarConfig() {
  return With({{"locations", Locations(kPlanarBases)},
               {"finger_radius", Config::Double(kFingerRadius)},
               {"workspace_radius", Config::Double(kWorkspaceRadius)},
               {"workspace_height", Config::Double(kWorkspaceHeight)},
               {"contact", Config::String("patch")}});
}

Pose PlanarPose() {
  return Pose(Vector3(6.06214, -7.616, 1.25), Eigen::Quaterniond(0.7071, 0, 0, 0.7071).normalized());
}

// The box's faces towards the robots, world frame: x = 4.81214 (facing -x) and x = 7.31214 (facing +x).
constexpr double kWestFace = 6.06214 - 1.25;
constexpr double kEastFace = 6.06214 + 1.25;

bool InCylinder(const Vector3& base, const Vector3& p, double tol) {
  return (p - base).head<2>().norm() <= kWorkspaceRadius + tol && p.z() >= base.z() - tol &&
         p.z() <= base.z() + kWorkspaceHeight + tol;
}

// Checks a relocation path independently of the planner: every point of `robot`'s polyline (sampled finely) is in
// its workspace, keeps the fingertip sphere off the table and the object (except on the first and last segments
// when they touch a contact), and keeps min_spacing from `others`.
void ExpectClearPath(const std::vector<Vector3>& path, const Vector3& base, const BoxWorld& world,
                     const Pose& object_pose, const std::vector<Vector3>& others, bool leaves_contact,
                     bool arrives_at_contact) {
  ASSERT_GE(path.size(), 2u);
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const bool may_touch = (k == 0 && leaves_contact) || (k + 2 == path.size() && arrives_at_contact);
    const int pieces = std::max(1, static_cast<int>(std::ceil((path[k + 1] - path[k]).norm() / 0.05)));
    for (int j = 0; j <= pieces; ++j) {
      const Vector3 p = path[k] + (static_cast<double>(j) / pieces) * (path[k + 1] - path[k]);
      EXPECT_TRUE(InCylinder(base, p, 1e-6)) << "segment " << k << " leaves the workspace at " << p.transpose();
      EXPECT_GE(p.z() - kFingerRadius, world.table_top()) << "segment " << k << " hits the table at " << p.transpose();
      if (!may_touch) {
        EXPECT_GE(world.SphereObjectDistance(p, object_pose), kFingerRadius - 1e-6)
            << "segment " << k << " runs into the object at " << p.transpose();
      }
      for (const Vector3& o : others) {
        EXPECT_GE((p - o).head<2>().norm(), 3 * kFingerRadius - 1e-6)
            << "segment " << k << " comes too close to a fingertip at " << o.transpose();
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------------------------

TEST(DeltaArray, InverseAndForwardKinematicsRoundTripInEveryWorkspace) {
  const std::vector<Vector3> bases = {{0, 0, 0}, {7.5, -2, 1.5}, {-3, 9, -4}};
  const double base_radius = 6.5, effector_radius = 1.5, link = 9.0, offset = -1.25;
  auto robot = Make(With({{"locations", Locations(bases)},
                          {"base_radius", Config::Double(base_radius)},
                          {"effector_radius", Config::Double(effector_radius)},
                          {"link_length", Config::Double(link)},
                          {"tip_offset", Config::Double(offset)}}));
  ASSERT_EQ(robot->NumFingers(), 3);
  ASSERT_EQ(robot->NumJoints(), 9);
  const Pose object_pose(Vector3(0.3, -0.2, 1.0),
                         Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Vector3(1, 2, 3).normalized())));
  Rng rng(7);
  for (std::size_t i = 0; i < bases.size(); ++i) {
    for (int sample = 0; sample < 200; ++sample) {
      const double r = kWorkspaceRadius * std::sqrt(rng.Uniform01());
      const double a = rng.Uniform(-kPi, kPi);
      const Vector3 p = bases[i] + Vector3(r * std::cos(a), r * std::sin(a), rng.Uniform(0, kWorkspaceHeight));
      RobotContacts contacts(bases.size());
      contacts.fingers[i] = ContactAt(object_pose, p, Vector3::UnitZ());
      const auto q = robot->InverseKinematics(contacts, object_pose);
      ASSERT_TRUE(q.has_value()) << "robot " << i << " cannot reach " << p.transpose();
      const auto tips = robot->ForwardKinematics(*q);
      EXPECT_LE((tips[i] - p).norm(), 1e-9 * (1 + p.norm())) << "robot " << i << " at " << p.transpose();
      for (std::size_t j = 0; j < bases.size(); ++j) {
        if (j == i) continue;  // the others rest at the top centre of their workspaces
        EXPECT_LE((tips[j] - (bases[j] + Vector3(0, 0, kWorkspaceHeight))).norm(), 1e-9 * (1 + bases[j].norm()));
      }
      // The linkage itself: each rod joins its carriage (above) to the effector and has the link length.
      for (int rail = 0; rail < 3; ++rail) {
        const double angle = kPi / 2 + 2 * kPi * rail / 3;
        const Vector3 direction(std::cos(angle), std::sin(angle), 0);
        const double h = (*q)[3 * static_cast<int>(i) + rail];
        EXPECT_GE(h, 0.0);
        EXPECT_LE(h, 30.0);
        const Vector3 carriage = bases[i] + base_radius * direction + Vector3(0, 0, h);
        const Vector3 joint = p - Vector3(0, 0, offset) + effector_radius * direction;
        EXPECT_NEAR((carriage - joint).norm(), link, 1e-9);
        EXPECT_GT(carriage.z(), joint.z());
      }
    }
  }
}

// The two ends of a cylinder's axis, world frame.
std::pair<Vector3, Vector3> Ends(const VisualElement& e) {
  const Vector3 half = 0.5 * e.shape.size.z() * e.pose.RotateVector(Vector3::UnitZ());
  return {e.pose.position - half, e.pose.position + half};
}

TEST(DeltaArray, VisualGeometryDrawsEachRobotsLinkage) {
  const std::vector<Vector3> bases = {{0, 0, 0}, {7.5, -2, 1.5}};
  const double base_radius = 6.5, effector_radius = 1.5, link = 9.0, offset = -1.25;
  auto robot = Make(With({{"locations", Locations(bases)},
                          {"base_radius", Config::Double(base_radius)},
                          {"effector_radius", Config::Double(effector_radius)},
                          {"link_length", Config::Double(link)},
                          {"tip_offset", Config::Double(offset)},
                          {"actuator_range", Config::Vector(Eigen::Vector2d(0.5, 25))}}));
  ASSERT_TRUE(robot->GetCapabilities().visual_geometry);
  const Pose object_pose(Vector3(0.3, -0.2, 1.0), Eigen::Quaterniond::Identity());
  std::vector<std::string> first;
  for (const Vector3& target : {Vector3(0.5, -0.4, 2.0), Vector3(-1.2, 0.8, 4.5)}) {
    RobotContacts contacts(2);
    contacts.fingers[0] = ContactAt(object_pose, target, Vector3::UnitZ());
    const auto q = robot->InverseKinematics(contacts, object_pose);
    ASSERT_TRUE(q.has_value());
    const auto tips = robot->ForwardKinematics(*q);
    const auto elements = robot->VisualGeometry(*q);
    std::vector<std::string> names;
    for (const auto& e : elements) names.push_back(e.link);
    if (first.empty()) first = names;
    EXPECT_EQ(names, first) << "the same elements, in the same order, for any joints";
    auto find = [&](const std::string& wanted) -> const VisualElement& {
      const auto it = std::find_if(elements.begin(), elements.end(), [&](const VisualElement& e) { return e.link == wanted; });
      EXPECT_NE(it, elements.end()) << wanted;
      return it == elements.end() ? elements.front() : *it;
    };
    for (std::size_t i = 0; i < bases.size(); ++i) {
      const std::string name = "robot" + std::to_string(i);
      const Vector3 effector = tips[i] - Vector3(0, 0, offset);
      for (const auto& e : elements) {
        if (e.link.rfind(name + "_", 0) == 0) {
          EXPECT_EQ(e.finger, static_cast<int>(i)) << e.link;
        }
      }
      const VisualElement& base = find(name + "_base");
      EXPECT_NEAR(Ends(base).second.z(), bases[i].z(), 1e-12);
      EXPECT_LT((Ends(base).second - bases[i]).norm(), 1e-12);
      for (int j = 0; j < 3; ++j) {
        const std::string leg = name + "_" + std::to_string(j);
        const double angle = kPi / 2 + 2 * kPi * j / 3;
        const Vector3 out(std::cos(angle), std::sin(angle), 0);
        const double h = (*q)[3 * static_cast<int>(i) + j];
        // The rail spans the actuator range at the base radius; the carriage sits on it at its height.
        const auto [rail_low, rail_high] = Ends(find(leg + "_rail"));
        EXPECT_LT((rail_low - (bases[i] + base_radius * out + Vector3(0, 0, 0.5))).norm(), 1e-9);
        EXPECT_LT((rail_high - (bases[i] + base_radius * out + Vector3(0, 0, 25))).norm(), 1e-9);
        const Vector3 carriage = bases[i] + base_radius * out + Vector3(0, 0, h);
        EXPECT_LT((find(leg + "_carriage").pose.position - carriage).norm(), 1e-9);
        // The rod runs from the carriage to its joint on the effector and has the link length.
        const auto [rod_top, rod_bottom] = Ends(find(leg + "_rod"));
        EXPECT_LT((rod_top - carriage).norm(), 1e-9);
        EXPECT_LT((rod_bottom - (effector + effector_radius * out)).norm(), 1e-9);
        EXPECT_NEAR((rod_top - rod_bottom).norm(), link, 1e-9);
      }
      EXPECT_LT((find(name + "_effector").pose.position - effector).norm(), 1e-9);
      const auto [stem_top, stem_tip] = Ends(find(name + "_stem"));
      EXPECT_LT((stem_top - effector).norm(), 1e-9);
      EXPECT_LT((stem_tip - tips[i]).norm(), 1e-9) << "the stem ends at the fingertip ForwardKinematics gives";
      const VisualElement& workspace = find(name + "_workspace");
      EXPECT_NEAR(workspace.shape.size.x(), kWorkspaceRadius, 1e-12);
      EXPECT_NEAR(workspace.shape.size.z(), kWorkspaceHeight, 1e-12);
      EXPECT_LT((Ends(workspace).first - bases[i]).norm(), 1e-9);
      EXPECT_LT(workspace.opacity, 0.2) << "the workspace is faint";
    }
  }
  // Carriage heights that do not assemble leave the base, rails and workspace.
  const auto apart = robot->VisualGeometry((VectorX(6) << 0, 0, 24, 14, 14, 14).finished());
  EXPECT_EQ(std::count_if(apart.begin(), apart.end(), [](const VisualElement& e) { return e.finger == 0; }), 5);
  EXPECT_THROW(robot->VisualGeometry(VectorX::Zero(5)), ContractError);
  auto plain = Make(Config());
  const auto tip_free = plain->VisualGeometry(*plain->InverseKinematics(RobotContacts(1), Pose()));
  EXPECT_TRUE(std::none_of(tip_free.begin(), tip_free.end(), [](const VisualElement& e) { return e.link == "robot0_stem"; }))
      << "no stem without a tip offset";
}

TEST(DeltaArray, WorkspaceIsACylinderAboveEachBase) {
  const Vector3 base(1, 2, 0.5);
  auto robot = Make(With({{"locations", Locations({base})}}));
  const double eps = 1e-6;
  const Vector3 diagonal = Vector3(1, -1, 0).normalized();
  struct Case {
    Vector3 point;
    bool reachable;
  };
  const std::vector<Case> cases = {
      {base + Vector3(0, 0, 3), true},
      {base + Vector3(kWorkspaceRadius - eps, 0, 3), true},
      {base + Vector3(kWorkspaceRadius + eps, 0, 3), false},
      {base + (kWorkspaceRadius - eps) * diagonal + Vector3(0, 0, 1), true},
      {base + (kWorkspaceRadius + eps) * diagonal + Vector3(0, 0, 1), false},
      {base + Vector3(0, 0.5, eps), true},
      {base + Vector3(0, 0.5, -eps), false},
      {base + Vector3(0, 0.5, kWorkspaceHeight - eps), true},
      {base + Vector3(0, 0.5, kWorkspaceHeight + eps), false},
      {Vector3(1, 2, 3), true},
  };
  std::vector<ContactPoint> surface;
  for (const auto& c : cases) surface.emplace_back(c.point, -Vector3::UnitX());
  std::vector<int> expected;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    RobotContacts contacts(1);
    contacts.fingers[0] = surface[k];
    EXPECT_EQ(robot->IsReachable(contacts, Pose()), cases[k].reachable) << "case " << k;
    EXPECT_EQ(robot->InverseKinematics(contacts, Pose()).has_value(), cases[k].reachable) << "case " << k;
    if (cases[k].reachable) expected.push_back(static_cast<int>(k));
  }
  EXPECT_EQ(robot->ReachableSurfacePoints(0, Pose(), surface), expected);
}

TEST(DeltaArray, InverseKinematicsLimitsReachInsideTheCylinder) {
  // Rods of 7.3 are shorter than the 7.4 from a virtual rail to the far edge of the cylinder.
  auto robot = Make(With({{"link_length", Config::Double(7.3)}}));
  RobotContacts contacts(1);
  contacts.fingers[0] = ContactPoint(Vector3(0, -2.39, 3), Vector3::UnitY());  // opposite the rail at 90 degrees
  EXPECT_FALSE(robot->IsReachable(contacts, Pose()));
  EXPECT_FALSE(robot->InverseKinematics(contacts, Pose()).has_value());
  contacts.fingers[0] = ContactPoint(Vector3(0, 2.39, 3), -Vector3::UnitY());  // next to that rail
  EXPECT_TRUE(robot->IsReachable(contacts, Pose()));
  const std::vector<ContactPoint> surface = {ContactPoint(Vector3(0, -2.39, 3), Vector3::UnitY()),
                                             ContactPoint(Vector3(0, 2.39, 3), -Vector3::UnitY())};
  EXPECT_EQ(robot->ReachableSurfacePoints(0, Pose(), surface), std::vector<int>{1});
}

TEST(DeltaArray, SpacingIsMeasuredInTheWorldFrame) {
  const std::vector<Vector3> bases = {{0, 0, 0}, {0, -2.5, 0}};
  auto robot = Make(With({{"locations", Locations(bases)}}));  // finger radius 0.75: spacing 2.25
  // Turned a quarter turn about x: object z is world -y, so object-frame and world-frame xy distances differ.
  const Pose pose(Vector3(0.3, -1.2, 2.0), Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Vector3::UnitX())));
  auto contacts = [&](const Vector3& a, const Vector3& b) {
    RobotContacts c(2);
    c.fingers[0] = ContactAt(pose, a, Vector3::UnitZ());
    c.fingers[1] = ContactAt(pose, b, Vector3::UnitZ());
    return c;
  };
  // 2.8 apart in world xy, 0 apart in object xy.
  const RobotContacts apart = contacts(Vector3(0, 0.2, 2), Vector3(0, -2.6, 2));
  EXPECT_LT((apart.fingers[0]->position - apart.fingers[1]->position).head<2>().norm(), 1e-9);
  EXPECT_TRUE(robot->IsReachable(apart, pose));
  EXPECT_TRUE(robot->InverseKinematics(apart, pose).has_value());
  // 0.5 apart in world xy (one above the other), 3 apart in object xy.
  const RobotContacts stacked = contacts(Vector3(0, -1.0, 1), Vector3(0, -1.5, 4));
  EXPECT_GT((stacked.fingers[0]->position - stacked.fingers[1]->position).head<2>().norm(), 2.9);
  EXPECT_FALSE(robot->IsReachable(stacked, pose));
  EXPECT_FALSE(robot->InverseKinematics(stacked, pose).has_value());
  // One finger alone is always fine.
  RobotContacts one = stacked;
  one.fingers[1].reset();
  EXPECT_TRUE(robot->IsReachable(one, pose));

  // The default spacing follows the finger radius (3 radii); an explicit one replaces it.
  auto small = Make(With({{"locations", Locations(bases)}, {"finger_radius", Config::Double(0.5)}}));
  EXPECT_TRUE(small->IsReachable(contacts(Vector3(0, -0.3, 1), Vector3(0, -1.9, 1)), pose));   // 1.6 >= 1.5
  EXPECT_FALSE(small->IsReachable(contacts(Vector3(0, -0.3, 1), Vector3(0, -1.7, 1)), pose));  // 1.4 < 1.5
  auto loose = Make(With({{"locations", Locations(bases)}, {"min_spacing", Config::Double(0.4)}}));
  EXPECT_TRUE(loose->IsReachable(stacked, pose));
}

TEST(DeltaArray, PatchAndPointForceModels) {
  auto patch = Make(With({{"locations", Locations({{0, 0, 0}, {5, 0, 0}})}, {"finger_radius", Config::Double(0.6)}}));
  RobotContacts contacts(2);
  contacts.fingers[1] = ContactPoint(Vector3(0.5, 0, 0), Vector3(-1, 0, 0));
  EXPECT_EQ(patch->FingerContactModel(0), ContactModel::kPatch);
  const auto points = patch->PointContacts(contacts, Pose());
  ASSERT_EQ(points.size(), 3u);
  for (const auto& p : points) {
    EXPECT_NEAR((p.position - contacts.fingers[1]->position).norm(), 0.6, 1e-12);
    EXPECT_NEAR(p.position.x(), 0.5, 1e-12);  // in the plane through the contact, perpendicular to the normal
    EXPECT_EQ(p.normal, Vector3(-1, 0, 0));
  }
  auto point = Make(With({{"contact", Config::String("point")}}));
  RobotContacts one(1);
  one.fingers[0] = contacts.fingers[1];
  EXPECT_EQ(point->FingerContactModel(0), ContactModel::kPoint);
  const auto single = point->PointContacts(one, Pose());
  ASSERT_EQ(single.size(), 1u);
  EXPECT_EQ(single[0].position, one.fingers[0]->position);
  EXPECT_TRUE(point->PointContacts(RobotContacts(1), Pose()).empty());
}

TEST(DeltaArray, FingertipSpheresCollideWithTheFloor) {
  auto robot = Make(With({{"locations", Locations({{0, 0, 0}, {5, 0, 0}})}}));
  const FloorWorld floor;
  RobotContacts contacts(2);
  contacts.fingers[0] = ContactPoint(Vector3(0, 0, 0.8), Vector3::UnitX());  // the sphere is 0.05 above the floor
  EXPECT_FALSE(robot->InCollision(contacts, Pose(), floor));
  contacts.fingers[1] = ContactPoint(Vector3(5, 0, 0.7), Vector3::UnitX());  // 0.05 into it
  EXPECT_TRUE(robot->InCollision(contacts, Pose(), floor));
  // The object pose moves the contacts: lifted by 0.1, both are clear.
  EXPECT_FALSE(robot->InCollision(contacts, Pose(Vector3(0, 0, 0.1), Eigen::Quaterniond::Identity()), floor));
  EXPECT_FALSE(robot->InCollision(RobotContacts(2), Pose(), floor));
}

TEST(DeltaArray, ReachableSurfacePointsOfAnArrayOf64) {
  std::vector<Vector3> bases;
  for (int column = 0; column < 8; ++column) {
    for (int row = 0; row < 8; ++row) {
      bases.emplace_back(4.3301 * column, -3.75 * row - (column % 2 ? 1.875 : 0.0), 0.0);
    }
  }
  auto robot = Make(With({{"locations", Locations(bases)}}));
  ASSERT_EQ(robot->NumFingers(), 64);
  const BoxWorld box(kBoxSize, kTableTop);
  const auto& surface = box.ObjectSurfacePoints();
  const Pose pose(Vector3(15, -13, 1.25), Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Vector3::UnitZ())));
  std::size_t total = 0;
  int without = 0;
  for (int f = 0; f < 64; ++f) {
    const auto reachable = robot->ReachableSurfacePoints(f, pose, surface);
    total += reachable.size();
    without += reachable.empty() ? 1 : 0;
    std::vector<int> expected;
    for (std::size_t i = 0; i < surface.size(); ++i) {
      const Vector3 p = pose.TransformPoint(surface[i].position);
      if (InCylinder(bases[static_cast<std::size_t>(f)], p, 0.0)) expected.push_back(static_cast<int>(i));
      RobotContacts single(64);
      single.fingers[static_cast<std::size_t>(f)] = surface[i];
      const bool listed = std::find(reachable.begin(), reachable.end(), static_cast<int>(i)) != reachable.end();
      EXPECT_EQ(robot->IsReachable(single, pose), listed) << "finger " << f << ", point " << i;
    }
    EXPECT_EQ(reachable, expected) << "finger " << f;
  }
  EXPECT_GT(total, 0u);
  EXPECT_GT(without, 0);  // most of the array is nowhere near the box
}

// The planar_reorient setup with robots 0, 1 and 3 on the box.
struct PlanarScene {
  PlanarScene() : world(kBoxSize, kTableTop), pose(PlanarPose()), from(5) {
    from.fingers[0] = ContactAt(pose, Vector3(kWestFace, -2.9, 1.4), Vector3::UnitX());
    from.fingers[1] = ContactAt(pose, Vector3(kWestFace, -7.3, 1.3), Vector3::UnitX());
    from.fingers[3] = ContactAt(pose, Vector3(kEastFace, -5.9, 1.3), -Vector3::UnitX());
  }
  Vector3 Tip(const RobotContacts& contacts, int finger) const {
    return pose.TransformPoint(contacts.fingers[static_cast<std::size_t>(finger)]->position);
  }
  BoxWorld world;
  Pose pose;
  RobotContacts from;
};

TEST(DeltaArray, RelocationGoesOutAroundTheEdgeAndIn) {
  auto robot = Make(PlanarConfig());
  const PlanarScene scene;
  RelocationRequest request{scene.pose, scene.from, scene.from};
  request.to.fingers[0] = ContactAt(scene.pose, Vector3(kWestFace, -4.6, 1.2), Vector3::UnitX());
  ASSERT_TRUE(robot->IsReachable(request.from, scene.pose));
  ASSERT_TRUE(robot->IsReachable(request.to, scene.pose));
  ASSERT_FALSE(robot->InCollision(request.to, scene.pose, scene.world));

  const RelocationPath path = robot->PlanRelocation(request, scene.world, Deadline::Never());
  ASSERT_TRUE(path.found()) << path.failure;
  ASSERT_EQ(path.fingertip_waypoints.size(), 5u);
  for (int f : {1, 2, 3, 4}) EXPECT_TRUE(path.fingertip_waypoints[static_cast<std::size_t>(f)].empty());
  const auto& tip = path.fingertip_waypoints[0];
  ASSERT_GE(tip.size(), 5u);
  EXPECT_LE((tip.front() - scene.Tip(request.from, 0)).norm(), 1e-9);
  EXPECT_LE((tip.back() - scene.Tip(request.to, 0)).norm(), 1e-9);
  // Out along the normal (into the object is +x) by two finger radii, and in the same way.
  EXPECT_LE((tip[1] - (tip.front() - Vector3(2 * kFingerRadius, 0, 0))).norm(), 1e-9);
  EXPECT_LE((tip[tip.size() - 2] - (tip.back() - Vector3(2 * kFingerRadius, 0, 0))).norm(), 1e-9);
  // Around the edge: it reaches the workspace's edge circle, on the side away from the box.
  const Vector3& base = kPlanarBases[0];
  double widest = 0.0;
  for (const auto& p : tip) widest = std::max(widest, (p - base).head<2>().norm());
  EXPECT_NEAR(widest, kWorkspaceRadius, 1e-9);
  for (const auto& p : tip) EXPECT_LE(p.x(), kWestFace + 1e-9);
  ExpectClearPath(tip, base, scene.world, scene.pose, {scene.Tip(scene.from, 1), scene.Tip(scene.from, 3)}, true,
                  true);

  // One joint row per waypoint: the moving robot on its path, the others on their contacts or at rest.
  ASSERT_EQ(path.joint_waypoints.size(), tip.size());
  for (std::size_t k = 0; k < tip.size(); ++k) {
    const auto tips = robot->ForwardKinematics(path.joint_waypoints[k]);
    EXPECT_LE((tips[0] - tip[k]).norm(), 1e-9);
    EXPECT_LE((tips[1] - scene.Tip(scene.from, 1)).norm(), 1e-9);
    EXPECT_LE((tips[3] - scene.Tip(scene.from, 3)).norm(), 1e-9);
    for (int f : {2, 4}) {
      EXPECT_LE((tips[static_cast<std::size_t>(f)] - (kPlanarBases[static_cast<std::size_t>(f)] +
                                                      Vector3(0, 0, kWorkspaceHeight)))
                    .norm(),
                1e-9);
    }
  }
}

TEST(DeltaArray, RelocationTakesTheLongWayRoundWhenTheObjectBlocksTheShortOne) {
  // A 1 x 2 x 1 box standing in the east of one robot's workspace; the fingertip moves from its -y face to its +y
  // face. The short way round the edge passes the box's east side closer than a finger radius.
  auto robot = Make(Config());
  const BoxWorld world(Vector3(1, 2, 1), kTableTop);
  const Pose pose(Vector3(1.8, 0, 1.5), Eigen::Quaterniond::Identity());
  RelocationRequest request{pose, RobotContacts(1), RobotContacts(1)};
  request.from.fingers[0] = ContactPoint(Vector3(-0.3, -1, 0), Vector3::UnitY());
  request.to.fingers[0] = ContactPoint(Vector3(-0.3, 1, 0), -Vector3::UnitY());
  ASSERT_TRUE(robot->IsReachable(request.to, pose));
  const RelocationPath path = robot->PlanRelocation(request, world, Deadline::Never());
  ASSERT_TRUE(path.found()) << path.failure;
  const auto& tip = path.fingertip_waypoints[0];
  ExpectClearPath(tip, Vector3::Zero(), world, pose, {}, true, true);
  double westmost = 0.0;
  for (const auto& p : tip) westmost = std::min(westmost, p.x());
  EXPECT_LT(westmost, -2.0);  // round the west of the workspace
}

TEST(DeltaArray, RelocationMovesSeveralRobotsInOrderAndKeepsSpacing) {
  auto robot = Make(PlanarConfig());
  const PlanarScene scene;
  RelocationRequest request{scene.pose, scene.from, scene.from};
  request.to.fingers[0] = ContactAt(scene.pose, Vector3(kWestFace, -4.6, 1.2), Vector3::UnitX());
  request.to.fingers[3] = ContactAt(scene.pose, Vector3(kEastFace, -7.2, 1.5), -Vector3::UnitX());
  ASSERT_TRUE(robot->IsReachable(request.to, scene.pose));
  const RelocationPath path = robot->PlanRelocation(request, scene.world, Deadline::Never());
  ASSERT_TRUE(path.found()) << path.failure;
  const auto& first = path.fingertip_waypoints[0];
  const auto& second = path.fingertip_waypoints[3];
  ASSERT_FALSE(first.empty());
  ASSERT_FALSE(second.empty());
  // Robot 0 moves while robot 3 holds its old contact; robot 3 moves while robot 0 holds its new one.
  ExpectClearPath(first, kPlanarBases[0], scene.world, scene.pose,
                  {scene.Tip(scene.from, 1), scene.Tip(scene.from, 3)}, true, true);
  ExpectClearPath(second, kPlanarBases[3], scene.world, scene.pose,
                  {scene.Tip(scene.from, 1), scene.Tip(request.to, 0)}, true, true);
  ASSERT_EQ(path.joint_waypoints.size(), first.size() + second.size());
  const auto last_of_first = robot->ForwardKinematics(path.joint_waypoints[first.size() - 1]);
  EXPECT_LE((last_of_first[3] - scene.Tip(scene.from, 3)).norm(), 1e-9);
  const auto during_second = robot->ForwardKinematics(path.joint_waypoints[first.size()]);
  EXPECT_LE((during_second[0] - scene.Tip(request.to, 0)).norm(), 1e-9);
  EXPECT_LE((during_second[3] - second.front()).norm(), 1e-9);
}

TEST(DeltaArray, RelocationFailsWithAReasonWhenBlocked) {
  auto robot = Make(PlanarConfig());
  PlanarScene scene;
  RelocationRequest request{scene.pose, scene.from, scene.from};
  request.to.fingers[0] = ContactAt(scene.pose, Vector3(kWestFace, -4.6, 1.2), Vector3::UnitX());
  // A tall wall across robot 0's workspace between the two contacts, up to the box.
  scene.world.AddObstacle(Vector3(-10, -3.8, 0), Vector3(kWestFace - 0.1, -3.7, 20));
  ASSERT_FALSE(robot->InCollision(request.from, scene.pose, scene.world));
  ASSERT_FALSE(robot->InCollision(request.to, scene.pose, scene.world));
  const RelocationPath path = robot->PlanRelocation(request, scene.world, Deadline::Never());
  EXPECT_FALSE(path.found());
  EXPECT_NE(path.failure.find("robot 0"), std::string::npos) << path.failure;
  EXPECT_NE(path.failure.find("environment"), std::string::npos) << path.failure;

  // A robot whose new contact is too close to another's fingertip cannot go there.
  RelocationRequest crowded{scene.pose, scene.from, scene.from};
  crowded.to.fingers[0] = ContactAt(scene.pose, Vector3(kWestFace, -5.8, 1.3), Vector3::UnitX());
  const RelocationPath refused = robot->PlanRelocation(crowded, PlanarScene().world, Deadline::Never());
  EXPECT_FALSE(refused.found());
  EXPECT_NE(refused.failure.find("min_spacing"), std::string::npos) << refused.failure;

  // No time left.
  request.to = scene.from;
  request.to.fingers[0] = ContactAt(scene.pose, Vector3(kWestFace, -4.6, 1.2), Vector3::UnitX());
  Deadline expired = Deadline::Never();
  expired.Cancel();
  const RelocationPath late = robot->PlanRelocation(request, PlanarScene().world, expired);
  EXPECT_FALSE(late.found());
  EXPECT_EQ(late.status, dexplan::RelocationStatus::kDeadline);
}

TEST(DeltaArray, RelocationPlacesAndReleasesFingers) {
  auto robot = Make(PlanarConfig());
  const PlanarScene scene;
  const Vector3 rest2 = kPlanarBases[2] + Vector3(0, 0, kWorkspaceHeight);
  const Vector3 rest0 = kPlanarBases[0] + Vector3(0, 0, kWorkspaceHeight);

  // Inactive to active: robot 2 comes down from its rest point onto the box.
  RelocationRequest place{scene.pose, scene.from, scene.from};
  place.to.fingers[2] = ContactAt(scene.pose, Vector3(kWestFace, -11.0, 1.3), Vector3::UnitX());
  ASSERT_TRUE(robot->IsReachable(place.to, scene.pose));
  const RelocationPath placed = robot->PlanRelocation(place, scene.world, Deadline::Never());
  ASSERT_TRUE(placed.found()) << placed.failure;
  const auto& down = placed.fingertip_waypoints[2];
  ASSERT_GE(down.size(), 3u);
  EXPECT_LE((down.front() - rest2).norm(), 1e-9);
  EXPECT_LE((down.back() - scene.Tip(place.to, 2)).norm(), 1e-9);
  EXPECT_LE((down[down.size() - 2] - (down.back() - Vector3(2 * kFingerRadius, 0, 0))).norm(), 1e-9);
  ExpectClearPath(down, kPlanarBases[2], scene.world, scene.pose, {scene.Tip(scene.from, 1), scene.Tip(scene.from, 3)},
                  false, true);
  ASSERT_EQ(placed.joint_waypoints.size(), down.size());
  EXPECT_LE((robot->ForwardKinematics(placed.joint_waypoints.front())[2] - rest2).norm(), 1e-9);

  // Active to inactive: robot 0 backs off and goes to its rest point.
  RelocationRequest release{scene.pose, scene.from, scene.from};
  release.to.fingers[0].reset();
  const RelocationPath released = robot->PlanRelocation(release, scene.world, Deadline::Never());
  ASSERT_TRUE(released.found()) << released.failure;
  const auto& up = released.fingertip_waypoints[0];
  ASSERT_GE(up.size(), 3u);
  EXPECT_LE((up.front() - scene.Tip(scene.from, 0)).norm(), 1e-9);
  EXPECT_LE((up[1] - (up.front() - Vector3(2 * kFingerRadius, 0, 0))).norm(), 1e-9);
  EXPECT_LE((up.back() - rest0).norm(), 1e-9);
  ExpectClearPath(up, kPlanarBases[0], scene.world, scene.pose, {scene.Tip(scene.from, 1), scene.Tip(scene.from, 3)},
                  true, false);

  // Nothing changes: nothing moves.
  const RelocationPath still =
      robot->PlanRelocation({scene.pose, scene.from, scene.from}, scene.world, Deadline::Never());
  EXPECT_TRUE(still.found());
  for (const auto& w : still.fingertip_waypoints) EXPECT_TRUE(w.empty());
  EXPECT_TRUE(still.joint_waypoints.empty());
}

TEST(DeltaArray, AContactNearTheWorkspaceEdgeCanBeLeft) {
  // One robot at the origin; a 2.9 x 2 x 2 box over it whose +x face (x = 1.9) is 0.5 from the workspace's edge
  // (radius 2.4), less than the fingertip radius: the way out along the normal is short, and the fingertip ball
  // (centred at its contact point) still overlaps the box there. It must peel off and go up over the box to rest.
  auto robot = Make(With({{"locations", Locations({Vector3::Zero()})},
                          {"finger_radius", Config::Double(kFingerRadius)},
                          {"workspace_radius", Config::Double(kWorkspaceRadius)},
                          {"workspace_height", Config::Double(kWorkspaceHeight)}}));
  const BoxWorld world(Vector3(2.9, 2, 2), 0.0);
  const Pose box(Vector3(0.45, 0, 1), Eigen::Quaterniond::Identity());
  RelocationRequest release{box, RobotContacts(1), RobotContacts(1)};
  release.from.fingers[0] = ContactAt(box, Vector3(1.9, 0, 1.5), -Vector3::UnitX());
  ASSERT_TRUE(robot->IsReachable(release.from, box));
  ASSERT_FALSE(robot->InCollision(release.from, box, world));
  const RelocationPath path = robot->PlanRelocation(release, world, Deadline::Never());
  ASSERT_TRUE(path.found()) << path.failure;
  const auto& up = path.fingertip_waypoints[0];
  ASSERT_GE(up.size(), 3u);
  const Vector3 contact = box.TransformPoint(release.from.fingers[0]->position);
  for (std::size_t k = 0; k + 1 < up.size(); ++k) {
    for (int j = 1; j <= 40; ++j) {
      const Vector3 p = up[k] + (j / 40.0) * (up[k + 1] - up[k]);
      EXPECT_TRUE(InCylinder(Vector3::Zero(), p, 1e-6)) << p.transpose();
      // The point never enters the box; away from the contact, the whole fingertip ball is clear of it.
      EXPECT_GT(world.SphereObjectDistance(p, box), 0.0) << p.transpose();
      if ((p - contact).norm() >= 2 * kFingerRadius) {
        EXPECT_GE(world.SphereObjectDistance(p, box), kFingerRadius - 1e-6) << p.transpose();
      }
    }
  }
  EXPECT_LE((up.back() - Vector3(0, 0, kWorkspaceHeight)).norm(), 1e-9);
}

TEST(DeltaArray, RelocationIsDeterministic) {
  auto a = Make(PlanarConfig());
  auto b = Make(PlanarConfig());
  const PlanarScene scene;
  RelocationRequest request{scene.pose, scene.from, scene.from};
  request.to.fingers[0] = ContactAt(scene.pose, Vector3(kWestFace, -4.6, 1.2), Vector3::UnitX());
  request.to.fingers[2] = ContactAt(scene.pose, Vector3(kWestFace, -11.0, 1.3), Vector3::UnitX());
  request.to.fingers[1].reset();
  const RelocationPath first = a->PlanRelocation(request, scene.world, Deadline::Never());
  ASSERT_TRUE(first.found()) << first.failure;
  for (const Robot* robot : {a.get(), a.get(), b.get()}) {
    const RelocationPath again = robot->PlanRelocation(request, scene.world, Deadline::Never());
    ASSERT_TRUE(again.found());
    EXPECT_EQ(again.fingertip_waypoints, first.fingertip_waypoints);
    ASSERT_EQ(again.joint_waypoints.size(), first.joint_waypoints.size());
    for (std::size_t k = 0; k < first.joint_waypoints.size(); ++k) {
      EXPECT_EQ(again.joint_waypoints[k], first.joint_waypoints[k]);
    }
  }
}

TEST(DeltaArray, ExportPushesContactsIntoTheObject) {
  auto robot = Make(With({{"locations", Locations(kPlanarBases)},
                          {"contact_force", Config::Double(2.0)},
                          {"contact_stiffness", Config::Double(50.0)}}));
  const PlanarScene scene;
  const double offset = 2.0 / 50.0;
  ExecutionStep held{scene.pose, scene.from, {}};
  ExecutionStep moving = held;
  moving.free_fingertips.assign(5, std::nullopt);
  const Vector3 free_point(3.5, -3.2, 2.0);
  moving.free_fingertips[0] = free_point;
  const JointTrajectory trajectory = robot->ExportJointTrajectory({held, moving});
  EXPECT_EQ(trajectory.joint_names, robot->JointNames());
  ASSERT_EQ(trajectory.joint_names.size(), 15u);
  EXPECT_EQ(trajectory.joint_names[4], "robot1_actuator1");
  ASSERT_EQ(trajectory.positions.size(), 2u);
  const auto tips = robot->ForwardKinematics(trajectory.positions[0]);
  for (int f : {0, 1, 3}) {
    const auto& contact = *scene.from.fingers[static_cast<std::size_t>(f)];
    const Vector3 pushed =
        scene.pose.TransformPoint(contact.position) + offset * scene.pose.RotateVector(contact.normal);
    EXPECT_LE((tips[static_cast<std::size_t>(f)] - pushed).norm(), 1e-9) << "finger " << f;
  }
  EXPECT_LE((tips[2] - (kPlanarBases[2] + Vector3(0, 0, kWorkspaceHeight))).norm(), 1e-9);
  const auto moving_tips = robot->ForwardKinematics(trajectory.positions[1]);
  EXPECT_LE((moving_tips[0] - free_point).norm(), 1e-9);  // free: no offset
  EXPECT_LE((moving_tips[1] - tips[1]).norm(), 1e-12);

  // An offset the delta cannot reach falls back to the contact itself.
  auto soft = Make(With({{"locations", Locations(kPlanarBases)}, {"contact_stiffness", Config::Double(0.05)}}));
  const auto soft_tips = soft->ForwardKinematics(soft->ExportJointTrajectory({held}).positions[0]);
  EXPECT_LE((soft_tips[0] - scene.Tip(scene.from, 0)).norm(), 1e-9);
}

TEST(DeltaArray, BadSizesAreContractErrors) {
  auto robot = Make(PlanarConfig());
  EXPECT_THROW(robot->IsReachable(RobotContacts(2), Pose()), ContractError);
  EXPECT_THROW(robot->ForwardKinematics(VectorX::Zero(4)), ContractError);
  ExecutionStep step{Pose(), RobotContacts(5), {}};
  step.free_fingertips.assign(2, std::nullopt);
  EXPECT_THROW(robot->ExportJointTrajectory({step}), ContractError);
  RelocationRequest request{Pose(), RobotContacts(5), RobotContacts(4)};
  EXPECT_THROW(robot->PlanRelocation(request, BoxWorld(kBoxSize, kTableTop), Deadline::Never()), ContractError);
  // Carriage heights the rods cannot join.
  VectorX apart = VectorX::Zero(15);
  apart[1] = 30.0;
  EXPECT_THROW(robot->ForwardKinematics(apart), ContractError);
}

TEST(DeltaArray, RejectsInconsistentConfigs) {
  auto configure = [](const Config& config) {
    auto robot = PluginLibrary::Load(DEXPLAN_ROBOT_LIBRARY)->CreateAs<Robot>("delta_array");
    robot->Configure(config);
  };
  EXPECT_THROW(configure(With({{"locations", Config::List()}})), ConfigError);
  EXPECT_THROW(configure(With({{"actuator_range", Config::Vector(Eigen::Vector2d(5, 5))}})), ConfigError);
  EXPECT_THROW(configure(With({{"effector_radius", Config::Double(6.0)}})), ConfigError);
  // The rest point needs its carriages at 6 + sqrt(10^2 - 5^2) = 14.66.
  EXPECT_THROW(configure(With({{"actuator_range", Config::Vector(Eigen::Vector2d(0, 14))}})), ConfigError);
  EXPECT_NO_THROW(configure(With({{"actuator_range", Config::Vector(Eigen::Vector2d(0, 14.7))}})));
}

}  // namespace
}  // namespace dexplan
