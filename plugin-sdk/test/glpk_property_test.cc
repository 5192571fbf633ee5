// Property tests of the SDK's small solvers against GLPK (linked into this test binary only), on thousands of
// random friction-cone problems, degenerate cones included.
#include <glpk.h>

#include <cmath>

#include <gtest/gtest.h>

#include "dexplan/sdk/contact.h"
#include "dexplan/sdk/random.h"
#include "dexplan/sdk/solvers.h"

namespace dexplan {
namespace {

// GLPK LP: minimise c^T x s.t. A_eq x = b_eq, x_j >= 0 for j < nonneg (the rest free). Returns the status and the
// optimum.
struct LpResult {
  bool feasible = false;
  double objective = 0.0;
};

LpResult SolveLpWithGlpk(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& c, int nonneg) {
  glp_prob* lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MIN);
  const int m = static_cast<int>(A.rows()), n = static_cast<int>(A.cols());
  glp_add_rows(lp, m);
  for (int i = 0; i < m; ++i) glp_set_row_bnds(lp, i + 1, GLP_FX, b[i], b[i]);
  glp_add_cols(lp, n);
  for (int j = 0; j < n; ++j) {
    glp_set_col_bnds(lp, j + 1, j < nonneg ? GLP_LO : GLP_FR, 0.0, 0.0);
    glp_set_obj_coef(lp, j + 1, c[j]);
  }
  std::vector<int> ia(1), ja(1);
  std::vector<double> ar(1);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n; ++j) {
      if (A(i, j) != 0.0) {
        ia.push_back(i + 1);
        ja.push_back(j + 1);
        ar.push_back(A(i, j));
      }
    }
  }
  glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_smcp params;
  glp_init_smcp(&params);
  params.msg_lev = GLP_MSG_OFF;
  params.presolve = GLP_OFF;
  glp_simplex(lp, &params);
  LpResult r;
  const int status = glp_get_status(lp);
  r.feasible = status == GLP_OPT || status == GLP_FEAS || status == GLP_UNBND;
  r.objective = glp_get_obj_val(lp);
  glp_delete_prob(lp);
  return r;
}

Vector3 RandomUnit(Rng& rng) {
  Vector3 v(rng.Normal(), rng.Normal(), rng.Normal());
  return v.normalized();
}

// A random friction-cone problem: k contacts on a unit-ish object; some degenerate on purpose.
Eigen::MatrixXd RandomGenerators(Rng& rng, int contacts, int edges, int trial) {
  std::vector<ContactPoint> cs;
  const int kind = trial % 5;
  for (int i = 0; i < contacts; ++i) {
    Vector3 p = RandomUnit(rng) * 0.5, n = -p.normalized();
    if (kind == 1) p.z() = -0.5, n = Vector3::UnitZ();              // coplanar, parallel normals (a face on a plane)
    if (kind == 2 && i > 0) p = cs[0].position, n = cs[0].normal;    // duplicated contacts
    if (kind == 3) p = Vector3(rng.Uniform(-1, 1), 0, 0), n = Vector3::UnitY();  // colinear points
    cs.emplace_back(p, n);
  }
  const double mu = kind == 4 ? 0.0 : rng.Uniform(0.0, 1.0);
  Eigen::MatrixXd W(6, 0);
  for (const auto& c : cs) {
    const Eigen::MatrixXd w = ContactWrenchGenerators(c, mu, edges);
    W.conservativeResize(6, W.cols() + w.cols());
    W.rightCols(w.cols()) = w;
  }
  return W;
}

TEST(GlpkOracle, NnlsFeasibilityAgreesWithGlpkOnFrictionConeProblems) {
  Rng rng(2024);
  int compared = 0, mismatches = 0, borderline = 0, feasible_count = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const int contacts = 1 + static_cast<int>(rng.UniformInt(7));
    const Eigen::MatrixXd W = RandomGenerators(rng, contacts, trial % 3 == 0 ? 8 : 4, trial);
    Wrench F;
    if (trial % 2 == 0) {
      // Feasible by construction: a non-negative combination of the generators.
      Eigen::VectorXd lambda(W.cols());
      for (Eigen::Index j = 0; j < lambda.size(); ++j) lambda[j] = rng.Bernoulli(0.5) ? rng.Uniform(0, 2) : 0.0;
      F = -W * lambda;
    } else {
      for (int i = 0; i < 6; ++i) F[i] = rng.Normal();
    }
    const NnlsResult nnls = SolveNnls(W, -F);
    ASSERT_TRUE(nnls.converged) << "trial " << trial;
    const double scale = 1.0 + F.norm();
    const bool ours = nnls.residual <= 1e-9 * scale;
    if (nnls.residual > 1e-9 * scale && nnls.residual < 1e-5 * scale) {
      ++borderline;  // too close to the boundary for either solver's tolerance to decide
      continue;
    }
    const LpResult glpk = SolveLpWithGlpk(W, -F, Eigen::VectorXd::Zero(W.cols()), static_cast<int>(W.cols()));
    ++compared;
    feasible_count += glpk.feasible ? 1 : 0;
    if (ours != glpk.feasible) {
      ++mismatches;
      ADD_FAILURE() << "trial " << trial << ": NNLS says " << ours << " (residual " << nnls.residual << "), GLPK says "
                    << glpk.feasible;
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(compared, 3900);
  EXPECT_LT(borderline, 40);
  EXPECT_GT(feasible_count, 1900);  // both verdicts are well represented
  RecordProperty("compared", compared);
}

// KKT certificate by GLPK: at our LSEI solution x, find multipliers nu (free) and mu >= 0 on the active
// inequalities with E^T (E x - f) = C^T nu + G_A^T mu, minimising the L1 residual; it must be ~0.
double KktResidual(const Eigen::MatrixXd& E, const Eigen::VectorXd& f, const Eigen::MatrixXd& C, const Eigen::MatrixXd& G,
                   const Eigen::VectorXd& h, const Eigen::VectorXd& x) {
  const Eigen::VectorXd grad = E.transpose() * (E * x - f);
  std::vector<Eigen::Index> active;
  for (Eigen::Index i = 0; i < G.rows(); ++i) {
    if (G.row(i).dot(x) - h[i] <= 1e-7 * (1 + std::abs(h[i]))) active.push_back(i);
  }
  const Eigen::Index n = x.size(), na = static_cast<Eigen::Index>(active.size()), me = C.rows();
  // Variables: [mu (na, >= 0), s+ (n, >= 0), s- (n, >= 0), nu (me, free)].
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, na + 2 * n + me);
  for (Eigen::Index k = 0; k < na; ++k) A.col(k) = G.row(active[static_cast<std::size_t>(k)]).transpose();
  A.middleCols(na, n) = Eigen::MatrixXd::Identity(n, n);
  A.middleCols(na + n, n) = -Eigen::MatrixXd::Identity(n, n);
  if (me > 0) A.rightCols(me) = C.transpose();
  Eigen::VectorXd c = Eigen::VectorXd::Zero(A.cols());
  c.segment(na, 2 * n).setOnes();
  const LpResult lp = SolveLpWithGlpk(A, grad, c, static_cast<int>(na + 2 * n));
  return lp.feasible ? lp.objective : 1e9;
}

