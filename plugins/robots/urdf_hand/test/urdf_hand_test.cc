// urdf_hand through the real loader: configuring from a URDF and YAML (and every bad input named), kinematics,
// force models, collision, relocation paths and the joint export.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include <dexplan/sdk/plugin_library.h>
#include <dexplan/sdk/robot.h>

#include "robot_test_support.h"

namespace dexplan {
namespace {

using robot_test::FloorWorld;
using robot_test::Make;

const std::string kFixtures = URDF_HAND_TEST_FIXTURES;
// Values as a task file in the fixture folder would give them: relative paths resolve against it.
SourceLocation At(int line) { return SourceLocation{kFixtures + "/task.yaml", line, 7}; }

Config Tip(const std::string& link, double radius, const std::string& model, int line,
           const std::string& touch = "end") {
  Config t = Config::Map({}, At(line));
  t.Set("touch", Config::String(touch, At(line)));
  t.Set("link", Config::String(link, At(line)));
  t.Set("radius", Config::Double(radius, At(line)));
  t.Set("model", Config::String(model, At(line)));
  return t;
}

Config HandConfig(double radius = 0.008) {
  Config c = Config::Map({}, At(1));
  c.Set("urdf", Config::String("two_finger.urdf", At(2)));
  c.Set("base_pose", Config::Vector((Eigen::VectorXd(7) << 0, 0, -0.08, 0, 0, 0, 1).finished(), At(3)));
  c.Set("fingertips", Config::List({Tip("index_tip", radius, "point", 4), Tip("thumb_tip", radius, "patch", 5)}, At(4)));
  c.Set("reach_samples", Config::Int(5000, At(6)));
  return c;
}

std::string ConfigErrorOf(const Config& config) {
  try {
    Make("urdf_hand", config);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// A world with nothing in it.
class EmptyWorld : public FloorWorld {
 public:
  bool ShapeCollidesWithEnvironment(const Shape&, const Pose&) const override { return false; }
};

// A world whose environment is a sphere: a shape collides when its centre is within the sum of radii (shapes
// are bounded by their largest size).
class SphereWorld : public FloorWorld {
 public:
  Vector3 centre = Vector3::Zero();
  double radius = 0.01;
  bool spheres_only = false;  // only spheres (the fingertips) meet it
  bool ShapeCollidesWithEnvironment(const Shape& s, const Pose& p) const override {
    if (spheres_only && s.kind != Shape::Kind::kSphere) return false;
    return (p.position - centre).norm() < radius + s.size.maxCoeff();
  }
};

RobotContacts Contacts(std::initializer_list<std::optional<ContactPoint>> fingers) {
  RobotContacts c;
  c.fingers = fingers;
  return c;
}

TEST(UrdfHand, ConfiguresFromUrdfAndYaml) {
  const auto robot = Make("urdf_hand", HandConfig());
  EXPECT_EQ(robot->NumFingers(), 2);
  EXPECT_EQ(robot->NumJoints(), 7);
  EXPECT_EQ(robot->JointNames().front(), "index_yaw");
  EXPECT_EQ(robot->JointNames().back(), "thumb_middle");
  EXPECT_EQ(robot->FingerContactModel(0), ContactModel::kPoint);
  EXPECT_EQ(robot->FingerContactModel(1), ContactModel::kPatch);
  const auto tips = robot->ForwardKinematics(VectorX::Zero(7));
  ASSERT_EQ(tips.size(), 2u);
  EXPECT_TRUE(tips[0].isApprox(Vector3(0.02, 0, 0.025), 1e-12)) << tips[0].transpose();
}

TEST(UrdfHand, JointVelocityLimitsAreTheUrdfs) {
  const auto robot = Make("urdf_hand", HandConfig());
  const VectorX limits = robot->JointVelocityLimits();
  ASSERT_EQ(limits.size(), 7);
  EXPECT_EQ(robot->JointNames()[2], "index_middle");
  EXPECT_DOUBLE_EQ(limits[2], 2.5);  // <limit ... velocity="2.5"/>
  for (Eigen::Index j : {0, 1, 3, 4, 5, 6}) EXPECT_DOUBLE_EQ(limits[j], 1.0) << robot->JointNames()[static_cast<std::size_t>(j)];
}

TEST(UrdfHand, ScaleAndBasePoseMapTheUrdfIntoTheWorld) {
  Config c = HandConfig();
  c.Set("scale", Config::Double(100.0, At(7)));
  c.Set("base_pose", Config::Vector((Eigen::VectorXd(7) << 1, 2, 3, 0, 0, std::sqrt(0.5), std::sqrt(0.5)).finished(), At(3)));
  const auto robot = Make("urdf_hand", c);
  const auto tips = robot->ForwardKinematics(VectorX::Zero(7));
  // (0.02, 0, 0.105) m, turned 90 degrees about z, in centimetres, from (1, 2, 3).
  EXPECT_TRUE(tips[0].isApprox(Vector3(1, 2 + 2, 3 + 10.5), 1e-9)) << tips[0].transpose();
}

TEST(UrdfHand, InverseKinematicsPutsTheTipOnTheContact) {
  const auto robot = Make("urdf_hand", HandConfig());
  const Pose object(Vector3(0, 0, 0.0), Eigen::Quaterniond::Identity());
  VectorX q = VectorX::Zero(7);
  q << 0.1, 0.3, 0.4, 0.3, 0.2, 0.01, 0.5;
  const auto tips = robot->ForwardKinematics(q);
  const RobotContacts both = Contacts({ContactPoint(tips[0], Vector3::UnitX()), ContactPoint(tips[1], -Vector3::UnitX())});
  ASSERT_TRUE(robot->IsReachable(both, object));
  const auto solved = robot->InverseKinematics(both, object);
  ASSERT_TRUE(solved);
  const auto again = robot->ForwardKinematics(*solved);
  EXPECT_LT((again[0] - tips[0]).norm(), 1e-8);
  EXPECT_LT((again[1] - tips[1]).norm(), 1e-8);
  const RobotContacts far = Contacts({ContactPoint(Vector3(0.5, 0, 0), Vector3::UnitX()), std::nullopt});
  EXPECT_FALSE(robot->IsReachable(far, object));
  EXPECT_FALSE(robot->InverseKinematics(far, object));
  // Reachable surface points: the tips' points, not the far one.
  const std::vector<ContactPoint> surface = {ContactPoint(tips[0], Vector3::UnitX()), ContactPoint(Vector3(0.5, 0, 0), Vector3::UnitX())};
  EXPECT_EQ(robot->ReachableSurfacePoints(0, object, surface), std::vector<int>{0});
}

// touch: sphere: the tip's point is its sphere's centre, put one radius outside the contact along the outward
// normal, whatever the normal; the standoff is the radius (in task units) and the joint export aims there too.
TEST(UrdfHand, SphereTipsTouchWithAnyPointOfTheirSurface) {
  Config c = HandConfig();
  c.Set("fingertips", Config::List({Tip("index_tip", 0.008, "point", 4, "sphere"), Tip("thumb_tip", 0.008, "patch", 5)}, At(4)));
  c.Set("scale", Config::Double(10.0, At(7)));
  const auto robot = Make("urdf_hand", c);
  EXPECT_DOUBLE_EQ(robot->FingertipStandoff(0), 0.08);
  EXPECT_DOUBLE_EQ(robot->FingertipStandoff(1), 0.0);
  VectorX q = VectorX::Zero(7);
  q << 0.1, 0.3, 0.4, 0.3, 0.2, 0.01, 0.5;
  const auto centres = robot->ForwardKinematics(q);
  const Pose object(Vector3(0.1, 0, 0), Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Vector3::UnitZ())));
  for (const Vector3& normal : {Vector3(1, 0, 0), Vector3(0, 0, -1), Vector3(0.6, 0.0, 0.8)}) {
    // The contact whose standoff point is the sphere's centre at q.
    const Vector3 contact_world = centres[0] + 0.08 * object.RotateVector(normal);
    const ContactPoint contact(object.Inverse().TransformPoint(contact_world), normal);
    const auto solved = robot->InverseKinematics(Contacts({contact, std::nullopt}), object);
    ASSERT_TRUE(solved) << normal.transpose();
    EXPECT_LT((robot->ForwardKinematics(*solved)[0] - centres[0]).norm(), 1e-8) << normal.transpose();
    EXPECT_EQ(robot->ReachableSurfacePoints(0, object, {contact}), std::vector<int>{0});
  }
}

TEST(UrdfHand, PatchFingersGiveThreePointsOnTheTipRadius) {
  const auto robot = Make("urdf_hand", HandConfig());
  const ContactPoint c(Vector3(0, 0, 0), Vector3::UnitX());
  const auto points = robot->PointContacts(Contacts({c, c}), Pose());
  ASSERT_EQ(points.size(), 4u);  // the point finger's one and the patch finger's three
  for (std::size_t i = 1; i < 4; ++i) EXPECT_NEAR((points[i].position - c.position).norm(), 0.008, 1e-12);
}

TEST(UrdfHand, CollidesWithTheEnvironmentButNotWithNothing) {
  const auto robot = Make("urdf_hand", HandConfig());
  const RobotContacts none = Contacts({std::nullopt, std::nullopt});
  EXPECT_FALSE(robot->InCollision(none, Pose(), EmptyWorld()));
  // The palm is 8 cm below the floor at z = 0.
  EXPECT_TRUE(robot->InCollision(none, Pose(), FloorWorld()));
  SphereWorld ball;
  ball.centre = robot->ForwardKinematics(VectorX::Zero(7))[0];
  EXPECT_TRUE(robot->InCollision(none, Pose(), ball));
  ball.centre = Vector3(1, 1, 1);
  EXPECT_FALSE(robot->InCollision(none, Pose(), ball));
}

TEST(UrdfHand, FingersCollideWithEachOther) {
  const auto robot = Make("urdf_hand", HandConfig());
  // A point both fingers reach: both tips there collide.
  std::vector<ContactPoint> candidates;
  for (double x = -0.03; x <= 0.03; x += 0.004) {
    for (double z = -0.06; z <= 0.03; z += 0.004) candidates.emplace_back(Vector3(x, 0, z), Vector3::UnitX());
  }
  const auto index = robot->ReachableSurfacePoints(0, Pose(), candidates);
  const auto thumb = robot->ReachableSurfacePoints(1, Pose(), candidates);
  std::optional<ContactPoint> common;
  for (const int i : index) {
    if (std::find(thumb.begin(), thumb.end(), i) != thumb.end()) common = candidates[static_cast<std::size_t>(i)];
  }
  ASSERT_TRUE(common) << "no point both fingers reach";
  EXPECT_TRUE(robot->InCollision(Contacts({common, common}), Pose(), EmptyWorld()));
  EXPECT_FALSE(robot->InCollision(Contacts({common, std::nullopt}), Pose(), EmptyWorld()));
}

TEST(UrdfHand, SelfCollisionAtRestIsAConfigErrorNamingThePair) {
  std::ifstream in(kFixtures + "/two_finger.urdf");
  std::stringstream text;
  text << in.rdbuf();
  std::string urdf = text.str();
  urdf.replace(urdf.find("tip.stl"), 7, kFixtures + "/tip.stl");
  urdf.replace(urdf.find(R"(<box size="0.01 0.01 0.01"/>)"), 28, R"(<box size="0.2 0.2 0.2"/>)");
  const std::string path = ::testing::TempDir() + "/urdf_hand_overlap.urdf";
  {
    std::ofstream out(path);
    out << urdf;
  }
  Config c = HandConfig();
  c.Set("urdf", Config::String(path, At(2)));
  const std::string e = ConfigErrorOf(c);
  EXPECT_NE(e.find("collide at the rest joints; add {a: "), std::string::npos) << e;
  EXPECT_NE(e.find("aux_link"), std::string::npos) << e;
  std::remove(path.c_str());
}

TEST(UrdfHand, JointValuesSetJointsNoFingerMoves) {
  Config c = HandConfig();
  Config value = Config::Map({}, At(8));
  value.Set("joint", Config::String("aux", At(8)));
  value.Set("value", Config::Double(0.0, At(8)));
  c.Set("joint_values", Config::List({value}, At(8)));
  EXPECT_EQ(ConfigErrorOf(c), "");
}

TEST(UrdfHand, BadInputsAreConfigErrorsBeforeAnySearch) {
  Config c = HandConfig();
  c.Set("fingertips", Config::List({Tip("index_tp", 0.008, "point", 4)}, At(4)));
  EXPECT_NE(ConfigErrorOf(c).find("fingertip link 'index_tp' is not in"), std::string::npos) << ConfigErrorOf(c);
  EXPECT_NE(ConfigErrorOf(c).find("did you mean 'index_tip'?"), std::string::npos);
  c = HandConfig();
  c.Set("fingertips", Config::List({Tip("index_tip", 0.0, "point", 4)}, At(4)));
  EXPECT_NE(ConfigErrorOf(c).find("'radius' in 'fingertips[0]'"), std::string::npos) << ConfigErrorOf(c);
  c = HandConfig();
  c.Set("urdf", Config::String("missing.urdf", At(2)));
  EXPECT_NE(ConfigErrorOf(c).find("cannot read the URDF file " + kFixtures + "/missing.urdf"), std::string::npos)
      << ConfigErrorOf(c);
  Config required = HandConfig();
  Config without = Config::Map({}, At(1));
  for (const auto& [k, v] : required.Entries()) {
    if (k != "urdf") without.Set(k, v);
  }
  EXPECT_NE(ConfigErrorOf(without).find("missing required parameter 'urdf'"), std::string::npos);
  c = HandConfig();
  Config pair = Config::Map({}, At(9));
  pair.Set("a", Config::String("palm", At(9)));
  pair.Set("b", Config::String("thumb_bse", At(9)));
  c.Set("allowed_collisions", Config::List({pair}, At(9)));
  EXPECT_NE(ConfigErrorOf(c).find("did you mean 'thumb_base'?"), std::string::npos) << ConfigErrorOf(c);
}

TEST(UrdfHand, RelocationLiftsTravelsAndApproaches) {
  // Small tips: a lift-off must clear the tip radius, and these contacts are near the edge of reach.
  const auto robot = Make("urdf_hand", HandConfig(0.004));
  ASSERT_TRUE(robot->GetCapabilities().relocation_planner);
  VectorX qa = VectorX::Zero(7), qb = VectorX::Zero(7);
  // The fingers bend away from each other (the index towards -x, the thumb's flexion below zero).
  qa << 0.1, 0.1, 0.3, 0.2, 0.2, 0.01, -0.1;
  qb << -0.2, 0.3, 0.4, 0.3, 0.2, 0.01, -0.1;
  const auto a = robot->ForwardKinematics(qa), b = robot->ForwardKinematics(qb);
  RelocationRequest request;
  request.from = Contacts({ContactPoint(a[0], Vector3::UnitX()), ContactPoint(a[1], -Vector3::UnitX())});
  request.to = Contacts({ContactPoint(b[0], Vector3::UnitX()), ContactPoint(a[1], -Vector3::UnitX())});
  const EmptyWorld world;
  EXPECT_FALSE(robot->InCollision(request.from, Pose(), world));
  EXPECT_FALSE(robot->InCollision(request.to, Pose(), world));
  const RelocationPath path = robot->PlanRelocation(request, world, Deadline::After(5));
  ASSERT_TRUE(path.found()) << path.failure;
  ASSERT_EQ(path.fingertip_waypoints.size(), 2u);
  EXPECT_TRUE(path.fingertip_waypoints[1].empty());
  ASSERT_GE(path.fingertip_waypoints[0].size(), 3u);  // lift, travel, approach, contact
  EXPECT_EQ(path.joint_waypoints.size(), path.fingertip_waypoints[0].size());
  // It lifts off along the outward normal (-x), by at most relocation_lift, and ends on the new contact.
  const Vector3 off = path.fingertip_waypoints[0].front() - a[0];
  EXPECT_LT(off.x(), -0.004);
  EXPECT_GE(off.x(), -0.02 - 1e-9);
  EXPECT_NEAR(off.tail<2>().norm(), 0, 1e-8);
  EXPECT_NEAR((path.fingertip_waypoints[0].back() - b[0]).norm(), 0, 1e-8);
  // The same request gives the same path.
  const RelocationPath again = robot->PlanRelocation(request, world, Deadline::After(5));
  EXPECT_EQ(again.joint_waypoints, path.joint_waypoints);
  // A deadline already passed.
  EXPECT_EQ(robot->PlanRelocation(request, world, Deadline::After(0)).status, RelocationStatus::kDeadline);
}

// A contact at the very edge of reach (the finger straight, the normal across it): no point straight out along
// the normal is in reach, so the approach comes in from out and back towards the palm, still off the surface.
TEST(UrdfHand, ApproachAtTheEdgeOfReachComesFromTowardsThePalm) {
  Config c = HandConfig();
  Config tip = Tip("index_tip", 0.004, "point", 4);
  tip.Set("rest", Config::Vector((Eigen::VectorXd(4) << 0, 0.6, 0.6, 0.6).finished(), At(4)));
  c.Set("fingertips", Config::List({tip}, At(4)));
  Config thumb = Config::Map({}, At(8));
  thumb.Set("joint", Config::String("thumb_rotation", At(8)));
  thumb.Set("value", Config::Double(-0.8, At(8)));
  c.Set("joint_values", Config::List({thumb}, At(8)));
  const auto robot = Make("urdf_hand", c);
  const Vector3 straight = robot->ForwardKinematics(VectorX::Zero(4))[0];  // the farthest the tip reaches
  RelocationRequest request;
  request.from = Contacts({std::nullopt});
  request.to = Contacts({ContactPoint(straight, Vector3::UnitX())});  // the object is on the +x side
  const EmptyWorld world;
  ASSERT_TRUE(robot->IsReachable(request.to, Pose()));
  const RelocationPath path = robot->PlanRelocation(request, world, Deadline::After(5));
  ASSERT_TRUE(path.found()) << path.failure;
  const auto& tips = path.fingertip_waypoints[0];
  ASSERT_GE(tips.size(), 2u);
  EXPECT_NEAR((tips.back() - straight).norm(), 0, 1e-8);
  const Vector3 approach = tips[tips.size() - 2] - straight;
  EXPECT_LT(approach.x(), -0.001) << approach.transpose();  // off the surface (the outward normal is -x)
  EXPECT_LT(approach.z(), 0.0) << approach.transpose();     // and back down towards the palm
}

TEST(UrdfHand, RelocationGoesAroundAnObstacleOnTheLine) {
  // The index finger alone, the thumb (no fingertip now) turned out of its way.
  Config c = HandConfig();
  c.Set("fingertips", Config::List({Tip("index_tip", 0.004, "point", 4)}, At(4)));
  Config thumb = Config::Map({}, At(8));
  thumb.Set("joint", Config::String("thumb_rotation", At(8)));
  thumb.Set("value", Config::Double(-0.8, At(8)));
  c.Set("joint_values", Config::List({thumb}, At(8)));
  const auto robot = Make("urdf_hand", c);
  VectorX qa(4), qb(4);
  qa << 0.35, 0.2, 0.3, 0.3;
  qb << -0.35, 0.2, 0.3, 0.3;
  const auto a = robot->ForwardKinematics(qa), b = robot->ForwardKinematics(qb);
  RelocationRequest request;
  request.from = Contacts({ContactPoint(a[0], Vector3::UnitX())});
  request.to = Contacts({ContactPoint(b[0], Vector3::UnitX())});
  SphereWorld world;  // a small ball where the straight line in joint space takes the tip
  world.spheres_only = true;
  world.radius = 0.004;
  world.centre = Vector3(1, 1, 1);
  const RelocationPath free = robot->PlanRelocation(request, world, Deadline::After(5));
  ASSERT_TRUE(free.found()) << free.failure;
  ASSERT_EQ(free.joint_waypoints.size(), 3u);  // lift, the straight line's end, the new contact
  world.centre = 0.5 * (free.fingertip_waypoints[0][0] + free.fingertip_waypoints[0][1]);
  const RelocationPath path = robot->PlanRelocation(request, world, Deadline::After(5));
  ASSERT_TRUE(path.found()) << path.failure;
  EXPECT_GT(path.joint_waypoints.size(), 3u) << "the search did not go around the ball";
  for (const auto& q : path.joint_waypoints) EXPECT_EQ(q.size(), 4);
  for (const auto& tip : path.fingertip_waypoints[0]) EXPECT_GT((tip - world.centre).norm(), world.radius);
  EXPECT_EQ(robot->PlanRelocation(request, world, Deadline::After(5)).joint_waypoints, path.joint_waypoints)
      << "the search is not deterministic";
}

// No environment, and an object that is a small ball at a fixed point: a shape meets it when the shape's origin
// is within its radius (none with radius 0).
class BallObjectWorld : public EmptyWorld {
 public:
  Vector3 centre = Vector3::Zero();
  double radius = 0.0;
  double DistanceToEnvironment(const Shape&, const Pose&) const override { return 1e6; }
  bool ShapeCollidesWithObject(const Shape&, const Pose& p, const Pose&) const override {
    return (p.position - centre).norm() < radius;
  }
};

// In a world, a finger whose first inverse kinematics solution passes a link through the object reaches its
// contact with another solution that goes around it where there is one: InCollision, PlanRelocation and a plan's
// joints (InverseKinematics in the world) use that one; without the world the search's own solution stays.
TEST(UrdfHand, InAWorldAContactIsHeldWithJointsClearOfTheObject) {
  const auto robot = Make("urdf_hand", HandConfig());
  const Pose object;
  std::vector<ContactPoint> candidates;
  for (double x = -0.03; x <= 0.03; x += 0.004) {
    for (double z = -0.06; z <= 0.03; z += 0.004) candidates.emplace_back(Vector3(x, 0.01, z), Vector3::UnitX());
  }
  const BallObjectWorld empty;
  int checked = 0, around = 0;
  for (const int i : robot->ReachableSurfacePoints(0, object, candidates)) {
    const RobotContacts contact = Contacts({candidates[static_cast<std::size_t>(i)], std::nullopt});
    if (robot->InCollision(contact, object, empty)) continue;
    ++checked;
    const auto first = robot->InverseKinematics(contact, object);
    ASSERT_TRUE(first);
    EXPECT_TRUE(robot->InverseKinematics(contact, object, empty)->isApprox(*first));
    // A small ball where the first solution has its middle link.
    BallObjectWorld world;
    world.radius = 0.0015;
    for (const auto& e : robot->VisualGeometry(*first)) {
      if (e.link == "index_mid") world.centre = e.pose.position;
    }
    const auto clear = robot->InverseKinematics(contact, object, world);
    ASSERT_TRUE(clear);
    if (clear->isApprox(*first)) {
      EXPECT_TRUE(robot->InCollision(contact, object, world));  // no way around: the contact collides
      continue;
    }
    ++around;
    EXPECT_LT((robot->ForwardKinematics(*clear)[0] - robot->ForwardKinematics(*first)[0]).norm(), 1e-8);
    for (const auto& e : robot->VisualGeometry(*clear)) {
      if (e.link == "index_mid") {
        EXPECT_GT((e.pose.position - world.centre).norm(), world.radius);
      }
    }
    EXPECT_FALSE(robot->InCollision(contact, object, world));
    EXPECT_TRUE(robot->InverseKinematics(contact, object)->isApprox(*first));
  }
  EXPECT_GT(checked, 5);
  EXPECT_GT(around, 0) << "of " << checked << " contacts";
}

TEST(UrdfHand, DrawsItsLinksFromTheUrdfsVisualElements) {
  const auto robot = Make("urdf_hand", HandConfig());
  ASSERT_TRUE(robot->GetCapabilities().visual_geometry);
  VectorX q = VectorX::Zero(7);
  const auto rest = robot->VisualGeometry(q);
  // Visual elements where a link has them (palm, index_mid's mesh), its collision elements otherwise.
  ASSERT_EQ(rest.size(), 10u);
  q << 0.1, 0.3, 0.4, 0.3, 0.2, 0.01, 0.5;
  const auto bent = robot->VisualGeometry(q);
  ASSERT_EQ(bent.size(), rest.size());
  int meshes = 0;
  for (std::size_t i = 0; i < rest.size(); ++i) {
    EXPECT_EQ(bent[i].link, rest[i].link);
    if (rest[i].link == "palm") {
      EXPECT_EQ(rest[i].finger, -1);
      EXPECT_TRUE(rest[i].pose.position.isApprox(Vector3(0, 0, -0.08)));
    }
    if (rest[i].link == "thumb_tip") {
      EXPECT_EQ(rest[i].finger, 1);
    }
    if (rest[i].kind == VisualElement::Kind::kMeshFile) {
      ++meshes;
      EXPECT_EQ(rest[i].link, "index_mid");
      EXPECT_EQ(rest[i].finger, 0);
      EXPECT_EQ(rest[i].mesh_file, kFixtures + "/tip.stl");
      EXPECT_TRUE(rest[i].mesh_scale.isApprox(Vector3::Constant(0.001)));
    }
  }
  EXPECT_EQ(meshes, 1);
}

TEST(UrdfHand, ExportsJointsWithTheContactForceOffset) {
  const auto robot = Make("urdf_hand", HandConfig());
  ASSERT_TRUE(robot->GetCapabilities().joint_export);
  VectorX q = VectorX::Zero(7);
  q << 0.1, 0.3, 0.4, 0.3, 0.2, 0.01, 0.5;
  const auto tips = robot->ForwardKinematics(q);
  ExecutionStep step;
  step.contacts = Contacts({ContactPoint(tips[0], Vector3::UnitX()), std::nullopt});
  const JointTrajectory t = robot->ExportJointTrajectory({step});
  ASSERT_EQ(t.positions.size(), 1u);
  ASSERT_EQ(t.joint_names, robot->JointNames());
  // Finger 0 aims 1 mm (1 N / 1000 N/m) inside the object along +x; finger 1 rests.
  const auto at = robot->ForwardKinematics(t.positions[0]);
  EXPECT_NEAR((at[0] - (tips[0] + 0.001 * Vector3::UnitX())).norm(), 0, 1e-8);
  EXPECT_TRUE(t.positions[0].tail(3).isZero());
}

}  // namespace
}  // namespace dexplan
