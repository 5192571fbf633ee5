// ddhand through the real loader: kinematics and limits, the two-finger rules, force models, collision,
// relocation paths, the joint export and the visual geometry.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include <dexplan/sdk/plugin_library.h>
#include <dexplan/sdk/robot.h>

#include "robot_test_support.h"

namespace dexplan {
namespace {

constexpr double kDeg = M_PI / 180.0;
// The hand's defaults (appendix II-C), restated here so that the tests check the plugin against the model.
constexpr double kL0 = 0.074, kL1 = 0.050, kL2 = 0.030, kDx = 15.64e-3, kDz = 28.63e-3, kRadius = 0.002;
constexpr double kRodLength = 0.02;

// How far up and down a shape reaches from its centre.
double HalfHeight(const Shape& shape, const Pose& pose) {
  if (shape.kind == Shape::Kind::kSphere) return shape.size.x();
  const double az = std::abs(pose.Rotation().col(2).z());
  return shape.size.x() * std::sqrt(std::max(0.0, 1.0 - az * az)) + 0.5 * shape.size.z() * az;
}

// The environment is a floor (z < floor), optionally a ceiling (z > ceiling) and blocks infinite along y (world
// xz rectangles; a shape touches one when its centre is closer to it than its radius, exact for spheres and for
// cylinders along y). The object, when there is one, is a box infinite along y with the xz rectangle
// [-hx, hx] x [-hz, hz] in its frame; a shape touches it in the same way.
class BoxWorld : public WorldView {
 public:
  struct Block {
    double x_min, x_max, z_min, z_max;
  };
  double floor = 0.0;
  double ceiling = std::numeric_limits<double>::infinity();
  std::vector<Block> blocks;
  double hx = 1.7, hz = 0.5;

  bool ShapeCollidesWithEnvironment(const Shape& shape, const Pose& pose) const override {
    const double h = HalfHeight(shape, pose);
    if (pose.position.z() - h < floor || pose.position.z() + h > ceiling) return true;
    for (const Block& b : blocks) {
      const double dx = std::max({b.x_min - pose.position.x(), pose.position.x() - b.x_max, 0.0});
      const double dz = std::max({b.z_min - pose.position.z(), pose.position.z() - b.z_max, 0.0});
      if (std::hypot(dx, dz) < shape.size.x()) return true;
    }
    return false;
  }
  bool ShapeCollidesWithObject(const Shape& shape, const Pose& pose, const Pose& object_pose) const override {
    return DistanceToBox(object_pose.Inverse().TransformPoint(pose.position)) < shape.size.x();
  }
  double DistanceToEnvironment(const Shape& shape, const Pose& pose) const override {
    return pose.position.z() - HalfHeight(shape, pose) - floor;
  }
  std::vector<ContactPoint> EnvironmentContacts(const Pose&) const override { return {}; }
  const std::vector<ContactPoint>& ObjectSurfacePoints() const override { return points; }
  Vector3 ObjectCenter() const override { return Vector3::Zero(); }

  // Distance from an object-frame point to the box (0 inside).
  double DistanceToBox(const Vector3& p) const {
    const double dx = std::max(std::abs(p.x()) - hx, 0.0);
    const double dz = std::max(std::abs(p.z()) - hz, 0.0);
    return std::hypot(dx, dz);
  }

  // 10 surface points per edge of the rectangle, at y = 0, normals into the box.
  void AddSurfacePoints() {
    for (int i = 0; i < 10; ++i) {
      const double t = (i + 0.5) / 10.0;
      const double x = -hx + 2 * hx * t, z = -hz + 2 * hz * t;
      points.emplace_back(Vector3(x, 0, -hz), Vector3(0, 0, 1));
      points.emplace_back(Vector3(x, 0, hz), Vector3(0, 0, -1));
      points.emplace_back(Vector3(-hx, 0, z), Vector3(1, 0, 0));
      points.emplace_back(Vector3(hx, 0, z), Vector3(-1, 0, 0));
    }
  }

