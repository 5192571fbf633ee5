#include "dexplan/motion/motion.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

#include "dexplan/sdk/contact.h"
#include "dexplan/sdk/errors.h"
#include "dexplan/sdk/math.h"
#include "dexplan/sdk/solvers.h"
#include "dexplan/modes/contact_modes.h"

namespace dexplan {

void MotionOptions::SetContactThreshold(double threshold) {
  const MotionOptions defaults;
  const double unit = threshold / kDefaultContactThreshold;
  projection_tolerance = defaults.projection_tolerance * unit;
  penetration_limit = defaults.penetration_limit * unit;
  track_distance = defaults.track_distance * unit;
}

namespace {

double Size(const Twist& t, const MotionOptions& o) {
  return o.translation_weight * t.head<3>().norm() + o.rotation_weight * t.tail<3>().norm();
}

// Whether contact i of a mode is maintained (contacting).
bool Maintained(const ContactMode& mode, std::size_t i) { return mode.IsContacting(i); }

}  // namespace

const char* StopReasonName(StopReason reason) {
  switch (reason) {
    case StopReason::kReachedTarget: return "reached target";
    case StopReason::kZeroVelocity: return "no motion allowed";
    case StopReason::kInfeasible: return "step refused";
    case StopReason::kNewContact: return "new contact";
    case StopReason::kLostContact: return "lost contact";
    case StopReason::kPenetration: return "penetration";
    case StopReason::kProjectionFailed: return "projection failed";
    case StopReason::kReversal: return "velocity reversal";
    case StopReason::kStepLimit: return "step limit";
  }
  return "?";
}

Twist VelocityUnderMode(const std::vector<ContactPoint>& contacts, const ContactMode& mode, const Twist& desired,
                        double translation_weight, double rotation_weight) {
  if (mode.size() != contacts.size()) {
    throw ContractError("VelocityUnderMode: the mode has " + std::to_string(mode.size()) + " entries for " +
                        std::to_string(contacts.size()) + " contacts");
  }
  Eigen::MatrixXd C, G;
  ModeVelocityConstraints(contacts, mode, C, G);
  Eigen::Matrix<double, 6, 6> E = Eigen::Matrix<double, 6, 6>::Zero();
  E.diagonal() << Vector3::Constant(std::sqrt(std::max(translation_weight, 1e-12))),
      Vector3::Constant(std::sqrt(std::max(rotation_weight, 1e-12)));
  const LseiResult r = SolveLsei(E, E * desired, C, Eigen::VectorXd::Zero(C.rows()), G,
                                 Eigen::VectorXd::Zero(G.rows()));
  if (!r.feasible) return Twist::Zero();  // rest always satisfies the homogeneous constraints; rounding only
  return r.x;
}

std::vector<int> TrackContacts(const std::vector<ContactPoint>& before, const std::vector<ContactPoint>& now,
                               const MotionOptions& options) {
  std::vector<int> match(now.size(), -1);
  std::vector<bool> used(before.size(), false);
  // All candidate pairs, nearest first; each contact of either side used once.
  struct Pair {
    double distance;
    std::size_t now, before;
  };
  std::vector<Pair> pairs;
  for (std::size_t j = 0; j < now.size(); ++j) {
    for (std::size_t i = 0; i < before.size(); ++i) {
      const double d = (now[j].position - before[i].position).norm();
      if (d < options.track_distance && now[j].normal.dot(before[i].normal) > options.track_normal_dot) {
        pairs.push_back({d, j, i});
      }
    }
  }
  std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.distance < b.distance; });
  for (const auto& p : pairs) {
    if (match[p.now] >= 0 || used[p.before]) continue;
    match[p.now] = static_cast<int>(p.before);
    used[p.before] = true;
  }
  return match;
}

