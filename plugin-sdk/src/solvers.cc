#include "dexplan/sdk/solvers.h"

#include <Eigen/QR>

#include "dexplan/sdk/errors.h"

DEXPLAN_SDK_NAMESPACE_BEGIN

namespace {
// Least squares on the passive columns: z_P = argmin ||A_P z - b||, other entries 0.
Eigen::VectorXd SubsetLeastSquares(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const std::vector<bool>& passive) {
  std::vector<Eigen::Index> cols;
  for (Eigen::Index j = 0; j < A.cols(); ++j) {
    if (passive[static_cast<std::size_t>(j)]) cols.push_back(j);
  }
  Eigen::MatrixXd Ap(A.rows(), static_cast<Eigen::Index>(cols.size()));
  for (std::size_t k = 0; k < cols.size(); ++k) Ap.col(static_cast<Eigen::Index>(k)) = A.col(cols[k]);
  const Eigen::VectorXd zp = Ap.colPivHouseholderQr().solve(b);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(A.cols());
  for (std::size_t k = 0; k < cols.size(); ++k) z[cols[k]] = zp[static_cast<Eigen::Index>(k)];
  return z;
}
}  // namespace

NnlsResult SolveNnls(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, int max_iterations) {
  if (A.rows() != b.size()) throw ContractError("SolveNnls: A has " + std::to_string(A.rows()) + " rows, b has " +
                                                std::to_string(b.size()));
  const Eigen::Index n = A.cols();
  const int cap = max_iterations > 0 ? max_iterations : static_cast<int>(3 * n + 10);
  const double tol = 1e-12 * std::max(1.0, A.cwiseAbs().maxCoeff()) * std::max(1.0, b.cwiseAbs().maxCoeff()) *
                     static_cast<double>(std::max<Eigen::Index>(1, n));
  NnlsResult result;
  result.x = Eigen::VectorXd::Zero(n);
  std::vector<bool> passive(static_cast<std::size_t>(n), false);
  std::vector<bool> set_aside(static_cast<std::size_t>(n), false);
  Eigen::VectorXd& x = result.x;

  while (result.iterations < cap) {
    const Eigen::VectorXd w = A.transpose() * (b - A * x);
    Eigen::Index t = -1;
    double best = tol;
    for (Eigen::Index j = 0; j < n; ++j) {
      const auto js = static_cast<std::size_t>(j);
      if (!passive[js] && !set_aside[js] && w[j] > best) {
        best = w[j];
        t = j;
      }
    }
    if (t < 0) {
      result.converged = true;
      break;
    }
    ++result.iterations;
    passive[static_cast<std::size_t>(t)] = true;
    Eigen::VectorXd z = SubsetLeastSquares(A, b, passive);
    if (z[t] <= 0.0) {
      // Anti-cycling safeguard: rounding made the entering column useless; set it aside until x changes.
      passive[static_cast<std::size_t>(t)] = false;
      set_aside[static_cast<std::size_t>(t)] = true;
      continue;
    }
    // Inner loop: step back towards feasibility while some passive coefficient is non-positive.
    while (result.iterations < cap) {
      double alpha = 1.0;
      bool feasible = true;
      for (Eigen::Index j = 0; j < n; ++j) {
        if (passive[static_cast<std::size_t>(j)] && z[j] <= 0.0) {
          feasible = false;
          const double gap = x[j] - z[j];
          alpha = std::min(alpha, gap > 0.0 ? x[j] / gap : 0.0);
        }
      }
      if (feasible) break;
      ++result.iterations;
      x += alpha * (z - x);
      for (Eigen::Index j = 0; j < n; ++j) {
        if (passive[static_cast<std::size_t>(j)] && x[j] <= 1e-15) {
          passive[static_cast<std::size_t>(j)] = false;
          x[j] = 0.0;
        }
      }
      z = SubsetLeastSquares(A, b, passive);
    }
    x = z;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (!passive[static_cast<std::size_t>(j)]) x[j] = 0.0;
    }
    std::fill(set_aside.begin(), set_aside.end(), false);
  }
  result.residual = (A * x - b).norm();
  return result;
}

DEXPLAN_SDK_NAMESPACE_END
