// Stage 3 of ceres_trajectory: the duration of every interval under the limits, and the reference timing at one
// fixed speed (trajectory.h).
#include "trajectory.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <ceres/ceres.h>

#include "ceres_solve.h"

namespace dexplan::ceres_trajectory {

namespace {

/// How much faster than its limits an interval's motion is over its duration: the ratio of each speed to its
/// limit, the largest.
double SpeedRatio(const IntervalMotion& m, double duration, const TimingLimits& limits) {
  double need = std::max(m.translation.norm() / limits.speed, m.rotation.norm() / limits.angular_speed);
  for (Eigen::Index j = 0; j < m.joints.size(); ++j) {
    const double limit = j < limits.joint_speeds.size() && std::isfinite(limits.joint_speeds[j]) ? limits.joint_speeds[j]
                                                                                                  : limits.joint_speed;
    need = std::max(need, std::abs(m.joints[j]) / limit);
  }
  return duration > 0.0 ? need / duration : (need > 0.0 ? std::numeric_limits<double>::infinity() : 0.0);
}

/// The largest ratio of an acceleration to its limit.
double AccelerationRatio(const StepAcceleration& a, const TimingLimits& limits) {
  double r = 0.0;
  if (limits.acceleration > 0.0) r = std::max(r, a.linear.norm() / limits.acceleration);
  if (limits.angular_acceleration > 0.0) r = std::max(r, a.angular.norm() / limits.angular_acceleration);
  if (limits.joint_acceleration > 0.0 && a.joints.size() > 0) {
    r = std::max(r, a.joints.cwiseAbs().maxCoeff() / limits.joint_acceleration);
  }
  return r;
}

/// The hinge on the squared acceleration ratios of one group at a step between two intervals (either may be
/// absent: then its velocity is zero and its duration does not count). Residuals: one per component group row.
struct AccelerationHinge {
  /// The motion of the interval before and after, stacked by group (3 rows linear, 3 angular, 1 per joint).
  VectorX before;
  VectorX after;
  std::vector<int> group_size;
  std::vector<double> limit;
  bool has_before = false;
  bool has_after = false;
  double weight = 1.0;
  /// The smoothness term: each acceleration component over its limit, times sqrt(smoothing * duration /
  /// reference), one residual per row after the hinges; none when 0.
  double smoothing = 0.0;
  double reference = 1.0;

  int Residuals() const {
    int rows = 0;
    for (int g : group_size) rows += g;
    return static_cast<int>(group_size.size()) + (smoothing > 0.0 ? rows : 0);
  }

