#include "dexplan/sdk/solvers.h"

#include <gtest/gtest.h>

#include <Eigen/QR>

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

TEST(Nnls, NearlyDependentColumnsStillMeetTheKktConditions) {
  // Pairs of columns a few 1e-6 apart: the Gram factor's diagonal spreads past 1e4, and the QR decides.
  Rng rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    const int m = 6, half = 3 + static_cast<int>(rng.UniformInt(6));
    Eigen::MatrixXd A(m, 2 * half);
    for (int j = 0; j < half; ++j) {
      for (int i = 0; i < m; ++i) {
        A(i, 2 * j) = rng.Normal();
        A(i, 2 * j + 1) = A(i, 2 * j) + 1e-6 * rng.Normal();
      }
    }
    Eigen::VectorXd b(m);
    for (int i = 0; i < m; ++i) b[i] = rng.Normal();
    const NnlsResult r = SolveNnls(A, b);
    ASSERT_TRUE(r.converged) << "trial " << trial;
    const Eigen::VectorXd w = A.transpose() * (b - A * r.x);
    for (int j = 0; j < A.cols(); ++j) {
      ASSERT_GE(r.x[j], 0.0);
      EXPECT_LE(w[j], 1e-6) << "trial " << trial;
    }
  }
}

TEST(Nnls, RejectsMismatchedSizes) { EXPECT_THROW(SolveNnls(Eigen::MatrixXd::Ones(3, 2), Eigen::Vector2d(1, 1)), ContractError); }

}  // namespace
}  // namespace dexplan

