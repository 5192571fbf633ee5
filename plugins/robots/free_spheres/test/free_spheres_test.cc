// free_spheres through the real loader: force models, workspaces, collision.
#include <gtest/gtest.h>

#include <dexplan/sdk/plugin_library.h>
#include <dexplan/sdk/robot.h>

#include "robot_test_support.h"

namespace dexplan {
namespace {

using robot_test::FloorWorld;
using robot_test::With;

PluginPtr<Robot> Make(const Config& config) { return robot_test::Make("free_spheres", config); }

TEST(FreeSpheres, PatchAndPointForceModels) {
  auto patch = Make(With({{"fingers", Config::Int(2)}, {"radius", Config::Double(0.15)}}));
  RobotContacts contacts(2);
  contacts.fingers[1] = ContactPoint(Vector3(0.5, 0, 0), Vector3(-1, 0, 0));
  const auto points = patch->PointContacts(contacts, Pose());
  ASSERT_EQ(points.size(), 3u);
  for (const auto& p : points) {
    EXPECT_NEAR((p.position - contacts.fingers[1]->position).norm(), 0.15, 1e-12);
    EXPECT_EQ(p.normal, Vector3(-1, 0, 0));
  }
  auto point = Make(With({{"contact", Config::String("point")}}));
  RobotContacts one(1);
  one.fingers[0] = contacts.fingers[1];
  EXPECT_EQ(point->PointContacts(one, Pose()).size(), 1u);
  EXPECT_EQ(point->FingerContactModel(0), ContactModel::kPoint);
}

TEST(FreeSpheres, WorkspaceBoxesLimitReachAndSurfacePoints) {
  Config boxes = Config::List({Config::Vector((Eigen::VectorXd(6) << -1, 0, -1, 1, -1, 1).finished()),
                               Config::Vector((Eigen::VectorXd(6) << 0, 1, -1, 1, -1, 1).finished())});
  auto robot = Make(With({{"fingers", Config::Int(2)}, {"workspaces", boxes}}));
  RobotContacts contacts(2);
  contacts.fingers[0] = ContactPoint(Vector3(-0.5, 0, 0), Vector3(1, 0, 0));
  contacts.fingers[1] = ContactPoint(Vector3(0.5, 0, 0), Vector3(-1, 0, 0));
  EXPECT_TRUE(robot->IsReachable(contacts, Pose()));
  const auto q = robot->InverseKinematics(contacts, Pose());
  ASSERT_TRUE(q.has_value());
  EXPECT_EQ(robot->ForwardKinematics(*q)[1], Vector3(0.5, 0, 0));
  // Turned half a turn about z, each finger's point is in the other's box.
  Pose turned;
  turned.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Vector3::UnitZ()));
  EXPECT_FALSE(robot->IsReachable(contacts, turned));
  EXPECT_FALSE(robot->InverseKinematics(contacts, turned).has_value());
  const std::vector<ContactPoint> surface = {contacts.fingers[0].value(), contacts.fingers[1].value()};
  EXPECT_EQ(robot->ReachableSurfacePoints(0, Pose(), surface), std::vector<int>{0});
  EXPECT_EQ(robot->ReachableSurfacePoints(1, Pose(), surface), std::vector<int>{1});
  // An inactive finger rests at its box centre.
  RobotContacts none(2);
  EXPECT_EQ(robot->ForwardKinematics(*robot->InverseKinematics(none, Pose()))[1], Vector3(0.5, 0, 0));
}

TEST(FreeSpheres, BallsCollideWithTheEnvironment) {
  auto robot = Make(With({{"radius", Config::Double(0.1)}}));
  const FloorWorld floor;
  RobotContacts contacts(1);
  contacts.fingers[0] = ContactPoint(Vector3(0, 0, -0.5), Vector3(0, 0, 1));
  Pose high(Vector3(0, 0, 0.7), Eigen::Quaterniond::Identity());  // the ball is at z = 0.2
  EXPECT_FALSE(robot->InCollision(contacts, high, floor));
  Pose low(Vector3(0, 0, 0.55), Eigen::Quaterniond::Identity());  // the ball is at z = 0.05
  EXPECT_TRUE(robot->InCollision(contacts, low, floor));
}

TEST(FreeSpheres, RejectsAWorkspaceCountThatDoesNotMatch) {
  Config boxes = Config::List({Config::Vector((Eigen::VectorXd(6) << -1, 0, -1, 1, -1, 1).finished())});
  auto robot = PluginLibrary::Load(DEXPLAN_ROBOT_LIBRARY)->CreateAs<Robot>("free_spheres");
  EXPECT_THROW(robot->Configure(With({{"fingers", Config::Int(2)}, {"workspaces", boxes}})), ConfigError);
}

}  // namespace
}  // namespace dexplan
