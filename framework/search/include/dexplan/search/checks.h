#pragma once
/// @file
/// The feasibility checks of the search (appendix II-A.3, II-B.3, II-C.2): robot reachability and collision,
/// task mechanics of a step, the finger-relocation check, and sampling candidate robot contacts on the object
/// surface. They go through the plugin interfaces only.

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dexplan/sdk/mechanics.h"
#include "dexplan/sdk/random.h"
#include "dexplan/sdk/robot.h"
#include "dexplan/sdk/task.h"
#include "dexplan/sdk/termination.h"
#include "dexplan/sdk/world.h"
#include "dexplan/plan/plan.h"

namespace dexplan {


/// "3,-1,17" (for keys and messages).
std::string PlacementKey(const Placement& placement);

/// How candidate robot contacts are drawn (appendix I-B.5 and II-A.3, both of the original's samplers in one): each finger keeps its
/// previous point with keep_probability while that point stays reachable, else touches a random reachable point
/// with active_probability, else stays free; no two fingers share a point.
struct ContactSampling {
  double active_probability = 0.9;
  double keep_probability = 0.7;
  /// Candidates drawn per feasibility check (SELECT-CONTACT-MODES, Level 2 actions).
  int candidates = 100;
};

/// The plugins and the world as the search uses them.
/// The held-still verdicts of relocations from one placement at one pose, by the fingers present throughout them
/// (FeasibilityChecker::RelocationHoldsStill).
struct RelocationMemo {
  std::vector<std::pair<Placement, bool>> held_still;
};

class FeasibilityChecker {
 public:
  FeasibilityChecker(const WorldView& world, const ObjectProperties& object, const Robot& robot,
                     const Mechanics& mechanics, const Task& task, ContactSampling sampling = {});

  const WorldView& world() const { return world_; }
  const Robot& robot() const { return robot_; }
  const Mechanics& mechanics() const { return mechanics_; }
  const Task& task() const { return task_; }
  const ObjectProperties& object() const { return object_; }
  int num_fingers() const { return num_fingers_; }
  const std::vector<ContactPoint>& surface_points() const { return world_.ObjectSurfacePoints(); }

  RobotContacts ToRobotContacts(const Placement& placement) const;
  bool IsEmpty(const Placement& placement) const;

  /// The robot can hold these contacts at this pose: reachable, and not colliding with the world.
  bool RobotHolds(const Pose& pose, const Placement& placement) const;

  /// The task mechanics allow the object at `pose` to move by `twist` with these environment contacts in `mode`
  /// and this robot placement.
  bool MechanicsAllow(const Pose& pose, const Twist& twist, const std::vector<ContactPoint>& environment,
                      const ContactMode& mode, const Placement& placement, MechanicsResult* forces = nullptr) const;

  /// RobotHolds and MechanicsAllow.
  bool StepFeasible(const Pose& pose, const Twist& twist, const std::vector<ContactPoint>& environment,
                    const ContactMode& mode, const Placement& placement) const;

  /// The finger-relocation check: going from `before` to `after` with the object still at `pose`, the fingers
  /// present throughout (those that stay, and newly placed ones, which can be put down before any is lifted) and
  /// the environment contacts hold the object at rest; the robot can reach and hold `after`; and where the robot
  /// has a relocation planner, it finds a path.
  /// `memo`, when given, remembers the held-still verdicts (see RelocationHoldsStill).
  bool RelocationFeasible(const Pose& pose, const std::vector<ContactPoint>& environment, const Placement& before,
                          const Placement& after, RelocationMemo* memo = nullptr) const;
  /// The held-still part of RelocationFeasible alone: whether the fingers present throughout a relocation from
  /// `before` to `after` and the environment hold the object still at `pose` (true when nothing changes); a
  /// refusal is counted as relocation_not_held. It depends only on which fingers change, so `memo` (one per pose,
  /// environment contacts and `before`) keeps each verdict for the candidates of one relocation that share it, and
  /// they can be screened by it before their own step checks. With `screen`, an unknown verdict is checked only
  /// where no finger is present throughout (the environment alone holds the object: the verdict every candidate
  /// moving all the fingers shares); for other sets an unknown verdict passes.
  bool RelocationHoldsStill(const Pose& pose, const std::vector<ContactPoint>& environment, const Placement& before,
                            const Placement& after, RelocationMemo* memo = nullptr, bool screen = false) const;

