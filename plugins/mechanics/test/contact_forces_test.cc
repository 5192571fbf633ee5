// The shared contact-force code of the mechanics plugins (common/contact_forces.h), tested directly: the generators
// are the SDK's, the contact roles follow the mode and the twist, and the fast dual solver of the minimum-norm forces
// (equation 1) agrees with SolveLsei.
#include <gtest/gtest.h>

#include <dexplan/sdk/contact.h>
#include <dexplan/sdk/random.h>
#include <dexplan/sdk/solvers.h>

#include "contact_forces.h"
#include "scenes.h"

namespace {

namespace dm = dexplan::mechanics;
using namespace scenes;

TEST(Generators, AreTheSdkContactWrenchGenerators) {
  dm::ConeTable cones;
  for (int edges : {3, 4, 7}) {
    cones.Reset(edges);
    dm::GeneratorSet set;
    const ContactPoint c(Vector3(0.3, -0.2, 0.5), Vector3(1, -2, 0.5).normalized());
    set.AddCone(c, 0.7, cones);
    set.AddCone(c, 0.0, cones);
    set.AddNone();
    ASSERT_EQ(set.columns(), edges + 1);
    EXPECT_EQ(Eigen::MatrixXd(set.matrix().leftCols(edges)), Eigen::MatrixXd(dexplan::ContactWrenchGenerators(c, 0.7, edges)));
    EXPECT_EQ(Eigen::MatrixXd(set.matrix().rightCols(1)), Eigen::MatrixXd(dexplan::ContactWrenchGenerators(c, 0.0, edges)));
    EXPECT_EQ(set.Count(2), 0);
  }
}

TEST(Roles, FollowTheModeAndTheTwist) {
  Scene s = CardSlidUnderFinger(0.8, 0.3);
  dm::EnvironmentContactState st = dm::ClassifyEnvironmentContact(s.query, 0, 1e-3);
  EXPECT_EQ(st.role, dm::ContactRole::kSliding);
  EXPECT_NEAR((st.slide - Vector3::UnitX()).norm(), 0.0, 1e-12);
  EXPECT_EQ(st.signs, (SlidingDirection{1, 0}));
  // Sticking in the mode, sliding under the twist: sliding, with the twist's direction and signs.
  s.query.environment_mode = ContactMode::AllSticking(4);
  st = dm::ClassifyEnvironmentContact(s.query, 0, 1e-3);
  EXPECT_EQ(st.role, dm::ContactRole::kSliding);
  EXPECT_EQ(st.signs, (SlidingDirection{1, 0}));
  // A slow twist (below the tolerance) sticks.
  s.query.object_twist *= 1e-4;
  EXPECT_EQ(dm::ClassifyEnvironmentContact(s.query, 0, 1e-3).role, dm::ContactRole::kSticking);
  // CS-only: the twist decides; no sign constraints.
  s.query.environment_mode = ContactMode::AllContacting(4);
  s.query.object_twist << 0, -2, 0, 0, 0, 0;
  st = dm::ClassifyEnvironmentContact(s.query, 0, 1e-3);
  EXPECT_EQ(st.role, dm::ContactRole::kSliding);
  EXPECT_TRUE(st.cs_only);
  EXPECT_NEAR((st.slide + Vector3::UnitY()).norm(), 0.0, 1e-12);
  // A sliding mode with a still contact: the direction of the mode's signs.
  s.query.environment_mode = ContactMode(std::vector<ContactState>(4), std::vector<SlidingDirection>(4, {-1, 1}));
  s.query.object_twist.setZero();
  st = dm::ClassifyEnvironmentContact(s.query, 0, 1e-3);
  EXPECT_NEAR((st.slide - Vector3(-1, 1, 0).normalized()).norm(), 0.0, 1e-12);
  // Separating.
  s.query.environment_mode.states[1] = ContactState::kSeparating;
  EXPECT_EQ(dm::ClassifyEnvironmentContact(s.query, 1, 1e-3).role, dm::ContactRole::kSeparating);
}

TEST(MinimumNorm, TheDualNewtonSolverAgreesWithSolveLsei) {
  dexplan::Rng rng(7);
  dm::ConeTable cones;
  cones.Reset(4);
  int dual_converged = 0, problems = 0;
  for (int trial = 0; trial < 300; ++trial) {
    dm::GeneratorSet set;
    const int contacts = 1 + static_cast<int>(rng.UniformInt(14));
    for (int k = 0; k < contacts; ++k) {
      const Vector3 p(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1));
      const Vector3 n = Vector3(rng.Normal(), rng.Normal(), rng.Normal()).normalized();
      if (rng.Bernoulli(0.2)) {
        set.AddSliding(ContactPoint(p, n), rng.Uniform(0, 1), dexplan::ContactFrameRotation(n).col(0));
      } else {
        set.AddCone(ContactPoint(p, n), rng.Bernoulli(0.1) ? 0.0 : rng.Uniform(0.05, 1.0), cones);
      }
    }
    // A wrench the contacts can balance: W lambda for sparse random lambda >= 0.
    Eigen::VectorXd truth = Eigen::VectorXd::Zero(set.columns());
    for (Eigen::Index j = 0; j < truth.size(); ++j) truth[j] = rng.Bernoulli(0.3) ? rng.Uniform(0, 2) : 0.0;
    const Wrench external = -set.Apply(truth);
    if (external.norm() < 1e-6) continue;
    ++problems;
    Eigen::VectorXd dual, lsei;
    ASSERT_TRUE(dm::MinimumNormWeightsLsei(set, external, 1e-7, lsei)) << "trial " << trial;
    if (!dm::MinimumNormWeightsDual(set, external, dual)) continue;
    ++dual_converged;
    EXPECT_LE((set.Apply(dual) + external).norm(), 1e-9 * external.norm()) << "trial " << trial;
    EXPECT_GE(dual.minCoeff(), 0.0);
    EXPECT_NEAR((dual - lsei).norm(), 0.0, 1e-6 * std::max(1.0, lsei.norm())) << "trial " << trial;
    EXPECT_LE(dual.norm(), truth.norm() + 1e-9);  // minimum norm
  }
  EXPECT_GE(dual_converged, problems * 97 / 100) << dual_converged << " of " << problems;
  // Both used through MinimumNormWeights, which falls back to SolveLsei: always found.
}

