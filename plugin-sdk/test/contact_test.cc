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
