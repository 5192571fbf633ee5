#include "dexplan/sdk/contact.h"

#include <gtest/gtest.h>

namespace dexplan {
namespace {

TEST(ContactFrame, ThirdColumnIsTheNormal) {
  for (const Vector3& n : {Vector3(0, 0, 1), Vector3(0, 0, -1), Vector3(1, 0, 0), Vector3(1, 2, -3).normalized()}) {
    const Matrix3 r = ContactFrameRotation(n);
    EXPECT_NEAR((r.col(2) - n).norm(), 0.0, 1e-12);
    EXPECT_NEAR((r.transpose() * r - Matrix3::Identity()).norm(), 0.0, 1e-12);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
  }
}

TEST(FrictionCone, EdgesAreOnTheCone) {
  const auto e = FrictionConeEdges(0.5, 4);
  ASSERT_EQ(e.cols(), 4);
  for (int k = 0; k < 4; ++k) {
    EXPECT_DOUBLE_EQ(e(2, k), 1.0);
    EXPECT_NEAR(e.col(k).head<2>().norm(), 0.5, 1e-12);
  }
  EXPECT_NEAR(e(0, 0), 0.5, 1e-12);  // the first edge is along the contact frame's x axis
}

TEST(ContactWrenches, ForceAndTorqueOfAPushAtAnOffset) {
  const ContactPoint c(Vector3(1, 0, 0), Vector3(0, 0, 1));
  const auto w = ContactWrenchGenerators(c, 0.0);
  ASSERT_EQ(w.cols(), 1);
  Wrench expected;
  expected << 0, 0, 1, 0, -1, 0;  // p x f = (1,0,0) x (0,0,1) = (0,-1,0)
  EXPECT_NEAR((w.col(0) - expected).norm(), 0.0, 1e-12);
}

TEST(WorldWrench, GravityInATiltedObjectFrame) {
  Pose pose;
  pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Vector3::UnitX()));
  Wrench g;
  g << 0, 0, -1, 0, 0, 0;
  const Wrench w = WorldWrenchInObjectFrame(g, pose);
  EXPECT_NEAR((w.head<3>() - Vector3(0, -1, 0)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace dexplan

namespace dexplan {
namespace {

TEST(ContactJacobian, GivesThePointVelocityInTheContactFrame) {
  const ContactPoint c(Vector3(0.5, 0.2, -0.5), Vector3(0, 0, 1));
  Twist t;
  t << 1, 2, 3, 0.1, -0.2, 0.3;
  const Vector3 point_velocity = t.head<3>() + t.tail<3>().cross(c.position);
  const Matrix3 r = ContactFrameRotation(c.normal);
  EXPECT_NEAR((ContactJacobian(c) * t - r.transpose() * point_velocity).norm(), 0.0, 1e-12);
  EXPECT_NEAR(ContactNormalRow(c) * t - c.normal.dot(point_velocity), 0.0, 1e-12);
  // The transpose is the grasp map: a normal unit force at the contact.
  const Wrench w = ContactJacobian(c).transpose() * Vector3(0, 0, 1);
  EXPECT_NEAR((w.head<3>() - c.normal).norm(), 0.0, 1e-12);
  EXPECT_NEAR((w.tail<3>() - c.position.cross(c.normal)).norm(), 0.0, 1e-12);
}

TEST(ContactModels, PatchIsAnEquilateralTriangleOnTheFingertipSphere) {
  const ContactPoint c(Vector3(0, 0, 0.5), Vector3(0, 0, -1));
  const auto pts = PatchContactPoints(c, 0.1);
  ASSERT_EQ(pts.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR((pts[i].position - c.position).norm(), 0.1, 1e-12);  // on the sphere about the contact
    EXPECT_NEAR((pts[i].position - c.position).dot(c.normal), 0.0, 1e-12);  // perpendicular to the normal
    EXPECT_EQ(pts[i].normal, c.normal);
    EXPECT_NEAR((pts[i].position - pts[(i + 1) % 3].position).norm(), 0.1 * std::sqrt(3.0), 1e-12);
  }
  const auto line = LineContactPoints(c, Vector3(1, 0, 0.3), 0.4);
  ASSERT_EQ(line.size(), 2u);
  EXPECT_NEAR((line[1].position - line[0].position - Vector3(0.4, 0, 0)).norm(), 0.0, 1e-12);
}

TEST(ModeOfVelocity, LiftSeparatesSlideSlidesStillSticks) {
  std::vector<ContactPoint> corners;  // a box's bottom corners on a table
  for (double x : {-0.05, 0.05}) {
    for (double y : {-0.05, 0.05}) corners.emplace_back(Vector3(x, y, -0.05), Vector3::UnitZ());
  }
  Twist lift;
  lift << 0, 0, 0.01, 0, 0, 0;
  Twist slide;
  slide << 0.01, 0, 0, 0, 0, 0;
  const ContactMode up = ModeOfVelocity(corners, lift, 1e-3);
  const ContactMode along = ModeOfVelocity(corners, slide, 1e-3);
  const ContactMode still = ModeOfVelocity(corners, Twist::Zero(), 1e-3);
  for (std::size_t i = 0; i < corners.size(); ++i) {
    EXPECT_FALSE(up.IsContacting(i));
    EXPECT_TRUE(along.IsContacting(i));
    EXPECT_FALSE(along.sliding[i].IsSticking());
    EXPECT_TRUE(still.sliding[i].IsSticking());
  }
}

}  // namespace
}  // namespace dexplan
