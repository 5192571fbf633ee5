#pragma once
// One finger's travel in its joint space between two valid configurations: the straight line first, and where a
// sample of it is invalid, OMPL's RRTConnect with its path simplifier, bounded by the deadline. Every returned
// waypoint, and every sample between consecutive ones at `resolution`, passed `valid`. Deterministic for a seed.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <dexplan/sdk/termination.h>

#include "kinematics.h"

namespace urdf_hand {

struct JointPath {
  enum class Status { kFound, kNoPath, kDeadline };
  Status status = Status::kNoPath;
  std::string failure;
  std::vector<VectorX> waypoints;  ///< from the first after `from` to `to` included
  bool used_search = false;        ///< the straight line was blocked and RRTConnect found the path
};

/// True when every sample on the segment a-b (spaced at most `resolution` apart, both ends included) is valid.
bool SegmentValid(const VectorX& a, const VectorX& b, double resolution, const std::function<bool(const VectorX&)>& valid);

/// A joint-space path from `from` to `to` for `valid` samples: the straight line, else RRTConnect for at most
/// `max_iterations` iterations, then shortened (vertex reduction and shortcuts, a bounded number of tries). Every
/// limit is a count, not a time, so the same inputs give the same path on any machine and under any load; only
/// `deadline` (the caller's) stops it early, as kDeadline.
JointPath PlanJointPath(const VectorX& lower, const VectorX& upper, const VectorX& from, const VectorX& to,
                        const std::function<bool(const VectorX&)>& valid, double resolution,
                        const dexplan::Deadline& deadline, unsigned max_iterations, std::uint32_t seed);

}  // namespace urdf_hand
