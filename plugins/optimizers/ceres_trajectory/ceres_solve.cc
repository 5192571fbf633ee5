// The Ceres settings every stage of ceres_trajectory solves with.
#include "ceres_solve.h"

#include <algorithm>

namespace dexplan::ceres_trajectory {

namespace {

ceres::LinearSolverType SparseOrDense() {
  if (ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE) ||
      ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::EIGEN_SPARSE)) {
    return ceres::SPARSE_NORMAL_CHOLESKY;
  }
  return ceres::DENSE_QR;
}

}  // namespace

ceres::Solver::Summary SolveWithin(ceres::Problem& problem, int iterations, const Deadline& deadline) {
  ceres::Solver::Options o;
  o.max_num_iterations = iterations;
  o.max_solver_time_in_seconds = std::max(1e-3, std::min(deadline.RemainingSeconds(), 1e6));
  o.num_threads = 1;
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  o.linear_solver_type = SparseOrDense();
  ceres::Solver::Summary summary;
  ceres::Solve(o, &problem, &summary);
  return summary;
}

}  // namespace dexplan::ceres_trajectory