  std::vector<ContactPoint> points;
};

using robot_test::With;

Config Vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return Config::Vector(v);
}

Config PoseConfig(const Pose& pose) { return Config::Vector(pose.ToVector()); }

PluginPtr<Robot> Make(const Config& config) { return robot_test::Make("ddhand", config); }

// The flip-pinch setting (../shared/hidex-tasks/ddhand_tasks/ddhand_flip_pinch): a 3.4 x 1 box on a table, the
// hand 8.3 above it, in centimetres.
Config FlipPinch(std::initializer_list<std::pair<std::string, Config>> more = {}) {
  Config c = With({{"hand_pose", Vec({0, 0, 8.3, 0, 0, 0, 1})},
                   {"scale", Config::Double(100)},
                   {"relocation_distance", Config::Double(0.8)}});
  for (const auto& [k, v] : more) c.Set(k, v);
  return c;
}
const Pose kBoxPose(Vector3(0, 0, 0.5), Eigen::Quaterniond::Identity());

RobotContacts Contacts(std::optional<ContactPoint> f0, std::optional<ContactPoint> f1) {
  RobotContacts c(2);
  c.fingers[0] = f0;
  c.fingers[1] = f1;
  return c;
}

// Finger commands from link angles and hand-frame points from commands, as the original's DDHand model defines them.
Eigen::Vector2d CommandOfAngles(int finger, double theta1, double theta2) {
  const double x = kL1 * std::cos(theta1) + kL2 * std::cos(theta2);
  const double z = kL1 * std::sin(theta1) + kL2 * std::sin(theta2);
  return finger == 0 ? Eigen::Vector2d(x - kL0 / 2, z) : Eigen::Vector2d(kL0 / 2 - x, z);
}
Vector3 HandPointOfCommand(int finger, const Eigen::Vector2d& u, double s) {
  return Vector3(s * (u.x() + (finger == 0 ? kDx : -kDx)), 0.0, s * (u.y() - kDz));
}
// The three joint-limit conditions of 8.3.
bool WithinLimits(double theta1, double theta2) {
  if (std::abs(kL1 * std::sin(theta1 - theta2)) < 8.5e-3) return false;
  if (15e-3 * std::sin(theta2 + 60 * kDeg) < 8e-3) return false;
  if (theta1 < -140 * kDeg && std::remainder(theta2, 2 * M_PI) > -70 * kDeg) return false;
  return true;
}

ContactPoint At(const Pose& object_pose, const Vector3& world, const Vector3& world_normal = Vector3(0, 0, -1)) {
  return ContactPoint(object_pose.Inverse().TransformPoint(world), object_pose.orientation.conjugate() * world_normal);
}

TEST(DdHand, InverseThenForwardKinematicsReturnsTheContacts) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(-0.09, 0.09), uz(-0.09, 0.03), angle(-M_PI, M_PI), elbow(0.0, M_PI);
  for (double s : {1.0, 100.0}) {
    const Pose hand(Vector3(0.1, -0.2, 0.3) * s, Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Vector3(1, 2, 3).normalized())));
    const Pose object(Vector3(0.05, 0.02, -0.01) * s, Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Vector3(0, 1, 1).normalized())));
    auto robot = Make(With({{"hand_pose", PoseConfig(hand)}, {"scale", Config::Double(s)}}));
    const auto rest = robot->ForwardKinematics(*robot->InverseKinematics(Contacts({}, {}), object));
    int reached = 0;
    for (int i = 0; i < 2000; ++i) {
      const int f = i % 2;
      const Eigen::Vector2d u(ux(rng), uz(rng));
      const Vector3 world = hand.TransformPoint(HandPointOfCommand(f, u, s));
      RobotContacts contacts(2);
      contacts.fingers[static_cast<std::size_t>(f)] = At(object, world);
      const auto q = robot->InverseKinematics(contacts, object);
      EXPECT_EQ(q.has_value(), robot->IsReachable(contacts, object));
      if (!q) continue;
      ++reached;
      const auto tips = robot->ForwardKinematics(*q);
      EXPECT_LT((tips[static_cast<std::size_t>(f)] - world).norm(), 1e-9 * s);
      EXPECT_LT((tips[static_cast<std::size_t>(1 - f)] - rest[static_cast<std::size_t>(1 - f)]).norm(), 1e-9 * s);
      const double theta1 = (*q)[2 * f], theta2 = (*q)[2 * f + 1];
      EXPECT_LT((CommandOfAngles(f, theta1, theta2) - u).norm(), 1e-12);
      EXPECT_TRUE(WithinLimits(theta1, theta2)) << theta1 << " " << theta2;
    }
    EXPECT_GT(reached, 300) << "scale " << s;
    // Every pose within the limits on the IK's branch (elbow bent counter-clockwise) is found again.
    int found = 0;
    for (int i = 0; i < 2000; ++i) {
      const int f = i % 2;
      const double theta1 = angle(rng), theta2 = theta1 + elbow(rng);
      if (!WithinLimits(theta1, theta2)) continue;
      const Vector3 world = hand.TransformPoint(HandPointOfCommand(f, CommandOfAngles(f, theta1, theta2), s));
      RobotContacts contacts(2);
      contacts.fingers[static_cast<std::size_t>(f)] = At(object, world);
      const auto q = robot->InverseKinematics(contacts, object);
      ASSERT_TRUE(q.has_value()) << theta1 << " " << theta2;
      EXPECT_NEAR(std::remainder((*q)[2 * f] - theta1, 2 * M_PI), 0.0, 1e-9);
      EXPECT_NEAR(std::remainder((*q)[2 * f + 1] - theta2, 2 * M_PI), 0.0, 1e-9);
      ++found;
    }
    EXPECT_GT(found, 100);
  }
}

TEST(DdHand, JointLimitsAndReachRejectContacts) {
  auto robot = Make(Config());
  auto reach = [&](int f, double theta1, double theta2) {
    const Vector3 p = HandPointOfCommand(f, CommandOfAngles(f, theta1 * kDeg, theta2 * kDeg), 1.0);
    RobotContacts contacts(2);
    contacts.fingers[static_cast<std::size_t>(f)] = At(Pose(), p);
    return robot->InverseKinematics(contacts, Pose());
  };
  for (int f : {0, 1}) {
    const auto ok = reach(f, -120, -10);
    ASSERT_TRUE(ok.has_value());
    EXPECT_NEAR((*ok)[2 * f], -120 * kDeg, 1e-9);
    EXPECT_NEAR((*ok)[2 * f + 1], -10 * kDeg, 1e-9);
    EXPECT_FALSE(reach(f, -150, 0).has_value()) << "folded elbow: theta1 < -140 with theta2 > -70";
    EXPECT_FALSE(reach(f, -100, -50).has_value()) << "distal angle below the range";
    EXPECT_FALSE(reach(f, -30, -25).has_value()) << "distal line through the base (straight arm)";
    EXPECT_FALSE(reach(f, -100, 75).has_value()) << "distal line through the base (folded arm)";
  }
  // Beyond l1 + l2 from the base.
  RobotContacts far(2);
  far.fingers[0] = At(Pose(), HandPointOfCommand(0, Eigen::Vector2d(-kL0 / 2, -(kL1 + kL2) * 1.01), 1.0));
  EXPECT_FALSE(robot->IsReachable(far, Pose()));
  // A rest position the finger cannot take is a config error.
  auto bad = PluginLibrary::Load(DEXPLAN_ROBOT_LIBRARY)->CreateAs<Robot>("ddhand");
  Config rest = Config::List({Vec({-0.04, -0.2}), Vec({0.04, -0.05})});
  EXPECT_THROW(bad->Configure(With({{"rest_positions", rest}})), ConfigError);
}