  template <typename T>
  bool Evaluate(const T* tb, const T* ta, T* r) const {
    using std::sqrt;
    const T zero(0);
    const T duration = T(0.5) * ((has_before ? *tb : zero) + (has_after ? *ta : zero));
    Eigen::Index row = 0;
    for (std::size_t g = 0; g < group_size.size(); ++g) {
      T squared(0);
      for (int j = 0; j < group_size[g]; ++j, ++row) {
        T dv(0);
        if (has_after) dv += T(after[row]) / *ta;
        if (has_before) dv -= T(before[row]) / *tb;
        const T a = dv / duration;
        squared += a * a;
        if (smoothing > 0.0) {
          r[group_size.size() + static_cast<std::size_t>(row)] =
              a / T(limit[g]) * sqrt(T(smoothing / reference) * duration);
        }
      }
      const T excess = squared / T(limit[g] * limit[g]) - T(1);
      r[g] = excess > zero ? T(weight) * excess : zero;
    }
    return true;
  }
};

struct HingeBoth {
  AccelerationHinge h;
  template <typename T>
  bool operator()(const T* tb, const T* ta, T* r) const { return h.Evaluate(tb, ta, r); }
};
struct HingeOne {
  AccelerationHinge h;
  template <typename T>
  bool operator()(const T* t, T* r) const { return h.Evaluate(t, t, r); }
};

/// Total time, as least squares: sqrt(t / reference) squared sums to the total over the reference.
struct TimeCost {
  double reference;
  template <typename T>
  bool operator()(const T* t, T* r) const {
    using std::sqrt;
    r[0] = sqrt(*t / T(reference));
    return true;
  }
};

}  // namespace

TimingResult TimeSteps(const std::vector<IntervalMotion>& motions, const std::vector<double>& relocation,
                       const TimingLimits& limits, const Deadline& deadline) {
  TimingResult out;
  const std::size_t m = motions.size();
  std::vector<double> lower(m, 0.0);
  for (std::size_t i = 0; i < m; ++i) lower[i] = SpeedRatio(motions[i], 1.0, limits);
  std::vector<double> tau = lower;
  double reference = 0.0;
  for (double l : lower) reference += l;

  // Groups of an acceleration: linear (3 rows), angular (3), each joint (1), those with a limit.
  const Eigen::Index joints = m > 0 ? motions.front().joints.size() : 0;
  std::vector<int> group_size;
  std::vector<double> group_limit;
  if (limits.acceleration > 0.0) { group_size.push_back(3); group_limit.push_back(limits.acceleration); }
  if (limits.angular_acceleration > 0.0) { group_size.push_back(3); group_limit.push_back(limits.angular_acceleration); }
  if (limits.joint_acceleration > 0.0) {
    for (Eigen::Index j = 0; j < joints; ++j) { group_size.push_back(1); group_limit.push_back(limits.joint_acceleration); }
  }
  auto stack = [&](const IntervalMotion& x) {
    std::vector<double> rows;
    if (limits.acceleration > 0.0) rows.insert(rows.end(), x.translation.data(), x.translation.data() + 3);
    if (limits.angular_acceleration > 0.0) rows.insert(rows.end(), x.rotation.data(), x.rotation.data() + 3);
    if (limits.joint_acceleration > 0.0) rows.insert(rows.end(), x.joints.data(), x.joints.data() + x.joints.size());
    return VectorX(Eigen::Map<const VectorX>(rows.data(), static_cast<Eigen::Index>(rows.size())));
  };

  if (reference > 0.0 && !group_size.empty() && !deadline.Expired()) {
    ceres::Problem problem;
    for (std::size_t i = 0; i < m; ++i) {
      if (!(lower[i] > 0.0)) continue;
      problem.AddParameterBlock(&tau[i], 1);
      problem.SetParameterLowerBound(&tau[i], 0, lower[i]);
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<TimeCost, 1, 1>(new TimeCost{reference}), nullptr, &tau[i]);
    }
    for (std::size_t k = 0; k <= m; ++k) {
      AccelerationHinge h;
      h.group_size = group_size;
      h.limit = group_limit;
      h.weight = 1e3;
      h.smoothing = limits.smoothing;
      h.reference = reference;
      h.has_before = k > 0 && lower[k - 1] > 0.0 && relocation[k] == 0.0;
      h.has_after = k < m && lower[k] > 0.0;
      // A relocation at step k: the object arrives at rest, and leaves from rest after the fingers moved.
      if (k > 0 && lower[k - 1] > 0.0 && relocation[k] > 0.0) {
        AccelerationHinge stop = h;
        stop.has_before = true;
        stop.has_after = false;
        stop.before = stack(motions[k - 1]);
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<HingeOne, ceres::DYNAMIC, 1>(new HingeOne{stop}, stop.Residuals()),
                                 nullptr, &tau[k - 1]);
      }
      if (!h.has_before && !h.has_after) continue;
      if (h.has_before) h.before = stack(motions[k - 1]);
      if (h.has_after) h.after = stack(motions[k]);
      if (h.has_before && h.has_after) {
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<HingeBoth, ceres::DYNAMIC, 1, 1>(new HingeBoth{h}, h.Residuals()),
                                 nullptr, &tau[k - 1], &tau[k]);
      } else {
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<HingeOne, ceres::DYNAMIC, 1>(new HingeOne{h}, h.Residuals()),
                                 nullptr, h.has_before ? &tau[k - 1] : &tau[k]);
      }
    }
    const ceres::Solver::Summary summary = SolveWithin(problem, limits.max_iterations, deadline);
    out.message = summary.BriefReport();
    if (!summary.IsSolutionUsable()) tau = lower;
    // Bounds hold exactly, and an interval the solver left a rounding error above its velocity bound meets it.
    for (std::size_t i = 0; i < m; ++i) tau[i] = tau[i] <= lower[i] * (1.0 + 1e-6) ? lower[i] : tau[i];
  }

  auto build = [&](const std::vector<double>& durations) {
    StepTiming t;
    t.relocation = relocation;
    t.times.assign(m + 1, 0.0);
    t.times[0] = relocation.empty() ? 0.0 : relocation[0];
    for (std::size_t i = 0; i < m; ++i) t.times[i + 1] = t.times[i] + durations[i] + relocation[i + 1];
    return t;
  };
  auto peak_acceleration = [&](const StepTiming& t) {
    double peak = 0.0;
    for (const StepAcceleration& a : StepAccelerations(motions, t)) peak = std::max(peak, AccelerationRatio(a, limits));
    return peak;
  };
  StepTiming timing = build(tau);
  // Where an acceleration limit is still exceeded (the hinges leave rounding-sized excesses), slow the intervals
  // either side of that step down: their accelerations scale with 1 / s^2. A few passes settle what that does to
  // the neighbours; should they not, the whole plan slows down.
  for (int pass = 0; pass < 20; ++pass) {
    bool exceeded = false;
    std::vector<double> slow(m, 1.0);
    for (const StepAcceleration& a : StepAccelerations(motions, timing)) {
      const double r = AccelerationRatio(a, limits);
      if (!(r > 1.0)) continue;
      exceeded = true;
      const double s = std::sqrt(r) * (1.0 + 1e-12);
      if (a.step > 0) slow[a.step - 1] = std::max(slow[a.step - 1], s);
      if (a.step < m) slow[a.step] = std::max(slow[a.step], s);
    }
    if (!exceeded) break;
    for (std::size_t i = 0; i < m; ++i) tau[i] *= slow[i];
    timing = build(tau);
  }
  const double excess = peak_acceleration(timing);
  if (excess > 1.0) {
    const double s = std::sqrt(excess) * (1.0 + 1e-12);
    for (double& t : tau) t *= s;
    timing = build(tau);
  }
  out.peak_acceleration_ratio = peak_acceleration(timing);
  for (std::size_t i = 0; i < m; ++i) out.peak_speed_ratio = std::max(out.peak_speed_ratio, SpeedRatio(motions[i], tau[i], limits));
  out.timing = std::move(timing);
  return out;
}

