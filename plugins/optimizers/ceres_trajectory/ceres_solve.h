#pragma once
/// @file
/// How the stages of ceres_trajectory run Ceres (internal to the plugin).

#include <ceres/ceres.h>

#include <dexplan/sdk/termination.h>

namespace dexplan::ceres_trajectory {

/// Solves with at most `iterations` iterations, within the deadline, on one thread (same input, same output), with
/// sparse normal Cholesky where Ceres has a sparse library, else dense QR.
ceres::Solver::Summary SolveWithin(ceres::Problem& problem, int iterations, const Deadline& deadline);

}  // namespace dexplan::ceres_trajectory