TEST(DdHand, TwoFingersKeepApartAndInOrder) {
  auto robot = Make(With({{"scale", Config::Double(100)}}));
  const double z = 100 * (-0.05 - kDz);
  auto at = [&](double x) { return At(Pose(), Vector3(x, 0, z)); };
  for (double x : {-0.3, 0.3, -0.2, 0.2}) {
    EXPECT_TRUE(robot->IsReachable(Contacts(at(x), {}), Pose())) << x;
    EXPECT_TRUE(robot->IsReachable(Contacts({}, at(x)), Pose())) << x;
  }
  EXPECT_TRUE(robot->IsReachable(Contacts(at(-0.3), at(0.3)), Pose()));
  EXPECT_FALSE(robot->IsReachable(Contacts(at(0.3), at(-0.3)), Pose())) << "finger 1 left of finger 0";
  EXPECT_FALSE(robot->InverseKinematics(Contacts(at(0.3), at(-0.3)), Pose()).has_value());
  EXPECT_FALSE(robot->IsReachable(Contacts(at(-0.2), at(0.2)), Pose())) << "0.4 apart, below 0.5";
  EXPECT_TRUE(robot->IsReachable(Contacts(at(-0.35), at(0.2)), Pose())) << "0.55 apart";
}

TEST(DdHand, ContactsOffTheHandPlaneAreRejected) {
  const Pose hand(Vector3(0, 0, 0), Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Vector3::UnitZ())));
  auto robot = Make(With({{"hand_pose", PoseConfig(hand)}, {"plane_tolerance", Config::Double(1e-4)}}));
  const Vector3 in_plane = HandPointOfCommand(0, Eigen::Vector2d(-0.02, -0.05), 1.0);
  const Vector3 y = hand.RotateVector(Vector3::UnitY());
  EXPECT_TRUE(robot->IsReachable(Contacts(At(Pose(), hand.TransformPoint(in_plane)), {}), Pose()));
  EXPECT_TRUE(robot->IsReachable(Contacts(At(Pose(), hand.TransformPoint(in_plane) + 0.5e-4 * y), {}), Pose()));
  EXPECT_FALSE(robot->IsReachable(Contacts(At(Pose(), hand.TransformPoint(in_plane) + 2e-4 * y), {}), Pose()));
  EXPECT_FALSE(robot->IsReachable(Contacts(At(Pose(), hand.TransformPoint(in_plane) - 2e-4 * y), {}), Pose()));
  std::vector<ContactPoint> surface = {At(Pose(), hand.TransformPoint(in_plane)),
                                       At(Pose(), hand.TransformPoint(in_plane) + 2e-4 * y)};
  EXPECT_EQ(robot->ReachableSurfacePoints(0, Pose(), surface), std::vector<int>{0});
}

TEST(DdHand, HorizontalRodsPushWithSixPointsAndVerticalTipsWithThree) {
  auto horizontal = Make(With({{"scale", Config::Double(100)}}));
  EXPECT_EQ(horizontal->FingerContactModel(0), ContactModel::kLine);
  // Turned a quarter about z, the object sees the rod (the hand's y axis) along its own x axis.
  const Pose object(Vector3(1, 2, 3), Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Vector3::UnitZ())));
  const Vector3 rod = object.orientation.conjugate() * Vector3::UnitY();
  ASSERT_LT((rod - Vector3::UnitX()).norm(), 1e-12);
  const ContactPoint c(Vector3(0.1, 0.2, 0.3), Vector3(0, 0, -1));
  const auto points = horizontal->PointContacts(Contacts(c, {}), object);
  ASSERT_EQ(points.size(), 6u);
  for (int end = 0; end < 2; ++end) {
    Vector3 centre = Vector3::Zero();
    for (int k = 0; k < 3; ++k) centre += points[static_cast<std::size_t>(3 * end + k)].position / 3.0;
    EXPECT_LT((centre - (c.position + (end == 0 ? -1 : 1) * 0.5 * 100 * kRodLength * rod)).norm(), 1e-9);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR((points[static_cast<std::size_t>(3 * end + k)].position - centre).norm(), 100 * kRadius, 1e-9);
    }
  }
  for (const auto& p : points) EXPECT_EQ(p.normal, c.normal);
  EXPECT_EQ(horizontal->PointContacts(Contacts(c, c), object).size(), 12u);

  auto vertical = Make(With({{"finger_type", Config::String("vertical")}}));
  EXPECT_EQ(vertical->FingerContactModel(1), ContactModel::kPatch);
  const auto patch = vertical->PointContacts(Contacts({}, c), object);
  ASSERT_EQ(patch.size(), 3u);
  for (const auto& p : patch) {
    EXPECT_NEAR((p.position - c.position).norm(), kRadius, 1e-12);
    EXPECT_NEAR((p.position - c.position).dot(c.normal), 0.0, 1e-12);
    EXPECT_EQ(p.normal, c.normal);
  }
}

TEST(DdHand, FingertipsCollideWithTheFloor) {
  BoxWorld floor;
  auto horizontal = Make(Config());
  auto vertical = Make(With({{"finger_type", Config::String("vertical")}}));
  auto on = [](double z, const Vector3& n) { return Contacts(ContactPoint(Vector3(0, 0, z), n), {}); };
  // The rod (radius 2 mm, horizontal) is centred at the contact.
  EXPECT_FALSE(horizontal->InCollision(on(0.0025, Vector3::UnitX()), Pose(), floor));
  EXPECT_TRUE(horizontal->InCollision(on(0.0015, Vector3::UnitX()), Pose(), floor));
  // The vertical tip's ball sits 1.1 radii above the point one radius outside the contact.
  EXPECT_FALSE(vertical->InCollision(on(0.0005, Vector3::UnitX()), Pose(), floor));
  EXPECT_TRUE(vertical->InCollision(on(-0.0005, Vector3::UnitX()), Pose(), floor));
  // Pushing down on a top face, the ball is one radius further up.
  EXPECT_FALSE(vertical->InCollision(on(-0.002, -Vector3::UnitZ()), Pose(), floor));
  EXPECT_TRUE(horizontal->InCollision(on(-0.002, -Vector3::UnitZ()), Pose(), floor));
  // Inactive fingers are not tested.
  EXPECT_FALSE(horizontal->InCollision(Contacts({}, {}), Pose(), floor));
}

