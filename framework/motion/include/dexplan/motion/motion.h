#pragma once
/// @file
/// Object motion under a contact mode (appendix III): VELOCITY-UNDER-MODE, PROJECT-TO-CONTACTS-MAINTAINED and
/// EXTEND-WITH-CONTACT-MODE, the projected forward integration that RRT extensions are made of.

#include <functional>
#include <string>
#include <vector>

#include "dexplan/sdk/types.h"
#include "dexplan/sdk/world.h"

namespace dexplan {

/// VELOCITY-UNDER-MODE: the body twist closest to `desired` (in the norm with weights translation_weight on v and
/// rotation_weight on w) that the mode allows: contacting contacts keep zero normal velocity, sticking ones zero
/// tangential velocity too, sliding ones move within their sector (the sign of each tangential component, zero
/// where the sign is zero), separating ones do not approach (normal velocity >= 0). A CS-only mode constrains only
/// normal velocities. Zero when only rest satisfies the mode. @pre mode.size() == contacts.size()
Twist VelocityUnderMode(const std::vector<ContactPoint>& contacts, const ContactMode& mode, const Twist& desired,
                        double translation_weight = 1.0, double rotation_weight = 1.0);

struct MotionOptions {
  /// The pose metric (translation_weight * |dp| + rotation_weight * angle) in which steps are measured.
  double translation_weight = 1.0;
  double rotation_weight = 1.0;
  /// Largest step, in the metric; shrunk when a step breaks a maintained contact, down to min_step.
  double step = 0.04;
  double min_step = 0.0008;
  int max_steps = 150;
  /// The target is reached, or the motion has stalled, below this twist size (metric).
  double velocity_tolerance = 1e-4;
  /// Maintained contacts whose gap exceeds this are projected back to zero gap.
  double projection_tolerance = 0.002;
  int projection_iterations = 20;
  /// A contact deeper than this is a penetration.
  double penetration_limit = 0.05;
  /// A contact is the same contact at the next step when it moved less than this on the object and its normal
  /// turned by less than acos(track_normal_dot).
  double track_distance = 0.1;
  double track_normal_dot = 0.85;
  /// The mode of the first step applies to the motion; later steps re-check feasibility no more often than every
  /// `check_interval` of travel (metric), and always on a mode change. 0 checks every step.
  double check_interval = 0.0;

  /// Scales the length tolerances (projection_tolerance, penetration_limit, track_distance) to a task whose contact
  /// threshold is `threshold`: the defaults are for the default threshold, 0.02, and a task scaled as a whole moves
  /// the same, scaled.
  void SetContactThreshold(double threshold);
};

/// Why an extension stopped.
enum class StopReason {
  kReachedTarget,
  kZeroVelocity,       ///< the mode allows no motion towards the target (or it stalled)
  kInfeasible,         ///< the feasibility check refused a step
  kNewContact,         ///< the object touched something new (the last pose is at the new contact)
  kLostContact,        ///< a maintained contact could not be kept even with the smallest step
  kPenetration,
  kProjectionFailed,
  kReversal,           ///< the velocity turned back on itself
  kStepLimit,
};
const char* StopReasonName(StopReason reason);

/// Decides whether the object may make a step: from `pose` to `next` (as integrated and projected), moving with
/// body twist `velocity` (the twist from `pose` to `next`), with these environment contacts in the mode that motion
/// has (ModeOfVelocity). The search plugs the mechanics and robot checks in here (EXTEND-FEASIBILITY-CHECK).
using StepCheck = std::function<bool(const Pose& pose, const Pose& next, const Twist& velocity,
                                     const std::vector<ContactPoint>& contacts, const ContactMode& mode)>;

struct ExtendResult {
  /// The poses visited, starting with the start pose, and the environment contacts at each.
  std::vector<Pose> path;
  std::vector<std::vector<ContactPoint>> path_contacts;
  StopReason reason = StopReason::kZeroVelocity;
  /// The environment contacts at the last pose, and the mode they were moving in.
  std::vector<ContactPoint> contacts;
  ContactMode mode;
};

/// EXTEND-WITH-CONTACT-MODE: from `start` (whose environment contacts are `contacts`) towards `target` under
/// `mode`, by projected forward integration: each step follows VelocityUnderMode, is integrated, projected back
/// onto the maintained contacts, and then checked by `check` as made; the extension stops at the target, on a new
/// contact, a lost contact that a smaller step cannot keep, a penetration, a refused step, or when the mode allows
/// no more progress. Contacts that separate as the mode says are dropped from the mode as they leave.
ExtendResult ExtendWithContactMode(const WorldView& world, const Pose& start, const std::vector<ContactPoint>& contacts,
                                   const Pose& target, const ContactMode& mode, const StepCheck& check,
                                   const MotionOptions& options = {});

/// PROJECT-TO-CONTACTS-MAINTAINED: moves the object from `pose` so that the contacts that track `maintained` (the
/// contacting ones at the previous pose) have zero gap, by damped Gauss-Newton steps on their signed distances.
/// Returns false when they cannot be brought within the tolerance: when a maintained contact is lost, after
/// `projection_iterations`, or as soon as three iterations in a row do not reduce the largest gap by a tenth of
/// the tolerance.
bool ProjectToContactsMaintained(const WorldView& world, const std::vector<ContactPoint>& maintained, Pose& pose,
                                 std::vector<ContactPoint>& contacts, const MotionOptions& options = {});

/// For each of `now`, the index of the contact of `before` it continues, or -1 (object-frame distance below
/// track_distance, normals within acos(track_normal_dot); each earlier contact used at most once, nearest first).
std::vector<int> TrackContacts(const std::vector<ContactPoint>& before, const std::vector<ContactPoint>& now,
                               const MotionOptions& options = {});

}  // namespace dexplan