TEST(StaticBalance, TheQuickImbalanceTestNeverChangesTheVerdict) {
  // Random contacts, many all on one side of the object (where the quick test rejects), against random external
  // wrenches: SolveStaticBalance must agree with the NNLS residual alone.
  dexplan::Rng rng(11);
  dm::ConeTable cones;
  cones.Reset(4);
  int feasible = 0, infeasible = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    dm::GeneratorSet set;
    const int contacts = 1 + static_cast<int>(rng.UniformInt(5));
    const bool one_side = rng.Bernoulli(0.5);
    for (int k = 0; k < contacts; ++k) {
      Vector3 p(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1));
      Vector3 n = Vector3(rng.Normal(), rng.Normal(), rng.Normal()).normalized();
      if (one_side) {
        p.z() = -1.0;  // underneath, pushing up
        n = Vector3(0.3 * rng.Normal(), 0.3 * rng.Normal(), 1.0).normalized();
      }
      set.AddCone(ContactPoint(p, n), rng.Uniform(0.0, 1.0), cones);
    }
    Wrench external;
    external << rng.Normal(), rng.Normal(), rng.Normal(), 0.2 * rng.Normal(), 0.2 * rng.Normal(), 0.2 * rng.Normal();
    if (rng.Bernoulli(0.3)) external.tail<3>().setZero();
    if (rng.Bernoulli(0.3)) external.head<3>().setZero();
    if (external.norm() == 0.0) continue;
    for (const double tolerance : {1e-7, 0.05}) {
      Eigen::VectorXd lambda, reference;
      const bool verdict = dm::SolveStaticBalance(set, external, tolerance, lambda);
      const double r = dexplan::SolveNnlsInto(set.matrix(), -external, reference);
      const double residual = r >= 0.0 ? r : -(r + 1.0);
      EXPECT_EQ(verdict, residual <= tolerance * external.norm()) << "trial " << trial << ", residual " << residual;
      (verdict ? feasible : infeasible)++;
    }
  }
  EXPECT_GT(feasible, 200);
  EXPECT_GT(infeasible, 200);
}

}  // namespace