// --- relocation on the flip-pinch box ---

class BoxRelocation : public ::testing::Test {
 protected:
  void SetUp() override {
    world_.AddSurfacePoints();
    robot_ = Make(FlipPinch());
  }
  // A surface point of the box (object frame) with its normal.
  static ContactPoint Left(double z) { return ContactPoint(Vector3(-1.7, 0, z), Vector3(1, 0, 0)); }
  static ContactPoint Right(double z) { return ContactPoint(Vector3(1.7, 0, z), Vector3(-1, 0, 0)); }
  static ContactPoint Top(double x) { return ContactPoint(Vector3(x, 0, 0.5), Vector3(0, 0, -1)); }

  RelocationPath Plan(const RobotContacts& from, const RobotContacts& to) const {
    RelocationRequest request;
    request.object_pose = kBoxPose;
    request.from = from;
    request.to = to;
    return robot_->PlanRelocation(request, world_, Deadline::Never());
  }

  // The rod's shape at a world point, as the plugin places it.
  static Shape Rod() { return Shape::Cylinder(100 * kRadius, 100 * kRodLength); }
  static Pose RodAt(const Vector3& p) {
    return Pose(p, Eigen::Quaterniond(Eigen::AngleAxisd(-M_PI / 2, Vector3::UnitX())));
  }

  // Every waypoint of `finger` is reachable with the other finger at `other` and clear of the environment; the
  // joint waypoints put the fingers there.
  void ExpectSound(const RelocationPath& path, int finger, const std::optional<ContactPoint>& other) const {
    const auto& tips = path.fingertip_waypoints[static_cast<std::size_t>(finger)];
    ASSERT_EQ(path.joint_waypoints.size(), tips.size());
    for (std::size_t k = 0; k < tips.size(); ++k) {
      RobotContacts at(2);
      at.fingers[static_cast<std::size_t>(finger)] = At(kBoxPose, tips[k]);
      at.fingers[static_cast<std::size_t>(1 - finger)] = other;
      EXPECT_TRUE(robot_->IsReachable(at, kBoxPose)) << "waypoint " << k;
      EXPECT_FALSE(world_.ShapeCollidesWithEnvironment(Rod(), RodAt(tips[k]))) << "waypoint " << k;
      const auto fk = robot_->ForwardKinematics(path.joint_waypoints[k]);
      EXPECT_LT((fk[static_cast<std::size_t>(finger)] - tips[k]).norm(), 1e-7) << "waypoint " << k;
      if (other) {
        EXPECT_LT((fk[static_cast<std::size_t>(1 - finger)] - kBoxPose.TransformPoint(other->position)).norm(), 1e-7);
      }
    }
  }
  double SurfaceDistance(const Vector3& world) const {
    return world_.DistanceToBox(kBoxPose.Inverse().TransformPoint(world));
  }
  Vector3 RestOf(int finger) const {
    return robot_->ForwardKinematics(*robot_->InverseKinematics(Contacts({}, {}), kBoxPose))[static_cast<std::size_t>(finger)];
  }

  BoxWorld world_;
  PluginPtr<Robot> robot_;
};

TEST_F(BoxRelocation, ActiveToActiveFollowsTheSurfaceOverTheTop) {
  const auto from = Contacts(Left(0.05), Right(0.05));
  const auto to = Contacts(Top(-0.51), Right(0.05));
  ASSERT_TRUE(robot_->IsReachable(from, kBoxPose));
  ASSERT_TRUE(robot_->IsReachable(to, kBoxPose));
  ASSERT_FALSE(robot_->InCollision(from, kBoxPose, world_));
  ASSERT_FALSE(robot_->InCollision(to, kBoxPose, world_));
  const auto path = Plan(from, to);
  ASSERT_TRUE(path.found()) << path.failure;
  ASSERT_EQ(path.fingertip_waypoints.size(), 2u);
  EXPECT_TRUE(path.fingertip_waypoints[1].empty());
  const auto& tips = path.fingertip_waypoints[0];
  ASSERT_GE(tips.size(), 3u);
  EXPECT_LT((tips.back() - kBoxPose.TransformPoint(to.fingers[0]->position)).norm(), 1e-12);
  // Starts off the old contact and ends above the new one, each offset outward.
  EXPECT_LT((tips.front() - Vector3(-2.5, 0, 0.55)).norm(), 1e-9);
  EXPECT_LT((tips[tips.size() - 2] - Vector3(-0.51, 0, 1.8)).norm(), 1e-9);
  for (std::size_t k = 0; k + 1 < tips.size(); ++k) {
    EXPECT_GE(SurfaceDistance(tips[k]), 0.8 * 0.99) << "waypoint " << k;
    EXPECT_GE(tips[k].z(), 0.5) << "over the top, not under the box";
  }
  ExpectSound(path, 0, to.fingers[1]);
}

TEST_F(BoxRelocation, FailsWithAReasonWhenTheWayIsBlocked) {
  world_.ceiling = 1.5;  // above the box's top face, lower than a way over it
  const auto path = Plan(Contacts(Left(0.05), Right(0.05)), Contacts(Top(-0.51), Right(0.05)));
  EXPECT_FALSE(path.found());
  EXPECT_NE(path.failure.find("finger 0"), std::string::npos) << path.failure;
  EXPECT_NE(path.failure.find("counter-clockwise"), std::string::npos) << path.failure;
  EXPECT_NE(path.failure.find("environment"), std::string::npos) << path.failure;
  EXPECT_NE(path.failure.find("and at half the relocation distance"), std::string::npos) << path.failure;
}

