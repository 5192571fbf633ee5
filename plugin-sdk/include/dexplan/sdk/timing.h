#pragma once
/// @file
/// Timed plans: when each step of a plan is reached, and the accelerations a timing implies. Shared by Level-3
/// optimisers (which time plans) and by dexplan itself (which measures them).
///
/// A plan of n steps has n - 1 intervals; interval i goes from step i to step i + 1. The interval before a
/// relocation step first moves the object (the old contacts hold it) and then, with the object at rest, moves the
/// fingers to their new contacts; relocation[i] is that finger travel, at the end of interval i - 1 (for a
/// relocation at step 0, before the plan starts: times[0] = relocation[0]). So the object moves during interval i
/// for times[i + 1] - times[i] - relocation[i + 1] seconds.

#include <cstddef>
#include <vector>

#include "dexplan/sdk/types.h"

DEXPLAN_SDK_NAMESPACE_BEGIN

struct DEXPLAN_SDK_API StepTiming {
  /// Seconds from the start at which each step is reached; non-decreasing.
  std::vector<double> times;
  /// Seconds of finger travel at each step (0 where the step is not a relocation).
  std::vector<double> relocation;

  /// The seconds the object moves in interval i (from step i to i + 1). @pre i + 1 < times.size()
  double Motion(std::size_t i) const { return times[i + 1] - times[i] - relocation[i + 1]; }
  double Total() const { return times.empty() ? 0.0 : times.back(); }
};

/// The object's motion over interval i of a plan, in the world frame: its translation, its rotation vector (the
/// rotation from pose i to pose i + 1 as an axis times an angle in [0, pi]), and the joints' change where there are
/// joints (`joints` empty, or one row per pose).
struct DEXPLAN_SDK_API IntervalMotion {
  Vector3 translation = Vector3::Zero();
  Vector3 rotation = Vector3::Zero();
  VectorX joints;
};
DEXPLAN_SDK_API std::vector<IntervalMotion> IntervalMotions(const std::vector<Pose>& poses,
                                                             const std::vector<VectorX>& joints);

/// The acceleration at one step of a timed plan: the change between the velocities of the intervals either side
/// (zero before the first step, after the last, and over an interval in which nothing moves) over `duration`, half
/// the motion time of those two intervals. An object starting from rest over one interval of duration t with
/// constant acceleration a covers a t^2 / 2: the same a as here.
struct DEXPLAN_SDK_API StepAcceleration {
  std::size_t step = 0;
  Vector3 linear = Vector3::Zero();   ///< world frame
  Vector3 angular = Vector3::Zero();  ///< world frame
  VectorX joints;                     ///< empty without joints
  double duration = 0.0;              ///< s; the weight of this acceleration in a time integral
};

/// The accelerations at every step that has motion on at least one side. @throws std::invalid_argument when the
/// sizes disagree or an interval that moves has no motion time.
DEXPLAN_SDK_API std::vector<StepAcceleration> StepAccelerations(const std::vector<IntervalMotion>& motions,
                                                                 const StepTiming& timing);

/// The timing of the optimizer template: the object at constant speed, each interval as long as the faster of
/// `speed` (length units per second) and `angular_speed` (rad/s) allows, starting and stopping without
/// acceleration limits; a relocation step takes `relocation_time` or the object motion before it, the longer.
DEXPLAN_SDK_API StepTiming FixedSpeedTiming(const std::vector<PlanStep>& steps, double speed, double angular_speed,
                                            double relocation_time);

DEXPLAN_SDK_NAMESPACE_END
