#pragma once
/// @file
/// Small dense solvers for the contact problems the planner solves many times per plan.

#include <Eigen/Core>

#include "dexplan/sdk/export.h"
#include "dexplan/sdk/version.h"

DEXPLAN_SDK_NAMESPACE_BEGIN

struct DEXPLAN_SDK_API NnlsResult {
  Eigen::VectorXd x;
  /// ||A x - b||_2 at the solution.
  double residual = 0.0;
  int iterations = 0;
  /// False when the iteration cap was hit (x is then the best point found).
  bool converged = false;
};

/// Non-negative least squares: argmin ||A x - b||_2 subject to x >= 0, by the Lawson-Hanson active-set method with
/// its anti-cycling safeguard (a column whose least-squares coefficient comes out non-positive when it enters is
/// set aside until the solution changes) and an iteration cap (default 3 * columns + 10).
DEXPLAN_SDK_API NnlsResult SolveNnls(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, int max_iterations = 0);

DEXPLAN_SDK_NAMESPACE_END