// Where the way at relocation_distance is blocked, the finger follows the surface at half that distance (a
// ceiling 0.75 above the box: the rod, of radius 0.2, fits 0.4 above the top face, not 0.8 above it).
TEST_F(BoxRelocation, ANarrowWayIsFollowedAtHalfTheDistance) {
  world_.ceiling = 1.75;
  const auto from = Contacts(Left(0.05), Right(0.05));
  const auto to = Contacts(Top(-0.51), Right(0.05));
  const auto path = Plan(from, to);
  ASSERT_TRUE(path.found()) << path.failure;
  const auto& tips = path.fingertip_waypoints[0];
  ASSERT_GE(tips.size(), 3u);
  EXPECT_LT((tips.front() - Vector3(-2.1, 0, 0.55)).norm(), 1e-9);
  EXPECT_LT((tips[tips.size() - 2] - Vector3(-0.51, 0, 1.4)).norm(), 1e-9);
  EXPECT_LT((tips.back() - kBoxPose.TransformPoint(to.fingers[0]->position)).norm(), 1e-12);
  for (std::size_t k = 0; k + 1 < tips.size(); ++k) {
    EXPECT_GE(SurfaceDistance(tips[k]), 0.4 * 0.99) << "waypoint " << k;
    EXPECT_LE(tips[k].z() + 100 * kRadius, world_.ceiling) << "waypoint " << k;
  }
  ExpectSound(path, 0, to.fingers[1]);
}

TEST_F(BoxRelocation, FingerOneMovesWithFingerZeroOnItsNewContact) {
  const auto from = Contacts(Left(0.05), Right(0.05));
  const auto to = Contacts(Left(-0.15), Top(0.85));
  ASSERT_TRUE(robot_->IsReachable(to, kBoxPose));
  const auto path = Plan(from, to);
  ASSERT_TRUE(path.found()) << path.failure;
  const auto& f0 = path.fingertip_waypoints[0];
  const auto& f1 = path.fingertip_waypoints[1];
  ASSERT_FALSE(f0.empty());
  ASSERT_FALSE(f1.empty());
  ASSERT_EQ(path.joint_waypoints.size(), f0.size() + f1.size());
  for (std::size_t k = 0; k < f0.size(); ++k) {
    const auto fk = robot_->ForwardKinematics(path.joint_waypoints[k]);
    EXPECT_LT((fk[1] - kBoxPose.TransformPoint(from.fingers[1]->position)).norm(), 1e-7) << "finger 1 still on its old contact";
  }
  for (std::size_t k = 0; k < f1.size(); ++k) {
    const auto fk = robot_->ForwardKinematics(path.joint_waypoints[f0.size() + k]);
    EXPECT_LT((fk[0] - kBoxPose.TransformPoint(to.fingers[0]->position)).norm(), 1e-7) << "finger 0 on its new contact";
    EXPECT_LT((fk[1] - f1[k]).norm(), 1e-7);
  }
}

TEST_F(BoxRelocation, ReleasingBacksOffAlongTheNormalThenRests) {
  const auto from = Contacts(Left(0.05), Right(0.05));
  const auto path = Plan(from, Contacts({}, Right(0.05)));
  ASSERT_TRUE(path.found()) << path.failure;
  const auto& tips = path.fingertip_waypoints[0];
  ASSERT_EQ(tips.size(), 11u);
  for (int k = 0; k < 10; ++k) {
    EXPECT_LT((tips[static_cast<std::size_t>(k)] - Vector3(-1.7 - 0.08 * (k + 1), 0, 0.55)).norm(), 1e-9) << k;
  }
  EXPECT_GE(SurfaceDistance(tips[9]), 100 * kRadius);
  EXPECT_LT((tips.back() - RestOf(0)).norm(), 1e-9);
  ExpectSound(path, 0, from.fingers[1]);

  // From the top, the straight way to a rest low beside the box (the original's inactive command) cuts the box's
  // corner: the finger goes around it.
  robot_ = Make(FlipPinch({{"rest_positions", Config::List({Vec({-0.04, -0.05}), Vec({0.04, -0.05})})}}));
  const auto top = Plan(Contacts(Top(-0.51), Right(0.05)), Contacts({}, Right(0.05)));
  ASSERT_TRUE(top.found()) << top.failure;
  const auto& around = top.fingertip_waypoints[0];
  ASSERT_GT(around.size(), 11u);
  EXPECT_LT((around[9] - Vector3(-0.51, 0, 1.8)).norm(), 1e-9);
  EXPECT_LT((around.back() - RestOf(0)).norm(), 1e-9);
  for (std::size_t k = 9; k < around.size(); ++k) {
    EXPECT_GE(SurfaceDistance(around[k]), 100 * kRadius) << "waypoint " << k;
    if (k > 9) {
      EXPECT_LT(around[k].x(), -0.51 + 1e-9) << "around the left corner";
    }
  }
  ExpectSound(top, 0, from.fingers[1]);
}