namespace dexplan {
namespace {

TEST(Ldp, ProjectsTheOriginOntoAHalfSpace) {
  Eigen::MatrixXd G(1, 2);
  G << 1, 1;
  const LseiResult r = SolveLdp(G, Eigen::VectorXd::Constant(1, 2.0));
  ASSERT_TRUE(r.feasible);
  EXPECT_NEAR((r.x - Eigen::Vector2d(1, 1)).norm(), 0.0, 1e-10);
}

TEST(Ldp, DetectsInfeasibility) {
  Eigen::MatrixXd G(2, 1);
  G << 1, -1;
  EXPECT_FALSE(SolveLdp(G, Eigen::Vector2d(1, 1)).feasible);  // x >= 1 and -x >= 1
  EXPECT_TRUE(SolveLdp(G, Eigen::Vector2d(1, -2)).feasible);   // 1 <= x <= 2
}

TEST(Lsei, ProjectsATwistOntoAContactConstraint) {
  // min ||v - (1, 1, 1)|| s.t. v_z = 0 (a sticking normal) and v_x >= 2.
  const Eigen::MatrixXd E = Eigen::MatrixXd::Identity(3, 3);
  Eigen::MatrixXd C(1, 3), G(1, 3);
  C << 0, 0, 1;
  G << 1, 0, 0;
  const LseiResult r = SolveLsei(E, Eigen::Vector3d(1, 1, 1), C, Eigen::VectorXd::Zero(1), G, Eigen::VectorXd::Constant(1, 2));
  ASSERT_TRUE(r.feasible);
  EXPECT_NEAR((r.x - Eigen::Vector3d(2, 1, 0)).norm(), 0.0, 1e-10);
  EXPECT_NEAR(r.objective, std::sqrt(2.0), 1e-10);
}

TEST(Lsei, HandlesRankDeficientAndInconsistentEqualities) {
  const Eigen::MatrixXd E = Eigen::MatrixXd::Identity(3, 3);
  Eigen::MatrixXd C(3, 3);
  C << 1, 0, 0, 2, 0, 0, 0, 1, 0;  // rows 1 and 2 are parallel
  const LseiResult ok = SolveLsei(E, Eigen::Vector3d(5, 5, 5), C, Eigen::Vector3d(1, 2, 3), Eigen::MatrixXd(0, 3),
                                  Eigen::VectorXd(0));
  ASSERT_TRUE(ok.feasible);
  EXPECT_NEAR((ok.x - Eigen::Vector3d(1, 3, 5)).norm(), 0.0, 1e-10);
  const LseiResult bad = SolveLsei(E, Eigen::Vector3d(5, 5, 5), C, Eigen::Vector3d(1, 3, 3), Eigen::MatrixXd(0, 3),
                                   Eigen::VectorXd(0));
  EXPECT_FALSE(bad.feasible);
}

TEST(Lsei, ObjectiveBlindDirectionsAreRegularised) {
  // E sees only x; the minimum-norm choice for y is 0.
  Eigen::MatrixXd E(1, 2);
  E << 1, 0;
  Eigen::MatrixXd G(1, 2);
  G << 0, 1;
  const LseiResult r = SolveLsei(E, Eigen::VectorXd::Constant(1, 3), Eigen::MatrixXd(0, 2), Eigen::VectorXd(0), G,
                                 Eigen::VectorXd::Constant(1, -1));
  ASSERT_TRUE(r.feasible);
  EXPECT_NEAR(r.x[0], 3.0, 1e-8);
  EXPECT_NEAR(r.x[1], 0.0, 1e-6);
}

TEST(Lsei, ADiagonalObjectiveGivesTheSameSolutionAsTheGeneralPath) {
  // |D x - f| = |Q (D x - f)| for an orthogonal Q: the first takes the least-distance shortcut, the second the
  // general factorisation of the objective; both must find the same x.
  Rng rng(23);
  int feasible = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 3 + static_cast<int>(rng.UniformInt(20));
    const int equalities = static_cast<int>(rng.UniformInt(static_cast<std::size_t>(n)));
    const int inequalities = static_cast<int>(rng.UniformInt(static_cast<std::size_t>(2 * n)));
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n, n), C(equalities, n), G(inequalities, n), Q(n, n);
    Eigen::VectorXd f(n), d(equalities), h(inequalities);
    for (int j = 0; j < n; ++j) {
      D(j, j) = 0.1 + rng.Uniform01();
      f[j] = rng.Normal();
      for (int i = 0; i < n; ++i) Q(i, j) = rng.Normal();
      for (int i = 0; i < equalities; ++i) C(i, j) = rng.Normal();
      for (int i = 0; i < inequalities; ++i) G(i, j) = rng.Normal();
    }
    for (int i = 0; i < equalities; ++i) d[i] = rng.Normal();
    for (int i = 0; i < inequalities; ++i) h[i] = rng.Normal();
    const Eigen::MatrixXd orthogonal = Eigen::HouseholderQR<Eigen::MatrixXd>(Q).householderQ();
    const LseiResult shortcut = SolveLsei(D, f, C, d, G, h);
    const LseiResult general = SolveLsei(orthogonal * D, orthogonal * f, C, d, G, h);
    ASSERT_EQ(shortcut.feasible, general.feasible) << "trial " << trial;
    if (!shortcut.feasible) continue;
    ++feasible;
    EXPECT_NEAR((shortcut.x - general.x).norm(), 0.0, 1e-6 * std::max(1.0, general.x.norm())) << "trial " << trial;
    EXPECT_NEAR(shortcut.objective, general.objective, 1e-6 * std::max(1.0, general.objective)) << "trial " << trial;
  }
  EXPECT_GT(feasible, 50);
}

TEST(Lsei, LargeProblemsUseTheHeapPath) {
  const int n = 40;
  const Eigen::MatrixXd E = Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd G = Eigen::MatrixXd::Identity(n, n);
  const LseiResult r = SolveLsei(E, -Eigen::VectorXd::Ones(n), Eigen::MatrixXd(0, n), Eigen::VectorXd(0), G,
                                 Eigen::VectorXd::Zero(n));
  ASSERT_TRUE(r.feasible);
  EXPECT_NEAR(r.x.norm(), 0.0, 1e-10);
}

}  // namespace
}  // namespace dexplan