TEST(GlpkOracle, LseiIsFeasibleExactlyWhenGlpkIsAndSatisfiesKkt) {
  Rng rng(77);
  int feasible = 0, checked = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    // The twist QP of a contact mode: 6 variables, sticking contacts as equalities, separating as inequalities.
    const int contacts = 1 + static_cast<int>(rng.UniformInt(6));
    std::vector<Eigen::Matrix<double, 1, 6>> eq_rows, in_rows;
    for (int i = 0; i < contacts; ++i) {
      const ContactPoint c(RandomUnit(rng) * 0.5, trial % 4 == 0 ? Vector3(Vector3::UnitZ()) : RandomUnit(rng));
      const auto J = ContactJacobian(c);
      const int state = static_cast<int>(rng.UniformInt(3));
      if (state == 0) {
        for (int r = 0; r < 3; ++r) eq_rows.push_back(J.row(r));  // sticking
      } else if (state == 1) {
        eq_rows.push_back(J.row(2));  // sliding in a sector
        in_rows.push_back(J.row(0));
        in_rows.push_back(-J.row(1));
      } else {
        in_rows.push_back(J.row(2));  // separating
      }
    }
    Eigen::MatrixXd C(static_cast<Eigen::Index>(eq_rows.size()), 6), G(static_cast<Eigen::Index>(in_rows.size()), 6);
    for (std::size_t i = 0; i < eq_rows.size(); ++i) C.row(static_cast<Eigen::Index>(i)) = eq_rows[i];
    for (std::size_t i = 0; i < in_rows.size(); ++i) G.row(static_cast<Eigen::Index>(i)) = in_rows[i];
    // Strictly separating / sliding: a margin on the inequalities makes some instances infeasible.
    const Eigen::VectorXd h = Eigen::VectorXd::Constant(G.rows(), trial % 2 == 0 ? 0.0 : 0.05);
    Vector6 goal;
    for (int i = 0; i < 6; ++i) goal[i] = rng.Normal();
    Eigen::Matrix<double, 6, 6> W = Eigen::Matrix<double, 6, 6>::Identity();
    W.diagonal().tail<3>().setConstant(rng.Uniform(0.1, 2.0));
    const LseiResult r = SolveLsei(W, W * goal, C, Eigen::VectorXd::Zero(C.rows()), G, h);

    // GLPK feasibility of {C x = 0, G x - s = h, s >= 0}: variables [s (>= 0), x (free)].
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(C.rows() + G.rows(), G.rows() + 6);
    A.block(0, G.rows(), C.rows(), 6) = C;
    A.block(C.rows(), 0, G.rows(), G.rows()) = -Eigen::MatrixXd::Identity(G.rows(), G.rows());
    A.block(C.rows(), G.rows(), G.rows(), 6) = G;
    Eigen::VectorXd b(C.rows() + G.rows());
    b << Eigen::VectorXd::Zero(C.rows()), h;
    const LpResult glpk = SolveLpWithGlpk(A, b, Eigen::VectorXd::Zero(A.cols()), static_cast<int>(G.rows()));
    ASSERT_EQ(r.feasible, glpk.feasible) << "trial " << trial;
    if (!r.feasible) continue;
    ++feasible;
    EXPECT_LT(r.equality_residual, 1e-8) << "trial " << trial;
    EXPECT_LT(r.inequality_violation, 1e-8) << "trial " << trial;
    const double kkt = KktResidual(W, W * goal, C, G, h, r.x);
    EXPECT_LT(kkt, 1e-6) << "trial " << trial << ": not optimal";
    ++checked;
  }
  EXPECT_GT(feasible, 1000);
  EXPECT_GT(checked, 1000);
}

}  // namespace
}  // namespace dexplan
