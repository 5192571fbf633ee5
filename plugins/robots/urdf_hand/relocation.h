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

JointPath PlanJointPath(const VectorX& lower, const VectorX& upper, const VectorX& from, const VectorX& to,
                        const std::function<bool(const VectorX&)>& valid, double resolution,
                        const dexplan::Deadline& deadline, double max_search_seconds, std::uint32_t seed);

}  // namespace urdf_hand