bool ProjectToContactsMaintained(const WorldView& world, const std::vector<ContactPoint>& maintained, Pose& pose,
                                 std::vector<ContactPoint>& contacts, const MotionOptions& options) {
  double best = std::numeric_limits<double>::infinity();
  int stalled = 0;
  for (int it = 0; it <= options.projection_iterations; ++it) {
    contacts = world.EnvironmentContacts(pose);
    if (maintained.empty()) return true;
    const std::vector<int> match = TrackContacts(maintained, contacts, options);
    std::vector<bool> found(maintained.size(), false);
    std::vector<std::size_t> rows;
    double worst = 0.0;
    for (std::size_t j = 0; j < contacts.size(); ++j) {
      if (match[j] < 0) continue;
      found[static_cast<std::size_t>(match[j])] = true;
      rows.push_back(j);
      worst = std::max(worst, std::abs(contacts[j].signed_distance));
    }
    if (std::find(found.begin(), found.end(), false) != found.end()) return false;  // a maintained contact is gone
    if (worst <= 0.5 * options.projection_tolerance) return true;
    if (it == options.projection_iterations) break;
    // Gauss-Newton that no longer closes the gaps (contacts that cannot all be kept) will not: three iterations
    // without the worst gap falling by a tenth of the tolerance end it.
    if (worst < best - 0.1 * options.projection_tolerance) {
      best = worst;
      stalled = 0;
    } else if (++stalled == 3) {
      break;
    }
    // Damped Gauss-Newton on the gaps: N delta = -d, with N the normal rows (moving along +n opens a gap).
    Eigen::MatrixXd N(static_cast<Eigen::Index>(rows.size()), 6);
    Eigen::VectorXd d(static_cast<Eigen::Index>(rows.size()));
    for (std::size_t k = 0; k < rows.size(); ++k) {
      N.row(static_cast<Eigen::Index>(k)) = ContactNormalRow(contacts[rows[k]]);
      d[static_cast<Eigen::Index>(k)] = contacts[rows[k]].signed_distance;
    }
    const Eigen::MatrixXd NNt = N * N.transpose() + 1e-3 * Eigen::MatrixXd::Identity(N.rows(), N.rows());
    Twist delta = -N.transpose() * NNt.ldlt().solve(d);
    const double size = delta.norm();
    if (size > 0.02) delta *= 0.02 / size;
    pose = IntegrateBodyTwist(pose, delta);
  }
  return false;
}