TEST_F(BoxRelocation, PlacingStartsFromRest) {
  const auto path = Plan(Contacts({}, Right(0.05)), Contacts(Top(-0.85), Right(0.05)));
  ASSERT_TRUE(path.found()) << path.failure;
  const auto& tips = path.fingertip_waypoints[0];
  ASSERT_GE(tips.size(), 3u);
  // The first waypoint is off the surface point nearest to rest (0.8 out along its normal), the last is the
  // contact.
  Vector3 nearest = Vector3::Constant(std::numeric_limits<double>::infinity());
  for (const auto& p : world_.points) {
    const Vector3 off = kBoxPose.TransformPoint(p.position) - 0.8 * kBoxPose.RotateVector(p.normal);
    if ((off - RestOf(0)).norm() < (nearest - RestOf(0)).norm()) nearest = off;
  }
  EXPECT_LT((tips.front() - nearest).norm(), 1e-9);
  EXPECT_LT((tips.back() - Vector3(-0.85, 0, 1.0)).norm(), 1e-12);
  for (std::size_t k = 0; k + 1 < tips.size(); ++k) EXPECT_GE(SurfaceDistance(tips[k]), 0.8 * 0.99) << k;
  ExpectSound(path, 0, Right(0.05));

  // Both fingers from rest: finger 1 comes in with finger 0 already on its contact.
  const auto both = Plan(Contacts({}, {}), Contacts(Left(0.05), Right(0.05)));
  ASSERT_TRUE(both.found()) << both.failure;
  EXPECT_FALSE(both.fingertip_waypoints[0].empty());
  EXPECT_FALSE(both.fingertip_waypoints[1].empty());
}

// The peg-in-hole case: the surface point nearest to rest is behind an obstacle (there, the part of the peg in the
// hole, behind the hole's wall), so the original's entry is blocked. The finger goes straight to the contact, or
// enters the surface walk elsewhere. (Every placement from rest used to fail there, which blocked Level 2.)
TEST_F(BoxRelocation, PlacingFindsAnotherWayWhenTheNearestEntryIsBlocked) {
  // A ledge over the box's top-left corner: the point off the top face's left end, the nearest to rest, is in it.
  world_.blocks.push_back({-1.8, -1.3, 1.5, 1.9});
  const auto to = Contacts(Top(0.51), Right(0.05));
  ASSERT_TRUE(robot_->IsReachable(to, kBoxPose));
  ASSERT_FALSE(robot_->InCollision(to, kBoxPose, world_));
  const auto path = Plan(Contacts({}, Right(0.05)), to);
  ASSERT_TRUE(path.found()) << path.failure;
  const auto& tips = path.fingertip_waypoints[0];
  ASSERT_GE(tips.size(), 2u);
  EXPECT_LT((tips.back() - Vector3(0.51, 0, 1.0)).norm(), 1e-12);
  ExpectSound(path, 0, Right(0.05));
  // The way from rest to the first waypoint is clear of the ledge and the box.
  for (int i = 0; i <= 100; ++i) {
    const Vector3 p = RestOf(0) + (i / 100.0) * (tips.front() - RestOf(0));
    EXPECT_FALSE(world_.ShapeCollidesWithEnvironment(Rod(), RodAt(p))) << i;
    EXPECT_GE(SurfaceDistance(p), 100 * kRadius) << i;
  }
}

TEST_F(BoxRelocation, ARestInsideTheEnvironmentIsReported) {
  world_.blocks.push_back({RestOf(0).x() - 0.1, RestOf(0).x() + 0.1, RestOf(0).z() - 0.1, RestOf(0).z() + 0.1});
  const auto path = Plan(Contacts({}, Right(0.05)), Contacts(Top(-0.85), Right(0.05)));
  EXPECT_FALSE(path.found());
  EXPECT_NE(path.failure.find("finger 0: its rest posture (rest_positions) collides with the environment"),
            std::string::npos)
      << path.failure;
}

// The default rest is retracted, clear of a scene below the hand: under a hand 8.3 above a table, 2.4 above it
// (the original's inactive command put the tips 0.44 above it, inside the occluded grasp's obstacle).
TEST_F(BoxRelocation, TheDefaultRestIsRetracted) {
  for (int f = 0; f < 2; ++f) {
    EXPECT_NEAR(RestOf(f).z(), 8.3 + 100 * (-0.03 - kDz), 1e-9) << f;
    EXPECT_NEAR(RestOf(f).x(), 100 * (f == 0 ? -0.04 + kDx : 0.04 - kDx), 1e-9) << f;
  }
}

// A finger placed from rest moves first (the SDK's RelocationOrder), so that the other lifts only once it holds:
// its waypoints come first, with the other finger still on its old contact; then the other moves, with it on its
// new one.
TEST_F(BoxRelocation, FingersPlacedFromRestMoveFirst) {
  const auto from = Contacts(Left(0.05), {});
  const auto to = Contacts(Top(-0.51), Right(0.05));
  RelocationRequest request;
  request.object_pose = kBoxPose;
  request.from = from;
  request.to = to;
  ASSERT_EQ(RelocationOrder(request), (std::vector<int>{1, 0}));
  const auto path = Plan(from, to);
  ASSERT_TRUE(path.found()) << path.failure;
  const auto& f0 = path.fingertip_waypoints[0];
  const auto& f1 = path.fingertip_waypoints[1];
  ASSERT_FALSE(f0.empty());
  ASSERT_FALSE(f1.empty());
  ASSERT_EQ(path.joint_waypoints.size(), f0.size() + f1.size());
  for (std::size_t k = 0; k < f1.size(); ++k) {
    const auto fk = robot_->ForwardKinematics(path.joint_waypoints[k]);
    EXPECT_LT((fk[1] - f1[k]).norm(), 1e-7) << k;
    EXPECT_LT((fk[0] - kBoxPose.TransformPoint(from.fingers[0]->position)).norm(), 1e-7) << "finger 0 still on its old contact";
  }
  for (std::size_t k = 0; k < f0.size(); ++k) {
    const auto fk = robot_->ForwardKinematics(path.joint_waypoints[f1.size() + k]);
    EXPECT_LT((fk[0] - f0[k]).norm(), 1e-7) << k;
    EXPECT_LT((fk[1] - kBoxPose.TransformPoint(to.fingers[1]->position)).norm(), 1e-7) << "finger 1 on its new contact";
  }
}