TimingResult FixedSpeedAtLimits(const std::vector<IntervalMotion>& motions, const std::vector<double>& relocation,
                                const TimingLimits& limits) {
  const std::size_t m = motions.size();
  std::vector<double> tau(m, 0.0);
  double slow = 1.0;
  for (std::size_t i = 0; i < m; ++i) {
    tau[i] = std::max(motions[i].translation.norm() / limits.speed, motions[i].rotation.norm() / limits.angular_speed);
    slow = std::max(slow, SpeedRatio(motions[i], tau[i], limits));  // the joints may need longer
  }
  auto build = [&](double s) {
    StepTiming t;
    t.relocation = relocation;
    t.times.assign(m + 1, relocation.empty() ? 0.0 : relocation[0]);
    for (std::size_t i = 0; i < m; ++i) t.times[i + 1] = t.times[i] + s * tau[i] + relocation[i + 1];
    return t;
  };
  TimingResult out;
  out.timing = build(slow);
  double peak = 0.0;
  for (const StepAcceleration& a : StepAccelerations(motions, out.timing)) peak = std::max(peak, AccelerationRatio(a, limits));
  if (peak > 1.0) out.timing = build(slow * std::sqrt(peak) * (1.0 + 1e-12));
  for (std::size_t i = 0; i < m; ++i) {
    out.peak_speed_ratio = std::max(out.peak_speed_ratio, SpeedRatio(motions[i], out.timing.Motion(i), limits));
  }
  for (const StepAcceleration& a : StepAccelerations(motions, out.timing)) {
    out.peak_acceleration_ratio = std::max(out.peak_acceleration_ratio, AccelerationRatio(a, limits));
  }
  return out;
}

}  // namespace dexplan::ceres_trajectory