ExtendResult ExtendWithContactMode(const WorldView& world, const Pose& start, const std::vector<ContactPoint>& contacts,
                                   const Pose& target, const ContactMode& mode, const StepCheck& check,
                                   const MotionOptions& options) {
  if (mode.size() != contacts.size()) {
    throw ContractError("ExtendWithContactMode: the mode has " + std::to_string(mode.size()) + " entries for " +
                        std::to_string(contacts.size()) + " contacts");
  }
  ExtendResult result;
  result.path.push_back(start);
  result.path_contacts.push_back(contacts);
  result.reason = StopReason::kStepLimit;
  Pose x = start;
  std::vector<ContactPoint> current = contacts;
  ContactMode current_mode = mode;
  Twist previous_velocity = Twist::Zero();
  double step = options.step;
  double since_check = std::numeric_limits<double>::infinity();
  int steps = 0;
  int attempts = 0;
  const int max_attempts = 4 * options.max_steps;

  while (steps < options.max_steps && attempts++ < max_attempts) {
    const Twist towards = BodyTwistTowards(x, target);
    if (Size(towards, options) < options.velocity_tolerance) {
      result.reason = StopReason::kReachedTarget;
      break;
    }
    Twist v = VelocityUnderMode(current, current_mode, towards, options.translation_weight, options.rotation_weight);
    const double size = Size(v, options);
    if (size < options.velocity_tolerance) {
      result.reason = StopReason::kZeroVelocity;
      break;
    }
    if (previous_velocity.dot(v) < -1e-5) {
      result.reason = StopReason::kReversal;
      break;
    }
    if (size > step) v *= step / size;

    Pose next = IntegrateBodyTwist(x, v);
    std::vector<ContactPoint> now = world.EnvironmentContacts(next);
    std::vector<int> match = TrackContacts(current, now, options);
    auto lost_a_maintained_contact = [&] {
      std::vector<bool> kept(current.size(), false);
      for (int m : match) {
        if (m >= 0) kept[static_cast<std::size_t>(m)] = true;
      }
      for (std::size_t i = 0; i < current.size(); ++i) {
        if (Maintained(current_mode, i) && !kept[i]) return true;
      }
      return false;
    };
    auto shrink_or_stop = [&](StopReason reason) {
      if (step / 1.5 >= options.min_step) {
        step /= 1.5;
        return false;  // retry from x with a smaller step
      }
      result.reason = reason;
      return true;
    };

    // Keep the maintained contacts: project back onto them when they drifted.
    double drift = 0.0;
    for (std::size_t j = 0; j < now.size(); ++j) {
      if (match[j] >= 0 && Maintained(current_mode, static_cast<std::size_t>(match[j]))) {
        drift = std::max(drift, std::abs(now[j].signed_distance));
      }
    }
    if (!lost_a_maintained_contact() && drift > options.projection_tolerance) {
      std::vector<ContactPoint> maintained;
      double lever = 0.0;  // the farthest maintained contact from the object's origin
      for (std::size_t i = 0; i < current.size(); ++i) {
        if (!Maintained(current_mode, i)) continue;
        maintained.push_back(current[i]);
        lever = std::max(lever, current[i].position.norm());
      }
      // A projection may move the object by at most two steps (below), which changes the gap of a point at
      // distance r from the origin by at most 2 step (1 / translation_weight + r / rotation_weight): a drift
      // beyond that (the step went deep into something) cannot be projected away, so shrink the step at once.
      const double reach = 2.0 * options.step *
                           (1.0 / std::max(options.translation_weight, 1e-12) +
                            lever / std::max(options.rotation_weight, 1e-12));
      if (drift > reach + options.projection_tolerance ||
          !ProjectToContactsMaintained(world, maintained, next, now, options)) {
        if (shrink_or_stop(StopReason::kProjectionFailed)) break;
        continue;
      }
      match = TrackContacts(current, now, options);
      // The projection must not jump: the path stays continuous (steps of at most twice the step size).
      if (PoseDistance(x, next, options.translation_weight, options.rotation_weight) > 2.0 * options.step) {
        if (shrink_or_stop(StopReason::kProjectionFailed)) break;
        continue;
      }
    }
    if (lost_a_maintained_contact()) {
      if (shrink_or_stop(StopReason::kLostContact)) break;
      continue;
    }
    bool penetrating = false;
    for (const auto& c : now) penetrating = penetrating || c.signed_distance < -options.penetration_limit;
    if (penetrating) {
      if (shrink_or_stop(StopReason::kPenetration)) break;
      continue;
    }

    // Points that came within the contact threshold but are moving away, not touching (the rest of a face that
    // lifts off as the object pivots about its edge), are no new contacts: leave them out.
    {
      std::size_t kept = 0;
      for (std::size_t j = 0; j < now.size(); ++j) {
        const bool separating = match[j] < 0 && now[j].signed_distance > options.projection_tolerance &&
                                now[j].normal.dot(v.head<3>() + v.tail<3>().cross(now[j].position)) > 0.0;
        if (separating) continue;
        now[kept] = now[j];
        match[kept] = match[j];
        ++kept;
      }
      now.resize(kept);
      match.resize(kept);
    }

    // The step as made (after projection), in the mode its motion has: the same twist and mode that Level 2 and
    // the verifier derive from the two poses, so a path the check passed passes there too.
    if (since_check >= options.check_interval) {
      const Twist made = BodyTwistTowards(x, next);
      if (!check(x, next, made, current, ModeOfVelocity(current, made))) {
        result.reason = StopReason::kInfeasible;
        break;
      }
      since_check = 0.0;
    }

    // Follow the contacts into the new pose: each keeps its mode entry; contacts that separated away are gone.
    ContactMode next_mode(std::vector<ContactState>(now.size()),
                          current_mode.IsCsOnly() ? std::vector<SlidingDirection>{}
                                                  : std::vector<SlidingDirection>(now.size()));
    bool new_contact = false;
    for (std::size_t j = 0; j < now.size(); ++j) {
      if (match[j] < 0) {
        new_contact = true;
        continue;
      }
      const auto i = static_cast<std::size_t>(match[j]);
      next_mode.states[j] = current_mode.states[i];
      if (!current_mode.IsCsOnly()) next_mode.sliding[j] = current_mode.sliding[i];
    }
    result.path.push_back(next);
    result.path_contacts.push_back(now);
    ++steps;
    since_check += Size(v, options);
    if (new_contact) {
      // The object touched something new: stop there, with the new contact in the set (contacting).
      result.reason = StopReason::kNewContact;
      current = now;
      current_mode = next_mode;
      x = next;
      break;
    }
    x = next;
    current = std::move(now);
    current_mode = std::move(next_mode);
    previous_velocity = v;
    step = std::min(options.step, step * 1.5);
  }
  result.contacts = std::move(current);
  result.mode = std::move(current_mode);
  return result;
}

}  // namespace dexplan