TEST_F(BoxRelocation, IsDeterministicAndStopsAtTheDeadline) {
  const auto from = Contacts(Left(0.05), Right(0.05));
  const auto to = Contacts(Top(-0.51), Right(-0.15));
  const auto a = Plan(from, to);
  const auto b = Plan(from, to);
  ASSERT_TRUE(a.found()) << a.failure;
  EXPECT_EQ(a.fingertip_waypoints, b.fingertip_waypoints);
  ASSERT_EQ(a.joint_waypoints.size(), b.joint_waypoints.size());
  for (std::size_t k = 0; k < a.joint_waypoints.size(); ++k) EXPECT_EQ(a.joint_waypoints[k], b.joint_waypoints[k]);
  // Unchanged contacts need no path.
  const auto still = Plan(from, from);
  EXPECT_TRUE(still.found());
  EXPECT_TRUE(still.fingertip_waypoints[0].empty() && still.fingertip_waypoints[1].empty());

  RelocationRequest request;
  request.object_pose = kBoxPose;
  request.from = from;
  request.to = to;
  const Deadline cancelled = Deadline::Never();
  cancelled.Cancel();
  const auto late = robot_->PlanRelocation(request, world_, cancelled);
  EXPECT_FALSE(late.found());
  EXPECT_EQ(late.status, dexplan::RelocationStatus::kDeadline);
}

// --- joint export ---

Eigen::Vector2d Uncalibrated(const VectorX& row, int f, double a = 140, double b = -6.05) {
  return Eigen::Vector2d(-row[2 * f] - a * kDeg, row[2 * f + 1] - b * kDeg);
}

TEST(DdHand, ExportPressesIntoTheContactsAndAppliesTheCalibration) {
  auto robot = Make(FlipPinch({{"contact_force", Config::Double(2)}, {"contact_stiffness", Config::Double(500)}}));
  const double offset = 2.0 / 500.0 * 100;  // task units
  ASSERT_EQ(robot->JointNames(), (std::vector<std::string>{"finger0_proximal", "finger0_distal", "finger1_proximal",
                                                           "finger1_distal"}));
  const ContactPoint left(Vector3(-1.7, 0, 0.05), Vector3(1, 0, 0));
  const ContactPoint right(Vector3(1.7, 0, 0.05), Vector3(-1, 0, 0));
  const Vector3 free_tip(-2.3, 0, 1.2);
  std::vector<ExecutionStep> steps(3);
  steps[0] = {kBoxPose, Contacts(left, right), {}};
  steps[1] = {kBoxPose, Contacts(left, right), {free_tip, std::nullopt}};
  steps[2] = {kBoxPose, Contacts({}, right), {}};
  const auto trajectory = robot->ExportJointTrajectory(steps);
  ASSERT_EQ(trajectory.positions.size(), 3u);
  EXPECT_EQ(trajectory.joint_names, robot->JointNames());
  auto tips = [&](const VectorX& row) {
    VectorX q(4);
    q << Uncalibrated(row, 0), Uncalibrated(row, 1);
    return robot->ForwardKinematics(q);
  };
  const auto pressed = tips(trajectory.positions[0]);
  EXPECT_LT((pressed[0] - kBoxPose.TransformPoint(left.position + offset * left.normal)).norm(), 1e-9 * 100);
  EXPECT_LT((pressed[1] - kBoxPose.TransformPoint(right.position + offset * right.normal)).norm(), 1e-9 * 100);
  const auto travelling = tips(trajectory.positions[1]);
  EXPECT_LT((travelling[0] - free_tip).norm(), 1e-9 * 100) << "a free fingertip has no offset";
  EXPECT_LT((travelling[1] - pressed[1]).norm(), 1e-9 * 100);
  const auto released = tips(trajectory.positions[2]);
  const auto rest = robot->ForwardKinematics(*robot->InverseKinematics(Contacts({}, {}), kBoxPose));
  EXPECT_LT((released[0] - rest[0]).norm(), 1e-9 * 100);

  // The calibration: theta1' = -(theta1 + 140 deg), theta2' = theta2 - 6.05 deg.
  const auto ik = robot->InverseKinematics(Contacts(At(kBoxPose, free_tip), {}), kBoxPose);
  ASSERT_TRUE(ik.has_value());
  EXPECT_NEAR(trajectory.positions[1][0], -((*ik)[0] + 140 * kDeg), 1e-12);
  EXPECT_NEAR(trajectory.positions[1][1], (*ik)[1] - 6.05 * kDeg, 1e-12);
  auto plain = Make(FlipPinch({{"calibration_offsets_deg", Vec({0, 0})},
                               {"calibration_negate_proximal", Config::Bool(false)},
                               {"contact_force", Config::Double(0)}}));
  const auto raw = plain->ExportJointTrajectory({steps[0]});
  const auto direct = plain->InverseKinematics(Contacts(left, right), kBoxPose);
  ASSERT_TRUE(direct.has_value());
  EXPECT_LT((raw.positions[0] - *direct).norm(), 1e-12);
}

TEST(DdHand, ExportUsesTheContactWhenThePressedPointIsOutOfReach) {
  auto robot = Make(FlipPinch());
  // A normal along the hand's y axis would press the finger out of its plane.
  const ContactPoint sideways(Vector3(-1.7, 0, 0.05), Vector3(0, 1, 0));
  const auto trajectory = robot->ExportJointTrajectory({{kBoxPose, Contacts(sideways, {}), {}}});
  VectorX q(4);
  q << Uncalibrated(trajectory.positions[0], 0), Uncalibrated(trajectory.positions[0], 1);
  EXPECT_LT((robot->ForwardKinematics(q)[0] - kBoxPose.TransformPoint(sideways.position)).norm(), 1e-9 * 100);
  EXPECT_TRUE(trajectory.positions[0].allFinite());
}

