#pragma once
/// @file
/// Termination conditions: every long computation in dexplan and in plugins receives one and checks it.

#include <atomic>
#include <chrono>
#include <limits>
#include <memory>

#include "dexplan/sdk/export.h"
#include "dexplan/sdk/version.h"

DEXPLAN_SDK_NAMESPACE_BEGIN

/// A point in time after which work should stop, plus an optional shared cancel flag (set from another thread or
/// a signal handler). Cheap to copy and to check.
class DEXPLAN_SDK_API Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  /// Never expires (unless cancelled).
  static Deadline Never() { return Deadline(Clock::time_point::max()); }
  /// Expires `seconds` from now.
  static Deadline After(double seconds) {
    if (!(seconds < 1e9)) return Never();
    return Deadline(Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds)));
  }
  /// This deadline, or `seconds` from now if that is earlier; shares the cancel flag.
  Deadline Sooner(double seconds) const {
    Deadline d = After(seconds);
    d.cancelled_ = cancelled_;
    if (end_ < d.end_) d.end_ = end_;
    return d;
  }

  /// The same end time with a cancel flag of its own: cancelling either leaves the other running (the parallel
  /// search stops one worker this way).
  Deadline WithOwnCancel() const { return Deadline(end_); }

  bool Expired() const {
    if (cancelled_ && cancelled_->load(std::memory_order_relaxed)) return true;
    return end_ != Clock::time_point::max() && Clock::now() >= end_;
  }
  /// Seconds left (infinity for Never, 0 once expired).
  double RemainingSeconds() const {
    if (end_ == Clock::time_point::max()) return std::numeric_limits<double>::infinity();
    const double s = std::chrono::duration<double>(end_ - Clock::now()).count();
    return s > 0 ? s : 0.0;
  }
  /// Expire now, and every copy sharing this deadline's cancel flag.
  void Cancel() const {
    if (cancelled_) cancelled_->store(true, std::memory_order_relaxed);
  }

 private:
  explicit Deadline(Clock::time_point end) : end_(end), cancelled_(std::make_shared<std::atomic<bool>>(false)) {}
  Clock::time_point end_;
  std::shared_ptr<std::atomic<bool>> cancelled_;
};

DEXPLAN_SDK_NAMESPACE_END
