#pragma once
/// @file
/// Small dense solvers for the contact problems the planner solves many times per plan (dependencies.md):
/// - non-negative least squares (contact-force feasibility: lambda >= 0 with G lambda = -F),
/// - least-distance programming and least squares with equality and inequality constraints (the twist QP
///   min ||v - v_goal||_W under a contact mode; minimum-norm contact forces).
/// They allocate nothing on the heap for the usual sizes (up to 8 rows and 128 columns, or 16 and 64, for NNLS; LSEI
/// up to 32 variables and 64 rows in any one block), and fall back to heap storage beyond.

#include <Eigen/Core>

#include "dexplan/sdk/export.h"
#include "dexplan/sdk/version.h"

DEXPLAN_SDK_NAMESPACE_BEGIN

struct DEXPLAN_SDK_API NnlsResult {
  Eigen::VectorXd x;
  /// ||A x - b||_2 at the solution.
  double residual = 0.0;
  int iterations = 0;
  /// False when the iteration cap was hit (x is then the last iterate, still feasible: x >= 0).
  bool converged = false;
};

/// Non-negative least squares: argmin ||A x - b||_2 subject to x >= 0, by the Lawson-Hanson active-set method with
/// its anti-cycling safeguard (a column whose coefficient comes out non-positive the moment it enters the passive
/// set is set aside until the solution changes) and an iteration cap (default 3 * columns + 10). The passive
/// columns' least squares use a Cholesky factor of their Gram matrix that grows by one row as a column enters, and
/// a rank-revealing QR where the factor is ill conditioned.
DEXPLAN_SDK_API NnlsResult SolveNnls(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, int max_iterations = 0);

/// The same, writing the solution into `x` (resized to A.cols() if needed) and returning the residual norm, or a
/// negative number when the iteration cap was hit. No heap allocation for A up to 8 x 128 when x already has the
/// right size.
DEXPLAN_SDK_API double SolveNnlsInto(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                     const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::VectorXd& x,
                                     int max_iterations = 0);

struct DEXPLAN_SDK_API LseiResult {
  /// False when the constraints have no common solution (x is then meaningless).
  bool feasible = false;
  Eigen::VectorXd x;
  /// ||E x - f||_2.
  double objective = 0.0;
  /// max |C x - d| and max (h - G x, 0) at x.
  double equality_residual = 0.0;
  double inequality_violation = 0.0;
};

/// Least distance programming: argmin ||x||_2 subject to G x >= h (Lawson-Hanson: one NNLS on [G^T; h^T]), the
/// rows scaled to unit norm first; a vanishing row is the constant constraint 0 >= h_i.
DEXPLAN_SDK_API LseiResult SolveLdp(const Eigen::MatrixXd& G, const Eigen::VectorXd& h);

/// Least squares with equality and inequality constraints:
///   argmin ||E x - f||_2  subject to  C x = d,  G x >= h.
/// The equalities are eliminated through a null-space basis (rank-deficient C is fine; inconsistent C x = d is
/// infeasible), the remaining problem is turned into a least-distance program and solved by NNLS. E restricted to
/// the null space must have full column rank (a tiny Tikhonov term is added where it does not). A square diagonal E
/// with a positive diagonal (a weighted distance, as in the twist and force QPs) is scaled into a least-distance
/// program directly, without factorising E. Pass matrices with
/// zero rows for absent constraints (e.g. Eigen::MatrixXd(0, n)).
/// @param tolerance relative feasibility tolerance of the constraints
DEXPLAN_SDK_API LseiResult SolveLsei(const Eigen::MatrixXd& E, const Eigen::VectorXd& f, const Eigen::MatrixXd& C,
                                     const Eigen::VectorXd& d, const Eigen::MatrixXd& G, const Eigen::VectorXd& h,
                                     double tolerance = 1e-9);

/// The minimum-norm non-negative solution of a 6-row system: argmin |lambda|^2 subject to W lambda = b and lambda >= 0
/// (the minimum-norm contact forces of appendix equation 1, W the wrench generators). By the dual: lambda =
/// max(0, W^T y) for the y in R^6 maximising b.y - |max(0, W^T y)|^2 / 2, with a semi-smooth Newton method and a
/// backtracking line search: a few 6 x 6 solves, no heap memory beyond `lambda`. False when it does not converge
/// (degenerate problems, or b outside the cone of W's columns); SolveLsei then decides.
/// @throws ContractError when W does not have 6 rows.
DEXPLAN_SDK_API bool SolveMinimumNormNonNegative(const Eigen::Ref<const Eigen::MatrixXd>& W,
                                                 const Eigen::Matrix<double, 6, 1>& b, Eigen::VectorXd& lambda);

DEXPLAN_SDK_NAMESPACE_END