// The two ends of a cylinder's or capsule's axis (its cylindrical part), world frame.
std::pair<Vector3, Vector3> Ends(const VisualElement& e) {
  const Vector3 half = 0.5 * e.shape.size.z() * e.pose.RotateVector(Vector3::UnitZ());
  return {e.pose.position - half, e.pose.position + half};
}

const VisualElement& Find(const std::vector<VisualElement>& elements, const std::string& link) {
  for (const VisualElement& e : elements) {
    if (e.link == link) return e;
  }
  ADD_FAILURE() << "no element '" << link << "'";
  return elements.front();
}

TEST(DdHand, VisualGeometryPutsTheLinksWhereTheKinematicsPutThem) {
  for (const std::string type : {"horizontal", "vertical"}) {
    const double s = 100.0;
    const Pose hand(Vector3(1, -2, 8.3), Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Vector3(1, 2, 3).normalized())));
    auto robot = Make(FlipPinch({{"hand_pose", PoseConfig(hand)}, {"finger_type", Config::String(type)}}));
    ASSERT_TRUE(robot->GetCapabilities().visual_geometry);
    const Pose object(hand.TransformPoint(Vector3(0, 0, -8.3 + 0.5)), hand.orientation);
    const std::vector<RobotContacts> holds = {
        Contacts({}, {}),
        Contacts(At(object, hand.TransformPoint(Vector3(-1.7, 0, -7.8)), hand.RotateVector(Vector3(1, 0, 0))),
                 At(object, hand.TransformPoint(Vector3(1.7, 0, -7.8)), hand.RotateVector(Vector3(-1, 0, 0))))};
    std::vector<std::string> links;
    for (const RobotContacts& contacts : holds) {
      const auto q = robot->InverseKinematics(contacts, object);
      ASSERT_TRUE(q.has_value()) << type;
      const auto tips = robot->ForwardKinematics(*q);
      const auto elements = robot->VisualGeometry(*q);
      std::vector<std::string> names;
      for (const auto& e : elements) names.push_back(e.link);
      if (links.empty()) links = names;
      EXPECT_EQ(names, links) << "the same elements, in the same order, for any joints";
      EXPECT_EQ(Find(elements, "palm").finger, -1);
      for (int f = 0; f < 2; ++f) {
        const std::string name = "finger" + std::to_string(f);
        const auto tip = tips[static_cast<std::size_t>(f)];
        const VisualElement& proximal = Find(elements, name + "_proximal");
        const VisualElement& distal = Find(elements, name + "_distal");
        const VisualElement& piece = Find(elements, name + "_tip");
        const VisualElement& rod = Find(elements, name + "_rod");
        for (const VisualElement* e : {&proximal, &distal, &piece, &rod}) {
          EXPECT_EQ(e->finger, f);
          EXPECT_EQ(e->kind, VisualElement::Kind::kShape);
        }
        const auto [base, elbow] = Ends(proximal);
        const auto [distal_start, distal_end] = Ends(distal);
        const auto [piece_start, piece_end] = Ends(piece);
        // The base is l0/2 from the hand's origin along its x axis; the links have their lengths and follow on.
        EXPECT_LT((hand.Inverse().TransformPoint(base) - Vector3((f == 0 ? -0.5 : 0.5) * kL0 * s, 0, 0)).norm(), 1e-9 * s);
        EXPECT_NEAR((elbow - base).norm(), kL1 * s, 1e-9 * s);
        EXPECT_LT((distal_start - elbow).norm(), 1e-9 * s);
        EXPECT_NEAR((distal_end - distal_start).norm(), kL2 * s, 1e-9 * s);
        EXPECT_LT((piece_start - distal_end).norm(), 1e-9 * s);
        // The fingertip piece ends at the fingertip ForwardKinematics gives, (dx, dz) from the distal link's end.
        EXPECT_LT((piece_end - tip).norm(), 1e-9 * s) << type << " finger " << f;
        EXPECT_NEAR((piece_end - piece_start).norm(), std::hypot(kDx, kDz) * s, 1e-9 * s);
        for (const Vector3& p : {base, elbow, distal_end}) EXPECT_NEAR(hand.Inverse().TransformPoint(p).y(), 0.0, 1e-9 * s);
        // The rod: along the hand's y axis through the fingertip, or up its z axis from it; of the rod's size.
        const auto [rod_a, rod_b] = Ends(rod);
        const Vector3 axis = hand.RotateVector(type == "horizontal" ? Vector3::UnitY() : Vector3::UnitZ());
        EXPECT_NEAR(std::abs((rod_b - rod_a).normalized().dot(axis)), 1.0, 1e-9);
        EXPECT_NEAR((rod_b - rod_a).norm(), kRodLength * s, 1e-9 * s);
        EXPECT_LT(((type == "horizontal" ? rod.pose.position : rod_a) - tip).norm(), 1e-9 * s);
        EXPECT_NEAR(rod.shape.size.x(), kRadius * s, 1e-12 * s);
      }
    }
  }
  auto robot = Make(Config());
  EXPECT_THROW(robot->VisualGeometry(VectorX::Zero(3)), ContractError);
  EXPECT_THROW(robot->VisualGeometry(VectorX::Constant(4, std::nan(""))), ContractError);
}

TEST(DdHand, WrongSizesAreContractErrors) {
  auto robot = Make(Config());
  EXPECT_EQ(robot->NumFingers(), 2);
  EXPECT_EQ(robot->NumJoints(), 4);
  EXPECT_THROW(robot->ForwardKinematics(VectorX::Zero(3)), ContractError);
  EXPECT_THROW(robot->InverseKinematics(RobotContacts(3), Pose()), ContractError);
  ExecutionStep step{Pose(), RobotContacts(2), {Vector3(Vector3::Zero())}};
  EXPECT_THROW(robot->ExportJointTrajectory({step}), ContractError);
}

}  // namespace
}  // namespace dexplan
