#pragma once
/// @file
/// The stages of the ceres_trajectory optimiser (docs/optimizer.md), each usable and tested on its own. They work on
/// a plan with its contact sequence fixed: which fingers touch where (object frame) and which environment contacts
/// stick, slide or separate in each step stay as the search chose them.
///
/// 1. SmoothPoses: the object poses, on R^3 x the unit quaternions (Ceres manifolds), least squares of their
///    second differences (smoothness), their distance to the search's poses (fidelity) and the contact-sequence
///    constraints as stiff residuals: each recorded environment contact stays on the environment's tangent plane,
///    keeps a zero normal velocity while contacting and a zero tangential one while sticking, and one that slides
///    keeps sliding forwards along its sliding direction (which may turn); points the smoothed
///    poses push into the environment are kept out of it (signed-distance hinges), solving again. The first and last
///    step and the steps of a relocation (the object at rest while fingers move) stay where they are.
/// 2. MaximumMarginForces: at each step, the forces that hold the object (the task mechanics' balance, through
///    Mechanics::Capabilities) farthest from slipping: the largest common shrinking of every sticking contact's
///    friction cone that still balances with a bounded total normal force (bisection on feasibility, each an NNLS
///    on the cones' generators with non-negative weights), then the minimum-norm weights there (exact balance).
/// 3. TimeSteps: the duration of each interval: lower bounds from the velocity limits, the acceleration limits as
///    hinge residuals, a cost of the total time plus the integrated squared accelerations (each over its limit,
///    weighted by TimingLimits::smoothing); then slowed down locally where an acceleration limit is still exceeded,
///    so every limit holds exactly.
/// 4. ValidateSteps: the checks the framework's verifier makes, run by the optimiser on its own result so that it
///    backs off to the search's poses where its smoothing breaks one.

#include <optional>
#include <string>
#include <vector>

#include <dexplan/sdk/mechanics.h>
#include <dexplan/sdk/optimizer.h>
#include <dexplan/sdk/termination.h>
#include <dexplan/sdk/timing.h>
#include <dexplan/sdk/types.h>
#include <dexplan/sdk/world.h>

