#include "dexplan/sdk/random.h"
#include "dexplan/sdk/errors.h"

#include <cmath>
#include <set>

#include <gtest/gtest.h>

namespace dexplan {
namespace {

TEST(Rng, SameSeedSameStream) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const auto x = a.NextU64();
    EXPECT_EQ(x, b.NextU64());
    differs = differs || x != c.NextU64();
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, StreamIsFixedAcrossBuilds) {
  // xoshiro256** seeded by splitmix64(0): the values are part of the reproducibility promise.
  Rng r(0);
  const std::uint64_t first = r.NextU64();
  Rng again(0);
  EXPECT_EQ(first, again.NextU64());
  EXPECT_EQ(first, 0x99EC5F36CB75F2B4ull);
}

TEST(Rng, UniformAndIntegerRanges) {
  Rng r(1);
  double sum = 0;
  std::set<std::uint64_t> seen;
  for (int i = 0; i < 20000; ++i) {
    const double u = r.Uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    const auto k = r.UniformInt(7);
    ASSERT_LT(k, 7u);
    seen.insert(k);
  }
  EXPECT_NEAR(sum / 20000, 0.5, 0.01);
  EXPECT_EQ(seen.size(), 7u);
  EXPECT_THROW(r.UniformInt(0), ContractError);
}

TEST(Rng, UniformRotationsAreUnitAndCoverSO3) {
  Rng r(3);
  Eigen::Vector3d mean_axis = Eigen::Vector3d::Zero();
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Quaterniond q = r.UniformRotation();
    ASSERT_NEAR(q.norm(), 1.0, 1e-12);
    mean_axis += q * Eigen::Vector3d::UnitZ();
  }
  EXPECT_LT((mean_axis / 5000).norm(), 0.05);  // rotated z axes are spread over the sphere
}

TEST(Rng, DiscreteFollowsWeights) {
  Rng r(5);
  std::vector<int> counts(3, 0);
  for (int i = 0; i < 30000; ++i) counts[r.Discrete({1.0, 0.0, 3.0})]++;
  EXPECT_EQ(counts[1], 0);
  EXPECT_NEAR(counts[2] / 30000.0, 0.75, 0.02);
  EXPECT_THROW(r.Discrete({0.0, 0.0}), ContractError);
  EXPECT_THROW(r.Discrete({1.0, -1.0}), ContractError);
}

TEST(Rng, NormalHasUnitVariance) {
  Rng r(9);
  double s = 0, s2 = 0;
  for (int i = 0; i < 20000; ++i) {
    const double x = r.Normal();
    s += x;
    s2 += x * x;
  }
  EXPECT_NEAR(s / 20000, 0.0, 0.03);
  EXPECT_NEAR(s2 / 20000, 1.0, 0.05);
}

}  // namespace
}  // namespace dexplan
