// The fingers over the tree: chains and joint order, fixed and mimic joints, forward kinematics, the Jacobian
// against finite differences, inverse kinematics under the limits, the reach grid, and bad fingertip configs.
#include "kinematics.h"

#include <gtest/gtest.h>

#include <dexplan/sdk/random.h>

#include "test_util.h"

namespace urdf_hand {
namespace {

using test::Fixture;
using test::Where;

std::vector<FingertipSpec> Tips() {
  FingertipSpec index;
  index.link = "index_tip";
  FingertipSpec thumb;
  thumb.link = "thumb_tip";
  thumb.patch = true;
  return {index, thumb};
}

Kinematics Hand(std::vector<JointValueSpec> values = {}, int samples = 3000) {
  return Kinematics(LoadModel(Fixture("two_finger.urdf"), Where()), Tips(), values, Where(), samples);
}

std::string ErrorOf(std::vector<FingertipSpec> tips, std::vector<JointValueSpec> values = {}) {
  try {
    Kinematics(LoadModel(Fixture("two_finger.urdf"), Where()), std::move(tips), values, Where(), 200);
  } catch (const dexplan::ConfigError& e) {
    return e.what();
  }
  return "";
}

VectorX RandomJoints(const Finger& f, dexplan::Rng& rng) {
  VectorX q(f.size());
  for (int k = 0; k < f.size(); ++k) q[k] = rng.Uniform(f.lower[k], f.upper[k]);
  return q;
}

TEST(UrdfKinematics, FingersJointsAndTheirOrder) {
  const Kinematics k = Hand();
  ASSERT_EQ(k.NumFingers(), 2);
  EXPECT_EQ(k.NumJoints(), 7);
  EXPECT_EQ(k.JointNames(), (std::vector<std::string>{"index_yaw", "index_proximal", "index_middle", "index_distal",
                                                      "thumb_rotation", "thumb_slide", "thumb_middle"}));
  EXPECT_EQ(k.finger(1).offset, 4);
  // Rest: zero clamped into the limits (index_middle's and index_distal's lower limits are 0).
  EXPECT_TRUE(k.Rest().isZero());
}

TEST(UrdfKinematics, ForwardKinematicsAtZeroAndWithMimicAndFixedJoints) {
  const Kinematics k = Hand();
  EXPECT_TRUE(k.Tip(0, VectorX::Zero(4)).isApprox(Vector3(0.02, 0, 0.105), 1e-12)) << k.Tip(0, VectorX::Zero(4)).transpose();
  // The thumb at zero: its distal joint mimics the middle one (0.8 * 0 + 0.05), and the slide adds its length.
  VectorX q = VectorX::Zero(3);
  q[1] = 0.01;
  const Vector3 tip = k.Tip(1, q);
  const Vector3 expected = Vector3(-0.02, 0, 0.01 + 0.005 + 0.01 + 0.03 + 0.03) +
                           0.02 * Vector3(std::sin(0.05), 0, std::cos(0.05));
  EXPECT_TRUE(tip.isApprox(expected, 1e-12)) << tip.transpose() << " vs " << expected.transpose();
  // Model values: the aux joint holds its configured value, the mimic follows its master.
  const Kinematics with = Hand({{"aux", 0.3, Where()}});
  VectorX hand = VectorX::Zero(7);
  hand[6] = 0.5;
  const VectorX v = with.ModelValues(hand);
  EXPECT_DOUBLE_EQ(v[with.model().FindJoint("aux")], 0.3);
  EXPECT_DOUBLE_EQ(v[with.model().FindJoint("thumb_distal")], 0.8 * 0.5 + 0.05);
  // Link frames agree with the fingertip chain.
  const auto frames = with.LinkFrames(v);
  const Vector3 thumb_tip = frames[static_cast<std::size_t>(with.model().FindLink("thumb_tip"))].translation();
  EXPECT_TRUE(thumb_tip.isApprox(with.Tip(1, hand.segment(4, 3)), 1e-12));
}

TEST(UrdfKinematics, JacobianMatchesFiniteDifferences) {
  const Kinematics k = Hand();
  dexplan::Rng rng(7);
  for (int f = 0; f < 2; ++f) {
    for (int trial = 0; trial < 200; ++trial) {
      const VectorX q = RandomJoints(k.finger(f), rng);
      Jacobian j;
      k.Tip(f, q, &j);
      ASSERT_EQ(j.cols(), q.size());
      for (Eigen::Index c = 0; c < q.size(); ++c) {
        const double h = 1e-6;
        VectorX a = q, b = q;
        a[c] += h;
        b[c] -= h;
        const Vector3 numeric = (k.Tip(f, a) - k.Tip(f, b)) / (2 * h);
        EXPECT_LT((numeric - j.col(c)).norm(), 1e-8) << "finger " << f << " joint " << c;
      }
    }
  }
}

// A redundant finger (the index has more joints than the 3 of a position) has many solutions: Solutions gives
// several, distinct, each within limits and on the target, the seeded one first; none for a target out of reach.
TEST(UrdfKinematics, SolutionsAreDistinctAndOnTheTarget) {
  const Kinematics k = Hand({}, 20000);
  dexplan::Rng rng(5);
  int several = 0;
  for (int t = 0; t < 50; ++t) {
    const VectorX seed = RandomJoints(k.finger(0), rng);
    const Vector3 target = k.Tip(0, seed);
    const std::vector<VectorX> all = k.Solutions(0, target, &seed, 4);
    ASSERT_FALSE(all.empty());
    EXPECT_LE(all.size(), 4u);
    EXPECT_LT((all.front() - seed).norm(), 1e-3);  // from the seed, which is a solution itself
    for (std::size_t i = 0; i < all.size(); ++i) {
      EXPECT_TRUE(k.WithinLimits(0, all[i]));
      EXPECT_LT((k.Tip(0, all[i]) - target).norm(), 1e-9);
      for (std::size_t j = 0; j < i; ++j) EXPECT_GT((all[i] - all[j]).norm(), 1e-3);
    }
    several += all.size() > 1 ? 1 : 0;
  }
  EXPECT_GE(several, 25);
  EXPECT_TRUE(k.Solutions(0, Vector3(1, 0, 0), nullptr, 4).empty());
}

TEST(UrdfKinematics, InverseKinematicsFindsReachableTargetsWithinLimits) {
  const Kinematics k = Hand({}, 20000);
  dexplan::Rng rng(11);
  for (int f = 0; f < 2; ++f) {
    int found = 0;
    const int trials = 1000;
    for (int t = 0; t < trials; ++t) {
      const Vector3 target = k.Tip(f, RandomJoints(k.finger(f), rng));
      const auto q = k.Solve(f, target);
      if (!q) continue;
      ++found;
      EXPECT_TRUE(k.WithinLimits(f, *q));
      EXPECT_LT((k.Tip(f, *q) - target).norm(), 1e-9);
    }
    EXPECT_GE(found, trials * 995 / 1000) << "finger " << f;
  }
  // Far away and non-finite targets are rejected.
  EXPECT_FALSE(k.Solve(0, Vector3(1, 0, 0)));
  EXPECT_FALSE(k.Solve(0, Vector3(std::nan(""), 0, 0)));
  // Deterministic.
  const Vector3 target = k.Tip(0, k.finger(0).rest);
  EXPECT_EQ(*k.Solve(0, target + Vector3(0.001, 0, -0.002)), *k.Solve(0, target + Vector3(0.001, 0, -0.002)));
}

TEST(UrdfKinematics, CeresAloneSolvesUnderTheBounds) {
  const Kinematics k = Hand();
  dexplan::Rng rng(3);
  IkOptions ceres_only;
  ceres_only.use_dls = false;
  int found = 0;
  for (int t = 0; t < 100; ++t) {
    const Vector3 target = k.Tip(0, RandomJoints(k.finger(0), rng));
    if (auto q = k.Solve(0, target, nullptr, ceres_only)) {
      ++found;
      EXPECT_TRUE(k.WithinLimits(0, *q));
    }
  }
  EXPECT_GE(found, 90);
}

TEST(UrdfKinematics, ReachGridHoldsTheSampledPointsAndRejectsFarOnes) {
  dexplan::Rng rng(5);
  std::vector<Vector3> points;
  for (int i = 0; i < 2000; ++i) points.emplace_back(rng.Uniform(0, 1), rng.Uniform(0, 1), 0.0);
  const ReachGrid grid(points, 20);
  for (const Vector3& p : points) EXPECT_TRUE(grid.MayReach(p));
  EXPECT_TRUE(grid.MayReach(Vector3(0.5, 0.5, 0.04)));   // within the dilation
  EXPECT_FALSE(grid.MayReach(Vector3(0.5, 0.5, 0.3)));   // off the sampled plane by many cells
  EXPECT_FALSE(grid.MayReach(Vector3(5, 0, 0)));
  const Kinematics k = Hand();
  EXPECT_GT(k.finger(0).reach.marked(), 0u);
}

TEST(UrdfKinematics, BadFingertipsAndJointValuesAreNamed) {
  auto tips = Tips();
  tips[0].link = "index_tp";
  EXPECT_NE(ErrorOf(tips).find("fingertip link 'index_tp' is not in"), std::string::npos);
  EXPECT_NE(ErrorOf(tips).find("did you mean 'index_tip'?"), std::string::npos) << ErrorOf(tips);
  tips = Tips();
  tips[1].link = "index_mid";
  EXPECT_NE(ErrorOf(tips).find("are on one chain"), std::string::npos) << ErrorOf(tips);
  tips = Tips();
  tips[0].radius = 0;
  EXPECT_NE(ErrorOf(tips).find("radius"), std::string::npos);
  tips = Tips();
  tips[0].link = "palm";
  tips.pop_back();
  EXPECT_NE(ErrorOf(tips).find("has no moving joint of its own"), std::string::npos) << ErrorOf(tips);
  EXPECT_NE(ErrorOf(Tips(), {{"auxx", 0.1, Where()}}).find("joint 'auxx' is not in"), std::string::npos);
  EXPECT_NE(ErrorOf(Tips(), {{"index_middle", 0.1, Where()}}).find("is moved by fingertip 'index_tip'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Tips(), {{"index_tip_joint", 0.1, Where()}}).find("is fixed"), std::string::npos);
  tips = Tips();
  tips.pop_back();
  EXPECT_NE(ErrorOf(tips, {{"thumb_slide", 0.5, Where()}}).find("outside its limits"), std::string::npos);
  EXPECT_NE(ErrorOf(tips, {{"thumb_slide", 0.5, Where()}}).find("task.yaml:3:9"), std::string::npos);
  tips = Tips();
  tips[0].rest = VectorX::Zero(3);
  EXPECT_NE(ErrorOf(tips).find("has 3 values; its finger has 4 joints (index_yaw, "), std::string::npos) << ErrorOf(tips);
  tips[0].rest = VectorX::Constant(4, 2.0);
  EXPECT_NE(ErrorOf(tips).find("puts joint 'index_yaw' at 2.000000, outside its limits"), std::string::npos)
      << ErrorOf(tips);
}

TEST(UrdfKinematics, ConfiguredRestPostures) {
  auto tips = Tips();
  tips[0].rest = (VectorX(4) << 0.1, 0.5, 0.8, 0.6).finished();
  const Kinematics k(LoadModel(Fixture("two_finger.urdf"), Where()), tips, {}, Where(), 500);
  EXPECT_EQ(k.Rest().head(4), tips[0].rest);
  EXPECT_TRUE(k.Rest().tail(3).isZero());
}

}  // namespace
}  // namespace urdf_hand
