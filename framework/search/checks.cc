#include "dexplan/search/checks.h"

#include <algorithm>

namespace dexplan {

std::string PlacementKey(const Placement& placement) {
  std::string key;
  for (std::size_t i = 0; i < placement.size(); ++i) {
    if (i > 0) key += ',';
    key += std::to_string(placement[i]);
  }
  return key;
}

FeasibilityChecker::FeasibilityChecker(const WorldView& world, const ObjectProperties& object, const Robot& robot,
                                       const Mechanics& mechanics, const Task& task, ContactSampling sampling)
    : world_(world), object_(object), robot_(robot), mechanics_(mechanics), task_(task), sampling_(sampling),
      num_fingers_(robot.NumFingers()), has_relocation_planner_(robot.GetCapabilities().relocation_planner),
      has_contact_sampler_(robot.GetCapabilities().contact_sampler) {
  ResetCounters();
}

RobotContacts FeasibilityChecker::ToRobotContacts(const Placement& placement) const {
  RobotContacts contacts(static_cast<std::size_t>(num_fingers_));
  const auto& points = surface_points();
  for (std::size_t f = 0; f < placement.size() && f < contacts.size(); ++f) {
    if (placement[f] >= 0) {
      ContactPoint p = points[static_cast<std::size_t>(placement[f])];
      p.signed_distance = 0.0;
      contacts.fingers[f] = p;
    }
  }
  return contacts;
}

bool FeasibilityChecker::IsEmpty(const Placement& placement) const {
  return std::all_of(placement.begin(), placement.end(), [](int p) { return p < 0; });
}

void FeasibilityChecker::ResetCounters() const {
  counters_ = Counters();
  for (RejectionCounts* counts : {&counters_.rrt, &counters_.level2}) {
    counts->unreachable_by_finger.assign(static_cast<std::size_t>(num_fingers_), 0);
    counts->collision_by_finger.assign(static_cast<std::size_t>(num_fingers_), 0);
  }
}

void FeasibilityChecker::StopWhenWorkExceeds(const std::atomic<std::uint64_t>* limit, Deadline stop) const {
  work_limit_ = limit;
  work_stop_ = std::move(stop);
}

RejectionCounts& FeasibilityChecker::Rejections() const {
  return phase_ == Phase::kLevel2 ? counters_.level2 : counters_.rrt;
}

void FeasibilityChecker::AttributeRefusal(const Pose& pose, const Placement& placement, bool unreachable) const {
  RejectionCounts& counts = Rejections();
  const std::uint64_t n = unreachable ? counts.unreachable : counts.in_collision;
  if (n > 64 && n % 16 != 0) return;
  ++counts.sampled;
  bool alone = false;
  for (std::size_t f = 0; f < placement.size(); ++f) {
    if (placement[f] < 0) continue;
    Placement one(placement.size(), -1);
    one[f] = placement[f];
    const RobotContacts contacts = ToRobotContacts(one);
    if (unreachable ? !robot_.IsReachable(contacts, pose)
                    : robot_.IsReachable(contacts, pose) && robot_.InCollision(contacts, pose, world_)) {
      ++(unreachable ? counts.unreachable_by_finger : counts.collision_by_finger)[f];
      alone = true;
    }
  }
  if (!unreachable && !alone) ++counts.collision_between_fingers;
}

bool FeasibilityChecker::RobotHolds(const Pose& pose, const Placement& placement) const {
  if (IsEmpty(placement)) return true;
  ++counters_.robot_calls;
  Tick();
  RejectionCounts& counts = Rejections();
  ++counts.checked;
  const RobotContacts contacts = ToRobotContacts(placement);
  if (!robot_.IsReachable(contacts, pose)) {
    ++counts.unreachable;
    AttributeRefusal(pose, placement, true);
    return false;
  }
  if (robot_.InCollision(contacts, pose, world_)) {
    ++counts.in_collision;
    AttributeRefusal(pose, placement, false);
    return false;
  }
  return true;
}

bool FeasibilityChecker::MechanicsAllow(const Pose& pose, const Twist& twist,
                                        const std::vector<ContactPoint>& environment, const ContactMode& mode,
                                        const Placement& placement, MechanicsResult* forces) const {
  ++counters_.mechanics_calls;
  Tick();
  MechanicsQuery query;
  query.object_pose = pose;
  query.object_twist = twist;
  query.environment_contacts = environment;
  query.environment_mode = mode;
  if (!IsEmpty(placement)) query.robot_contacts = robot_.PointContacts(ToRobotContacts(placement), pose);
  query.need_forces = forces != nullptr;
  MechanicsResult result = mechanics_.CheckStep(query, object_);
  if (forces != nullptr) *forces = result;
  if (!result.feasible) ++Rejections().mechanics;
  return result.feasible;
}

bool FeasibilityChecker::StepFeasible(const Pose& pose, const Twist& twist, const std::vector<ContactPoint>& environment,
                                      const ContactMode& mode, const Placement& placement) const {
  return RobotHolds(pose, placement) && MechanicsAllow(pose, twist, environment, mode, placement);
}

bool FeasibilityChecker::HeldStill(const Pose& pose, const std::vector<ContactPoint>& environment,
                                   const Placement& placement) const {
  ++counters_.mechanics_calls;
  Tick();
  MechanicsQuery query;
  query.object_pose = pose;
  query.environment_contacts = environment;
  query.environment_mode = ContactMode::AllSticking(environment.size());
  if (!IsEmpty(placement)) query.robot_contacts = robot_.PointContacts(ToRobotContacts(placement), pose);
  query.need_forces = false;
  return mechanics_.CheckRelocation(query, object_).feasible;
}

Placement FeasibilityChecker::PresentThroughout(const Placement& before, const Placement& after) {
  Placement present(std::max(before.size(), after.size()), -1);
  for (std::size_t f = 0; f < present.size(); ++f) {
    const int b = f < before.size() ? before[f] : -1;
    const int a = f < after.size() ? after[f] : -1;
    if (a == b || b < 0) present[f] = a;  // stays (or stays free), or newly placed: put down before any is lifted
  }
  return present;
}

bool FeasibilityChecker::RelocationHoldsStill(const Pose& pose, const std::vector<ContactPoint>& environment,
                                              const Placement& before, const Placement& after,
                                              RelocationMemo* memo, bool screen) const {
  Placement present = PresentThroughout(before, after);
  present.resize(static_cast<std::size_t>(num_fingers_), -1);
  bool changes = false;
  for (std::size_t f = 0; f < present.size(); ++f) {
    changes = changes || (f < after.size() ? after[f] : -1) != (f < before.size() ? before[f] : -1);
  }
  if (!changes) return true;
  auto verdict = [&] {
    if (memo == nullptr) return HeldStill(pose, environment, present);
    for (const auto& [fingers, held] : memo->held_still) {
      if (fingers == present) return held;
    }
    // Screening, an unknown verdict is checked only where the environment must hold the object alone: that one
    // is shared by every candidate that moves all the fingers (with one finger, every candidate). Others are
    // left to RelocationFeasible, after the candidate's own checks, which usually refuse it sooner.
    if (screen && !IsEmpty(present)) return true;
    const bool held = HeldStill(pose, environment, present);
    memo->held_still.emplace_back(present, held);
    return held;
  };
  const bool held = verdict();
  if (!held) ++Rejections().relocation_not_held;
  return held;
}

bool FeasibilityChecker::RelocationFeasible(const Pose& pose, const std::vector<ContactPoint>& environment,
                                            const Placement& before, const Placement& after,
                                            RelocationMemo* memo) const {
  Placement staying(static_cast<std::size_t>(num_fingers_), -1);  // present, less the newly placed
  bool relocates = false;
  bool changes = false;
  for (std::size_t f = 0; f < staying.size(); ++f) {
    const int b = f < before.size() ? before[f] : -1;
    const int a = f < after.size() ? after[f] : -1;
    changes = changes || a != b;
    if (a == b) {
      staying[f] = a;
    } else if (b >= 0) {
      relocates = true;  // lifted, moved or released: absent during the transition
    }
  }
  if (!RobotHolds(pose, after)) return false;
  // Placing fingers holds the object still too (the verifier checks every relocation step so): the step before may
  // have moved it in a mode that cannot hold it at rest, e.g. quasi-dynamically in the air from one finger.
  if (!RelocationHoldsStill(pose, environment, before, after, memo)) return false;
  // A robot with a relocation planner must also find the fingers' path, placing new fingers included.
  if (has_relocation_planner_ && changes) {
    RelocationRequest request;
    request.object_pose = pose;
    request.from = ToRobotContacts(before);
    request.to = ToRobotContacts(after);
    const RelocationPath path = robot_.PlanRelocation(request, world_, Deadline::Never());
    if (!path.found()) {
      ++Rejections().relocation_no_path;
      return false;
    }
    // Fingers lifted before new ones are placed: those that stay hold the object alone meanwhile.
    if (relocates && !path.order.empty() && LiftsBeforePlacing(request, path.order) &&
        !HeldStill(pose, environment, staying)) {
      ++Rejections().relocation_not_held;
      return false;
    }
  }
  return true;
}

std::vector<std::vector<int>> FeasibilityChecker::ReachablePoints(const Pose& pose) const {
  std::vector<std::vector<int>> reachable(static_cast<std::size_t>(num_fingers_));
  for (int f = 0; f < num_fingers_; ++f) {
    auto& points = reachable[static_cast<std::size_t>(f)];
    points = robot_.ReachableSurfacePoints(f, pose, surface_points());
    std::sort(points.begin(), points.end());
  }
  return reachable;
}

Placement FeasibilityChecker::SampleContacts(const Pose& pose, const std::vector<ContactPoint>& environment,
                                             const Placement& previous, Rng& rng, double* weight) const {
  if (has_contact_sampler_) return SampleContacts(pose, {}, environment, previous, rng, weight);
  return SampleContacts(pose, ReachablePoints(pose), environment, previous, rng, weight);
}

Placement FeasibilityChecker::SampleContacts(const Pose& pose, const std::vector<std::vector<int>>& reachable,
                                             const std::vector<ContactPoint>& environment, const Placement& previous,
                                             Rng& rng, double* weight) const {
  Placement placement(static_cast<std::size_t>(num_fingers_), -1);
  if (has_contact_sampler_) {
    const auto sampled = robot_.SampleContacts(pose, surface_points(), ToRobotContacts(previous), rng);
    if (sampled) {
      // Map the sampled contacts back to surface points (the sampler draws from them).
      const auto& points = surface_points();
      for (std::size_t f = 0; f < placement.size(); ++f) {
        if (!sampled->fingers[f]) continue;
        for (std::size_t i = 0; i < points.size(); ++i) {
          if ((points[i].position - sampled->fingers[f]->position).norm() < 1e-9) {
            placement[f] = static_cast<int>(i);
            break;
          }
        }
      }
    }
  } else {
    std::vector<bool> taken(surface_points().size(), false);
    for (std::size_t f = 0; f < placement.size(); ++f) {
      const int before = f < previous.size() ? previous[f] : -1;
      const auto& options = reachable[f];
      const bool can_keep = before >= 0 && !taken[static_cast<std::size_t>(before)] &&
                            std::binary_search(options.begin(), options.end(), before);
      if (can_keep && rng.Bernoulli(sampling_.keep_probability)) {
        placement[f] = before;
      } else if (!options.empty() && rng.Bernoulli(sampling_.active_probability)) {
        // A free point: a few tries, then give up on this finger.
        for (int attempt = 0; attempt < 8; ++attempt) {
          const int p = options[rng.UniformInt(options.size())];
          if (!taken[static_cast<std::size_t>(p)]) {
            placement[f] = p;
            break;
          }
        }
      }
      if (placement[f] >= 0) taken[static_cast<std::size_t>(placement[f])] = true;
    }
  }
  if (weight != nullptr) {
    ContactCandidate candidate;
    candidate.contacts = ToRobotContacts(placement);
    candidate.environment_contacts = environment;
    candidate.object_center = world_.ObjectCenter();
    *weight = task_.ContactCandidateWeight(candidate);
  }
  return placement;
}

std::optional<Placement> FeasibilityChecker::FindFeasibleContacts(const Pose& pose, const Twist& twist,
                                                                 const std::vector<ContactPoint>& environment,
                                                                 const ContactMode& mode, const Placement& previous,
                                                                 Rng& rng, const Placement* relocation_from,
                                                                 const Pose* holds_at) const {
  const auto reachable = has_contact_sampler_ ? std::vector<std::vector<int>>{} : ReachablePoints(pose);
  std::vector<Placement> tried;  // a placement drawn twice is checked once
  RelocationMemo memo;
  for (int k = 0; k < sampling_.candidates; ++k) {
    Placement candidate = SampleContacts(pose, reachable, environment, previous, rng);
    if (std::find(tried.begin(), tried.end(), candidate) != tried.end()) continue;
    tried.push_back(candidate);
    // A relocation that cannot hold the object still refuses the candidate whatever its step, and candidates
    // that change the same fingers share that verdict: screened first.
    if (relocation_from != nullptr &&
        !RelocationHoldsStill(pose, environment, *relocation_from, candidate, &memo, /*screen=*/true)) {
      continue;
    }
    if (!StepFeasible(pose, twist, environment, mode, candidate)) continue;
    if (holds_at != nullptr && !RobotHolds(*holds_at, candidate)) continue;
    if (relocation_from != nullptr && !RelocationFeasible(pose, environment, *relocation_from, candidate, &memo)) {
      continue;
    }
    return candidate;
  }
  return std::nullopt;
}

}  // namespace dexplan