namespace dexplan::ceres_trajectory {

struct SmoothingOptions {
  double smoothness_weight = 1.0;
  double fidelity_weight = 0.05;
  double contact_weight = 100.0;
  /// The tangential speed (per step) below which a contact sticks: the verifier's.
  double sliding_tolerance = 1e-3;
  int max_iterations = 50;
  /// With a world: how many times points the smoothed poses push into the environment are added as constraints
  /// and the poses solved again.
  int penetration_rounds = 2;
  /// Points deeper than this (a positive length) count as pushed into the environment: half the verifier's
  /// penetration limit, so that the contacts a plan has, which touch within the contact threshold, do not.
  double penetration_depth = 0.025;
};

struct SmoothingResult {
  std::vector<Pose> poses;
  bool solved = false;  ///< Ceres reported a usable solution (converged or stopped by its limits)
  std::string message;
};

/// Stage 1. `steps` are the search's, `translation_weight` and `rotation_weight` the plan's pose metric; with a
/// `world`, points of the object that the smoothed poses push into the environment (its EnvironmentContacts with a
/// negative signed distance) are kept out by hinges on their signed distance, and the poses solved again.
SmoothingResult SmoothPoses(const std::vector<PlanStep>& steps, double translation_weight, double rotation_weight,
                            const SmoothingOptions& options, const Deadline& deadline,
                            const WorldView* world = nullptr);

/// True when two poses are the same numbers (a pose the smoothing left where it was).
inline bool Identical(const Pose& a, const Pose& b) {
  return a.position == b.position && a.orientation.coeffs() == b.orientation.coeffs();
}

/// The poses a fraction `alpha` of the way from `from` to `to` (linear in position, slerp in orientation).
Pose BlendPose(const Pose& from, const Pose& to, double alpha);

struct ForceOptions {
  int cone_edges = 8;
  /// Relative balance tolerance: |residual| <= tolerance * |external wrench|.
  double tolerance = 1e-7;
  /// Bisection steps on the cone shrinking (the margin's resolution is 2^-steps of the cone).
  int bisection_steps = 10;
  /// The total normal force may be at most this times the external force (more when the balance needs more):
  /// without a bound, squeezing harder always widens the margin.
  double normal_force_ratio = 2.0;
  double sliding_tolerance = 1e-3;
};

struct StepForces {
  bool found = false;
  std::vector<Vector3> environment;
  std::vector<Vector3> robot;
  /// The smallest friction-cone margin (radians, FrictionConeMargin) over the sticking contacts that push.
  double margin = 0.0;
};

/// Stage 2 at one step: `query` as the verifier builds it (object pose, the step's twist, environment contacts
/// and their mode, the robot's point contacts). Nothing is found for a model without forces or when no forces
/// balance.
StepForces MaximumMarginForces(const MechanicsQuery& query, const ObjectProperties& object,
                               const Mechanics::Capabilities& capabilities, const ForceOptions& options);

struct TimingLimits {
  double speed = 0.1;                 ///< length units / s
  double angular_speed = 0.5;         ///< rad / s
  double acceleration = 0.5;          ///< length units / s^2; 0: none
  double angular_acceleration = 2.5;  ///< rad / s^2; 0: none
  double joint_speed = 2.0;           ///< rad / s (or m / s for prismatic joints)
  /// Per joint, where the robot gives its own (Robot::JointVelocityLimits, finite); empty: joint_speed for all.
  VectorX joint_speeds;
  double joint_acceleration = 10.0;   ///< rad / s^2; 0: none
  /// The weight of the accelerations (each over its limit, squared, integrated over time) against the total time:
  /// 0 is time-optimal, with accelerations at their limits wherever the speed changes.
  double smoothing = 100.0;
  int max_iterations = 100;
};

struct TimingResult {
  StepTiming timing;
  /// The largest ratio of a speed to its limit (1 when a velocity limit is met exactly) and of an acceleration to
  /// its limit, over the plan.
  double peak_speed_ratio = 0.0;
  double peak_acceleration_ratio = 0.0;
  std::string message;
};

/// Stage 3. `motions` from IntervalMotions (joints included where the robot has them); `relocation` the finger
/// travel time per step (0 where none), kept as given.
TimingResult TimeSteps(const std::vector<IntervalMotion>& motions, const std::vector<double>& relocation,
                       const TimingLimits& limits, const Deadline& deadline);

/// The template's fixed-speed timing of these motions (FixedSpeedTiming's rule at `speed` and `angular_speed`),
/// with `relocation` as given, every interval slowed down by the same factor until every limit holds: the timing a
/// robot could execute at one fixed speed.
TimingResult FixedSpeedAtLimits(const std::vector<IntervalMotion>& motions, const std::vector<double>& relocation,
                                const TimingLimits& limits);

/// The tolerances of the verifier the result must pass (OptimizationProblem).
struct ValidationTolerances {
  double max_step = 1e9;
  double penetration_limit = 0.05;
  double contact_gap_limit = 0.05;
  double translation_weight = 1.0;
  double rotation_weight = 1.0;
  double sliding_tolerance = 1e-3;
};

/// Stage 4: the first step at which these poses break a check the verifier makes (the robot reaches its contacts
/// without collisions, nothing penetrates, the recorded environment contacts touch the environment, the mechanics
/// allow the motion to the next step, no step jumps further than max_step), with why; nothing when all pass. Steps
/// before `from` are not checked.
struct Invalid {
  std::size_t step = 0;
  std::string why;
};
std::optional<Invalid> ValidateSteps(const std::vector<PlanStep>& steps, const std::vector<Pose>& poses,
                                     const OptimizationProblem& problem, const ValidationTolerances& tolerances,
                                     const Deadline& deadline, std::size_t from = 0);

}  // namespace dexplan::ceres_trajectory
