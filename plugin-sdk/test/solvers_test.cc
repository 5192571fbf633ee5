#include "dexplan/sdk/solvers.h"

#include <gtest/gtest.h>

#include "dexplan/sdk/random.h"
#include "dexplan/sdk/errors.h"

namespace dexplan {
namespace {

TEST(Nnls, UnconstrainedOptimumInsideTheOrthant) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(3, 3);
  const Eigen::Vector3d b(1, 2, 3);
  const NnlsResult r = SolveNnls(A, b);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR((r.x - b).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.residual, 0.0, 1e-12);
}

TEST(Nnls, ClampsNegativeComponents) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(3, 3);
  const NnlsResult r = SolveNnls(A, Eigen::Vector3d(1, -2, 3));
  EXPECT_NEAR((r.x - Eigen::Vector3d(1, 0, 3)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.residual, 2.0, 1e-12);
}

TEST(Nnls, SatisfiesTheKktConditionsOnRandomProblems) {
  Rng rng(11);
  for (int trial = 0; trial < 500; ++trial) {
    const int m = 6, n = 4 + static_cast<int>(rng.UniformInt(20));
    Eigen::MatrixXd A(m, n);
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < n; ++j) A(i, j) = rng.Normal();
    }
    Eigen::VectorXd b(m);
    for (int i = 0; i < m; ++i) b[i] = rng.Normal();
    const NnlsResult r = SolveNnls(A, b);
    ASSERT_TRUE(r.converged);
    const Eigen::VectorXd w = A.transpose() * (b - A * r.x);  // the negative gradient
    for (int j = 0; j < n; ++j) {
      ASSERT_GE(r.x[j], 0.0);
      if (r.x[j] > 1e-9) {
        EXPECT_NEAR(w[j], 0.0, 1e-7) << "trial " << trial;
      } else {
        EXPECT_LE(w[j], 1e-7) << "trial " << trial;
      }
    }
  }
}

TEST(Nnls, RejectsMismatchedSizes) { EXPECT_THROW(SolveNnls(Eigen::MatrixXd::Ones(3, 2), Eigen::Vector2d(1, 1)), ContractError); }

}  // namespace
}  // namespace dexplan
