#include "dexplan/sdk/timing.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "dexplan/sdk/math.h"

DEXPLAN_SDK_NAMESPACE_BEGIN

std::vector<IntervalMotion> IntervalMotions(const std::vector<Pose>& poses, const std::vector<VectorX>& joints) {
  if (!joints.empty() && joints.size() != poses.size()) {
    throw std::invalid_argument("IntervalMotions: " + std::to_string(joints.size()) + " joint rows for " +
                                std::to_string(poses.size()) + " poses");
  }
  std::vector<IntervalMotion> out(poses.empty() ? 0 : poses.size() - 1);
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].translation = poses[i + 1].position - poses[i].position;
    out[i].rotation = poses[i].RotateVector(BodyTwistTowards(poses[i], poses[i + 1]).tail<3>());
    if (!joints.empty()) out[i].joints = joints[i + 1] - joints[i];
  }
  return out;
}

std::vector<StepAcceleration> StepAccelerations(const std::vector<IntervalMotion>& motions, const StepTiming& timing) {
  const std::size_t n = motions.size() + 1;
  if (timing.times.size() != n || timing.relocation.size() != n) {
    throw std::invalid_argument("StepAccelerations: the timing has " + std::to_string(timing.times.size()) +
                                " times and " + std::to_string(timing.relocation.size()) + " relocation times for " +
                                std::to_string(n) + " steps");
  }
  const Eigen::Index joints = motions.empty() ? 0 : motions.front().joints.size();
  struct Velocity {
    Vector3 linear = Vector3::Zero();
    Vector3 angular = Vector3::Zero();
    VectorX joints;
    double time = 0.0;
  };
  std::vector<Velocity> velocity(motions.size());
  for (std::size_t i = 0; i < motions.size(); ++i) {
    const IntervalMotion& m = motions[i];
    Velocity& v = velocity[i];
    v.joints = VectorX::Zero(joints);
    const bool moves = m.translation.squaredNorm() > 0.0 || m.rotation.squaredNorm() > 0.0 ||
                       (m.joints.size() > 0 && m.joints.squaredNorm() > 0.0);
    if (!moves) continue;
    v.time = timing.Motion(i);
    if (!(v.time > 0.0)) {
      throw std::invalid_argument("StepAccelerations: interval " + std::to_string(i) +
                                  " moves but has no motion time");
    }
    v.linear = m.translation / v.time;
    v.angular = m.rotation / v.time;
    if (joints > 0) v.joints = m.joints / v.time;
  }
  std::vector<StepAcceleration> out;
  const Velocity rest{Vector3::Zero(), Vector3::Zero(), VectorX::Zero(joints), 0.0};
  for (std::size_t k = 0; k < n; ++k) {
    const Velocity& before = k > 0 ? velocity[k - 1] : rest;
    const Velocity& after = k + 1 < n ? velocity[k] : rest;
    const double duration = 0.5 * (before.time + after.time);
    if (!(duration > 0.0)) continue;
    StepAcceleration a;
    a.step = k;
    a.duration = duration;
    a.linear = (after.linear - before.linear) / duration;
    a.angular = (after.angular - before.angular) / duration;
    if (joints > 0) a.joints = (after.joints - before.joints) / duration;
    out.push_back(std::move(a));
  }
  return out;
}

StepTiming FixedSpeedTiming(const std::vector<PlanStep>& steps, double speed, double angular_speed,
                            double relocation_time) {
  StepTiming timing;
  timing.times.assign(steps.size(), 0.0);
  timing.relocation.assign(steps.size(), 0.0);
  double t = 0.0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    double move = 0.0;
    if (i > 0) {
      const Pose& a = steps[i - 1].object_pose;
      const Pose& b = steps[i].object_pose;
      move = std::max((b.position - a.position).norm() / speed, AngleBetween(a.orientation, b.orientation) / angular_speed);
    }
    if (steps[i].relocation) timing.relocation[i] = std::max(move, relocation_time) - move;
    t += move + timing.relocation[i];
    timing.times[i] = t;
  }
  return timing;
}

DEXPLAN_SDK_NAMESPACE_END