  /// These contacts and the environment hold the object still at pose (a relocation's check).
  bool HeldStill(const Pose& pose, const std::vector<ContactPoint>& environment, const Placement& placement) const;
  /// The fingers present throughout a relocation from `before` to `after`: those that stay, and those newly placed.
  static Placement PresentThroughout(const Placement& before, const Placement& after);

  /// A candidate placement near `previous` (see ContactSampling), with its equation-5 weight from the task.
  Placement SampleContacts(const Pose& pose, const std::vector<ContactPoint>& environment, const Placement& previous,
                           Rng& rng, double* weight = nullptr) const;
  /// The same, with the reachable surface points of each finger at `pose` precomputed (ReachablePoints).
  Placement SampleContacts(const Pose& pose, const std::vector<std::vector<int>>& reachable,
                           const std::vector<ContactPoint>& environment, const Placement& previous, Rng& rng,
                           double* weight = nullptr) const;
  /// The reachable surface points of each finger at a pose (sorted).
  std::vector<std::vector<int>> ReachablePoints(const Pose& pose) const;

  /// The first of up to `sampling.candidates` sampled placements that makes the step feasible (with
  /// `relocation_from`, one reachable from those contacts by a valid relocation; with `holds_at`, one the robot
  /// still holds at that pose, where the step ends), or nothing. `previous` biases the sampling towards keeping
  /// contacts.
  std::optional<Placement> FindFeasibleContacts(const Pose& pose, const Twist& twist,
                                                const std::vector<ContactPoint>& environment, const ContactMode& mode,
                                                const Placement& previous, Rng& rng,
                                                const Placement* relocation_from = nullptr,
                                                const Pose* holds_at = nullptr) const;

  const ContactSampling& sampling() const { return sampling_; }

  /// Counters, for the run summary and the no-plan diagnosis: calls, and refusals by cause, counted apart for the
  /// RRT's checks and Level 2's (the phase the checks run in).
  struct Counters {
    std::uint64_t mechanics_calls = 0;
    std::uint64_t robot_calls = 0;
    RejectionCounts rrt;
    RejectionCounts level2;
  };
  const Counters& counters() const { return counters_; }
  /// The checks made since ResetCounters (robot and mechanics calls): the parallel search's clock, the same on
  /// every run of the same search, whatever the machine's speed.
  std::uint64_t work() const { return counters_.mechanics_calls + counters_.robot_calls; }
  /// From now on, cancels `stop` as soon as work() exceeds `*limit`, which another thread may lower meanwhile (the
  /// parallel search's rule for a worker that can no longer be the first to finish). Null: never.
  void StopWhenWorkExceeds(const std::atomic<std::uint64_t>* limit, Deadline stop) const;
  /// Starts the counts again (a new search).
  void ResetCounters() const;

  enum class Phase { kRrt, kLevel2 };
  /// Counts the checks made while it lives as Level 2's (or the RRT's).
  class PhaseScope {
   public:
    PhaseScope(const FeasibilityChecker& checker, Phase phase) : checker_(checker), before_(checker.phase_) {
      checker_.phase_ = phase;
    }
    ~PhaseScope() { checker_.phase_ = before_; }
    PhaseScope(const PhaseScope&) = delete;
    PhaseScope& operator=(const PhaseScope&) = delete;

   private:
    const FeasibilityChecker& checker_;
    Phase before_;
  };

 private:
  RejectionCounts& Rejections() const;
  /// For a sample of the robot's refusals: which fingers are refused on their own.
  void AttributeRefusal(const Pose& pose, const Placement& placement, bool unreachable) const;

  const WorldView& world_;
  ObjectProperties object_;
  const Robot& robot_;
  const Mechanics& mechanics_;
  const Task& task_;
  ContactSampling sampling_;
  int num_fingers_;
  bool has_relocation_planner_;
  bool has_contact_sampler_;
  /// One more check made (work() grew): stops the search if it has done more than its limit.
  void Tick() const {
    if (work_limit_ != nullptr && work() > work_limit_->load(std::memory_order_relaxed)) work_stop_.Cancel();
  }

  mutable Counters counters_;
  mutable const std::atomic<std::uint64_t>* work_limit_ = nullptr;
  mutable Deadline work_stop_ = Deadline::Never();
  mutable Phase phase_ = Phase::kRrt;
};

}  // namespace dexplan
