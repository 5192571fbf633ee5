#include "dexplan/sdk/math.h"

#include <gtest/gtest.h>

#include "dexplan/sdk/random.h"

namespace dexplan {
namespace {

Twist RandomTwist(Rng& rng, double scale) {
  Twist t;
  for (int i = 0; i < 6; ++i) t[i] = scale * rng.Normal();
  return t;
}

TEST(Se3, ExpAndLogAreInverse) {
  Rng rng(3);
  for (int i = 0; i < 200; ++i) {
    const Twist t = RandomTwist(rng, 0.8);
    if (t.tail<3>().norm() >= M_PI) continue;
    const Twist back = LogPose(ExpTwist(t));
    EXPECT_NEAR((back - t).norm(), 0.0, 1e-9) << t.transpose();
  }
  EXPECT_NEAR((LogPose(ExpTwist(Twist::Zero()))).norm(), 0.0, 1e-15);
}

TEST(Se3, ExpOfAPureRotationAboutAnOffsetAxisIsAScrew) {
  // Rotating by 90 degrees about the z axis through (1, 0, 0): v = -w x q = (0, -1, 0) for w = (0, 0, pi/2).
  Twist t;
  t << 0, -M_PI / 2, 0, 0, 0, M_PI / 2;
  const Pose p = ExpTwist(t);
  EXPECT_NEAR((p.position - Vector3(1, -1, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(AngleBetween(p.orientation, Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Vector3::UnitZ()))), 0.0, 1e-12);
}

TEST(Se3, IntegrationFollowsTheBodyTwistAndSmallStepsMatchTheVelocity) {
  Rng rng(4);
  Pose x(Vector3(1, 2, 3), rng.UniformRotation());
  const Twist t = RandomTwist(rng, 1.0);
  const double h = 1e-6;
  const Pose y = IntegrateBodyTwist(x, h * t);
  // World velocity of the origin is R v; angular velocity R w.
  EXPECT_NEAR(((y.position - x.position) / h - x.Rotation() * t.head<3>()).norm(), 0.0, 1e-5);
}

TEST(Se3, AdjointMapsTwistsBetweenFrames) {
  Rng rng(5);
  const Pose a(Vector3(0.3, -1, 2), rng.UniformRotation());
  const Twist t = RandomTwist(rng, 0.3);
  // a * exp(t) * a^-1 = exp(Ad_a t)
  const Pose lhs = a * ExpTwist(t) * a.Inverse();
  const Pose rhs = ExpTwist(Adjoint(a) * t);
  EXPECT_NEAR((lhs.position - rhs.position).norm(), 0.0, 1e-12);
  EXPECT_NEAR(AngleBetween(lhs.orientation, rhs.orientation), 0.0, 1e-9);
}

TEST(Se3, BodyTwistTowardsIsZeroOnlyAtTheTarget) {
  Rng rng(6);
  const Pose a(Vector3(1, 0, 0), rng.UniformRotation());
  EXPECT_NEAR(BodyTwistTowards(a, a).norm(), 0.0, 1e-12);
  const Pose b(Vector3(1, 2, 0), a.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Vector3::UnitX())));
  const Twist t = BodyTwistTowards(a, b);
  EXPECT_NEAR((a.Rotation() * t.head<3>() - Vector3(0, 2, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((t.tail<3>() - Vector3(0.5, 0, 0)).norm(), 0.0, 1e-12);
}

TEST(Se3, DistanceAndSteering) {
  const Pose a;
  const Pose b(Vector3(3, 4, 0), Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Vector3::UnitZ())));
  EXPECT_NEAR(PoseDistance(a, b, 2.0, 0.5), 2 * 5 + 0.5 * 1.0, 1e-12);
  const Pose s = SteerTowards(a, b, 1.0, 0.25);
  EXPECT_NEAR(s.position.norm(), 1.0, 1e-12);
  EXPECT_NEAR(AngleBetween(a.orientation, s.orientation), 0.25, 1e-12);
  const Pose reached = SteerTowards(a, b, 10, 10);
  EXPECT_NEAR((reached.position - b.position).norm(), 0.0, 1e-12);
  EXPECT_NEAR(AngleBetween(a.orientation, Eigen::Quaterniond(-1, 0, 0, 0)), 0.0, 1e-12);  // q and -q
}

TEST(AngleBetween, IsExactlyZeroBetweenARotationAndItself) {
  // The verifier requires a relocation to leave the object exactly where it is (within 1e-9): the angle between a
  // rotation and itself must not come out as acos(1 - eps) ~ 1e-8.
  Rng rng(7);
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Quaterniond q = rng.UniformRotation();
    EXPECT_EQ(AngleBetween(q, q), 0.0);
    EXPECT_EQ(PoseDistance(Pose(Vector3(1, 2, 3), q), Pose(Vector3(1, 2, 3), q), 1.0, 1.0), 0.0);
    EXPECT_NEAR(AngleBetween(q, Eigen::Quaterniond(-q.coeffs())), 0.0, 1e-15);  // q and -q
  }
  const Eigen::Quaterniond a(Eigen::AngleAxisd(0.3, Vector3(1, 2, 2).normalized()));
  const Eigen::Quaterniond b = a * Eigen::Quaterniond(Eigen::AngleAxisd(1e-7, Vector3::UnitX()));
  EXPECT_NEAR(AngleBetween(a, b), 1e-7, 1e-15);
  EXPECT_NEAR(AngleBetween(a, a * Eigen::Quaterniond(Eigen::AngleAxisd(M_PI - 1e-3, Vector3::UnitY()))), M_PI - 1e-3, 1e-12);
}

}  // namespace
}  // namespace dexplan
