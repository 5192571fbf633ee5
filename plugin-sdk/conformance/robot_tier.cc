// The robot tier of dexplan-plugin-check (conformance.h, docs/plugin-sdk.md): the checks of kinematics,
// reachability, point contacts, determinism and contract errors of a robot plugin configured with its defaults,
// probed with the fixed cloud of candidate contacts of robot_probes.h.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "conformance.h"
#include "dexplan/sdk/random.h"
#include "dexplan/sdk/robot.h"
#include "dexplan/sdk/termination.h"
#include "robot_probes.h"
#include "threads_probes.h"
#include "tier_support.h"

namespace dexplan::conformance {

namespace {

constexpr double kFar = 1e7;                 // a point this far from the origin is out of every workspace
constexpr double kRelativeTolerance = 1e-6;  // FK(IK(p)) = p within this times max(1, |p|)
constexpr double kPlannerSeconds = 10.0;     // the deadline of each PlanRelocation call

// --- small helpers --------------------------------------------------------------------------------------------

// How many candidates of each finger the per-point checks try: 200, fewer for hands of more than 8 fingers.
std::size_t PerFingerCap(int fingers) {
  return static_cast<std::size_t>(std::clamp(1600 / std::max(fingers, 1), 25, 200));
}

// At most `cap` fingers, evenly spread.
std::vector<int> SomeFingers(int fingers, int cap) {
  std::vector<int> all;
  for (int f = 0; f < fingers; ++f) all.push_back(f);
  return Spread(all, static_cast<std::size_t>(cap));
}

RobotContacts Single(int fingers, int finger, const ContactPoint& contact) {
  RobotContacts c(static_cast<std::size_t>(fingers));
  c.fingers[static_cast<std::size_t>(finger)] = contact;
  return c;
}

bool SameContacts(const RobotContacts& a, const RobotContacts& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto& x = a.fingers[i];
    const auto& y = b.fingers[i];
    if (x.has_value() != y.has_value()) return false;
    if (x && (x->position != y->position || x->normal != y->normal || x->signed_distance != y->signed_distance)) {
      return false;
    }
  }
  return true;
}

bool SameVectors(const std::optional<VectorX>& a, const std::optional<VectorX>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || (a->size() == b->size() && *a == *b);
}

bool SamePaths(const RelocationPath& a, const RelocationPath& b) {
  if (a.status != b.status || a.failure != b.failure || a.fingertip_waypoints != b.fingertip_waypoints) return false;
  if (a.joint_waypoints.size() != b.joint_waypoints.size()) return false;
  for (std::size_t i = 0; i < a.joint_waypoints.size(); ++i) {
    if (a.joint_waypoints[i].size() != b.joint_waypoints[i].size() || a.joint_waypoints[i] != b.joint_waypoints[i]) {
      return false;
    }
  }
  return true;
}

std::string ContactsText(const RobotContacts& c) {
  std::string s = "[";
  for (std::size_t i = 0; i < c.size(); ++i) {
    s += (i ? ", " : "");
    s += c.fingers[i] ? Fmt(c.fingers[i]->position) + " n " + Fmt(c.fingers[i]->normal) : "-";
  }
  return s + "]";
}

// --- the tests ------------------------------------------------------------------------------------------------

void ReachesSomeCandidates(const TierData& data, const Reach& reach) {
  Failures duplicates("ReachableSurfacePoints lists each candidate once");
  bool reached_first = false;
  for (std::size_t p = 0; p < data.passes.size(); ++p) {
    const Pass& pass = data.passes[p];
    std::size_t total = 0;
    std::string counts;
    for (int f = 0; f < reach.fingers; ++f) {
      const auto& indices = reach.reachable[p][static_cast<std::size_t>(f)];
      std::size_t distinct = 0;
      for (char m : reach.listed[p][static_cast<std::size_t>(f)]) distinct += m ? 1 : 0;
      if (distinct != indices.size()) {
        duplicates.Add("finger " + std::to_string(f) + " " + pass.name + ": " + std::to_string(indices.size()) +
                       " indices for " + std::to_string(distinct) + " distinct candidates");
      }
      total += distinct;
      if (f < 8) counts += (f ? ", " : "") + std::to_string(distinct);
    }
    if (reach.fingers > 8) counts += ", ...";
    std::cout << "[ robot    ] " << pass.name << ": candidates reached per finger (of " << pass.points.size()
              << "): " << counts << "\n";
    if (total == 0) {
      ADD_FAILURE() << "ReachableSurfacePoints: no reachable contact among " << pass.points.size()
                    << " candidate points within " << kLargestScale << " units of the origin " << pass.name
                    << "; the robot tier needs the configuration it checks (" << CheckedConfigDescription()
                    << ") to reach some"
                    << (p > 0 && reached_first
                            ? " (the same world points were reachable at the identity object pose: does "
                              "ReachableSurfacePoints transform them by the object pose?)"
                            : "");
    }
    if (p == 0) reached_first = total > 0;
  }
}

void InverseMatchesForward(const TierData& data, const Reach& reach, const Robot& robot) {
  Failures reachable("IsReachable accepts what ReachableSurfacePoints lists");
  Failures inverse("InverseKinematics solves what ReachableSurfacePoints lists");
  Failures forward("ForwardKinematics(InverseKinematics(contact)) puts the fingertip on the contact");
  const std::size_t cap = PerFingerCap(reach.fingers);
  for (std::size_t p = 0; p < data.passes.size(); ++p) {
    const Pass& pass = data.passes[p];
    for (int f = 0; f < reach.fingers; ++f) {
      // The finger's reference point sits FingertipStandoff outside the contact along its outward normal.
      double standoff = 0.0;
      if (!Try(forward, "FingertipStandoff, " + std::to_string(f), [&] { standoff = robot.FingertipStandoff(f); })) {
        continue;
      }
      for (int i : reach.Pick(p, f, reach.reachable[p][static_cast<std::size_t>(f)], cap)) {
        const RobotContacts contacts = Single(reach.fingers, f, pass.points[static_cast<std::size_t>(i)]);
        const Vector3 target = ReferencePoint(pass, i, standoff);
        const std::string what = "finger " + std::to_string(f) + " on " + Candidate(pass, i) + " " + pass.name;
        bool ok = false;
        if (!Try(reachable, "IsReachable, " + what, [&] { ok = robot.IsReachable(contacts, pass.pose); })) continue;
        if (!ok) reachable.Add(what + ": listed by ReachableSurfacePoints, but IsReachable is false");
        // Both forms: without the world, and in an empty one (where the robot's choice of a clear solution has
        // nothing to avoid).
        const EmptyWorld world(pass);
        for (const bool in_world : {false, true}) {
          const std::string call = in_world ? "InverseKinematics in an empty world" : "InverseKinematics";
          std::optional<VectorX> q;
          if (!Try(inverse, call + ", " + what, [&] {
                q = in_world ? robot.InverseKinematics(contacts, pass.pose, world)
                             : robot.InverseKinematics(contacts, pass.pose);
              })) {
            continue;
          }
          if (!q) {
            inverse.Add(what + ": listed by ReachableSurfacePoints, but " + call + " found no joints");
            continue;
          }
          if (q->size() != reach.joints || !q->allFinite()) {
            inverse.Add(what + ": " + call + " returned " + Fmt(*q) + " for " + std::to_string(reach.joints) +
                        " joints");
            continue;
          }
          std::vector<Vector3> tips;
          if (!Try(forward, "ForwardKinematics, " + what, [&] { tips = robot.ForwardKinematics(*q); })) continue;
          if (tips.size() != static_cast<std::size_t>(reach.fingers)) {
            forward.Add(what + ": ForwardKinematics returned " + std::to_string(tips.size()) + " fingertips for " +
                        std::to_string(reach.fingers) + " fingers");
            continue;
          }
          const Vector3& tip = tips[static_cast<std::size_t>(f)];
          const double error = (tip - target).norm();
          const double tolerance = kRelativeTolerance * std::max(1.0, target.norm());
          if (!(error <= tolerance)) {
            forward.Add(what + ": ForwardKinematics(" + Fmt(*q) + ")[" + std::to_string(f) + "] = " + Fmt(tip) +
                        " is " + Fmt(error) + " from " +
                        (standoff == 0.0 ? "the contact's world position " + Fmt(target)
                                         : Fmt(target) + ", the contact's world position moved out by the finger's "
                                                         "standoff " + Fmt(standoff)) +
                        " (tolerance " + Fmt(tolerance) + "; the joints of " + call + ")");
          }
        }
      }
    }
  }
}

void RejectsUnreachable(const TierData& data, const Reach& reach, const Robot& robot) {
  Failures reachable("IsReachable rejects what ReachableSurfacePoints does not list");
  Failures inverse("InverseKinematics rejects what ReachableSurfacePoints does not list");
  Failures far("a contact " + Fmt(kFar) + " from the origin is unreachable");
  const std::size_t cap = PerFingerCap(reach.fingers);
  for (std::size_t p = 0; p < data.passes.size(); ++p) {
    const Pass& pass = data.passes[p];
    for (int f = 0; f < reach.fingers; ++f) {
      const std::vector<int> unreached = reach.Unreached(p, f);
      for (int i : reach.Pick(p, f, unreached, cap)) {
        const RobotContacts contacts = Single(reach.fingers, f, pass.points[static_cast<std::size_t>(i)]);
        const std::string what = "finger " + std::to_string(f) + " on " + Candidate(pass, i) + " " + pass.name;
        bool ok = true;
        if (Try(reachable, "IsReachable, " + what, [&] { ok = robot.IsReachable(contacts, pass.pose); }) && ok) {
          reachable.Add(what + ": not listed by ReachableSurfacePoints, but IsReachable is true");
        }
        std::optional<VectorX> q;
        if (Try(inverse, "InverseKinematics, " + what, [&] { q = robot.InverseKinematics(contacts, pass.pose); }) &&
            q) {
          inverse.Add(what + ": not listed by ReachableSurfacePoints, but InverseKinematics returned " + Fmt(*q));
        }
      }
      // A robot that reaches every candidate has no workspace to leave (free-flying fingers).
      if (unreached.empty()) continue;
      const Pose inverse_pose = pass.pose.Inverse();
      std::vector<ContactPoint> far_points;
      for (const Vector3& w : {Vector3(kFar, 0, 0), Vector3(0, -kFar, 0), Vector3(0, 0, kFar)}) {
        far_points.emplace_back(inverse_pose.TransformPoint(w), inverse_pose.RotateVector(-w.normalized()));
      }
      for (std::size_t k = 0; k < far_points.size(); ++k) {
        const RobotContacts contacts = Single(reach.fingers, f, far_points[k]);
        const std::string what = "finger " + std::to_string(f) + " on world " +
                                 Fmt(pass.pose.TransformPoint(far_points[k].position)) + " " + pass.name +
                                 " (it does not reach every candidate)";
        bool ok = true;
        if (Try(far, "IsReachable, " + what, [&] { ok = robot.IsReachable(contacts, pass.pose); }) && ok) {
          far.Add(what + ": IsReachable is true");
        }
        std::optional<VectorX> q;
        if (Try(far, "InverseKinematics, " + what, [&] { q = robot.InverseKinematics(contacts, pass.pose); }) && q) {
          far.Add(what + ": InverseKinematics returned " + Fmt(*q));
        }
      }
      std::vector<int> listed;
      if (Try(far, "ReachableSurfacePoints(finger " + std::to_string(f) + ") of 3 far points " + pass.name,
              [&] { listed = robot.ReachableSurfacePoints(f, pass.pose, far_points); }) &&
          !listed.empty()) {
        far.Add("ReachableSurfacePoints(finger " + std::to_string(f) + ") lists " + std::to_string(listed.size()) +
                " of 3 points " + Fmt(kFar) + " from the origin " + pass.name);
      }
    }
  }
}

// What the determinism check asks before and after the optional parts run: IsReachable, InverseKinematics and
// ForwardKinematics of a few contacts per finger (reachable and not), and the rest posture.
struct KinematicsRecord {
  std::vector<std::string> what;
  std::vector<bool> reachable;
  std::vector<std::optional<VectorX>> joints;
  std::vector<std::vector<Vector3>> tips;
};

std::vector<std::pair<std::size_t, RobotContacts>> DeterminismContacts(const TierData& data, const Reach& reach,
                                                                      std::vector<std::string>& what) {
  std::vector<std::pair<std::size_t, RobotContacts>> out;
  for (std::size_t p = 0; p < data.passes.size(); ++p) {
    const Pass& pass = data.passes[p];
    out.emplace_back(p, RobotContacts(static_cast<std::size_t>(reach.fingers)));
    what.push_back("no active finger " + pass.name);
    for (int f : SomeFingers(reach.fingers, 8)) {
      std::vector<int> picks = Spread(reach.reachable[p][static_cast<std::size_t>(f)], 5);
      for (int i : Spread(reach.Unreached(p, f), 2)) picks.push_back(i);
      for (int i : picks) {
        out.emplace_back(p, Single(reach.fingers, f, pass.points[static_cast<std::size_t>(i)]));
        what.push_back("finger " + std::to_string(f) + " on " + Candidate(pass, i) + " " + pass.name);
      }
    }
  }
  return out;
}

KinematicsRecord RecordKinematics(const TierData& data, const Robot& robot,
                                  const std::vector<std::pair<std::size_t, RobotContacts>>& contacts,
                                  const std::vector<std::string>& what, Failures& failures) {
  KinematicsRecord record;
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const Pose& pose = data.passes[contacts[k].first].pose;
    bool reachable = false;
    std::optional<VectorX> q;
    std::vector<Vector3> tips;
    Try(failures, "IsReachable, " + what[k], [&] { reachable = robot.IsReachable(contacts[k].second, pose); });
    Try(failures, "InverseKinematics, " + what[k], [&] { q = robot.InverseKinematics(contacts[k].second, pose); });
    if (q) Try(failures, "ForwardKinematics, " + what[k], [&] { tips = robot.ForwardKinematics(*q); });
    record.what.push_back(what[k]);
    record.reachable.push_back(reachable);
    record.joints.push_back(q);
    record.tips.push_back(tips);
  }
  return record;
}

void CompareKinematics(const KinematicsRecord& a, const KinematicsRecord& b, const std::string& when,
                       Failures& failures) {
  for (std::size_t k = 0; k < a.what.size(); ++k) {
    if (a.reachable[k] != b.reachable[k]) {
      failures.Add(a.what[k] + ": IsReachable was " + (a.reachable[k] ? "true" : "false") + ", " + when + " " +
                   (b.reachable[k] ? "true" : "false"));
    }
    if (!SameVectors(a.joints[k], b.joints[k])) {
      failures.Add(a.what[k] + ": InverseKinematics returned " + (a.joints[k] ? Fmt(*a.joints[k]) : "nothing") + ", " +
                   when + " " + (b.joints[k] ? Fmt(*b.joints[k]) : "nothing"));
    } else if (a.tips[k] != b.tips[k]) {
      failures.Add(a.what[k] + ": ForwardKinematics of the same joints gave other fingertips " + when);
    }
  }
}

// The candidates a contact sampler draws from: those some finger reaches (up to 400) and some it does not.
std::vector<ContactPoint> SamplerSurface(const Pass& pass, const Reach& reach, std::size_t p) {
  std::vector<int> reached, unreached;
  for (std::size_t i = 0; i < pass.points.size(); ++i) {
    bool any = false;
    for (int f = 0; f < reach.fingers && !any; ++f) any = reach.Listed(p, f, static_cast<int>(i));
    (any ? reached : unreached).push_back(static_cast<int>(i));
  }
  std::vector<ContactPoint> surface;
  for (int i : Spread(reached, 400)) surface.push_back(pass.points[static_cast<std::size_t>(i)]);
  for (int i : Spread(unreached, 100)) surface.push_back(pass.points[static_cast<std::size_t>(i)]);
  return surface;
}

// The contact sampler's calls: per pass, from no contacts with 3 seeds and from one finger's reachable contact with
// a fourth, each on the pass's SamplerSurface.
struct SamplerCalls {
  struct Call {
    std::size_t pass = 0;
    RobotContacts current;
    std::uint64_t seed = 0;
    std::string what;  ///< for messages
  };
  std::vector<std::vector<ContactPoint>> surfaces;  ///< per pass
  std::vector<Call> calls;
};

SamplerCalls MakeSamplerCalls(const TierData& data, const Reach& reach) {
  SamplerCalls out;
  for (std::size_t p = 0; p < data.passes.size(); ++p) {
    const Pass& pass = data.passes[p];
    out.surfaces.push_back(SamplerSurface(pass, reach, p));
    std::vector<RobotContacts> currents(3, RobotContacts(static_cast<std::size_t>(reach.fingers)));
    for (int f = 0; f < reach.fingers; ++f) {
      const auto& r = reach.reachable[p][static_cast<std::size_t>(f)];
      if (!r.empty()) {
        currents.push_back(Single(reach.fingers, f, pass.points[static_cast<std::size_t>(r.front())]));
        break;
      }
    }
    const std::uint64_t seeds[] = {1, 7, 12345, 0xdecafULL};
    for (std::size_t k = 0; k < currents.size(); ++k) {
      out.calls.push_back({p, currents[k], seeds[k],
                           "SampleContacts " + pass.name + " from " + std::to_string(out.surfaces.back().size()) +
                               " candidates, current " + ContactsText(currents[k]) + ", seed " +
                               std::to_string(seeds[k])});
    }
  }
  return out;
}

// The relocation planner's calls: per pass, up to 3 fingers that reach at least two candidates, each moved alone
// between two of them (the others inactive), in an empty world.
struct RelocationCall {
  std::size_t pass = 0;
  RelocationRequest request;
  std::string what;  ///< for messages
};

std::vector<RelocationCall> RelocationCalls(const TierData& data, const Reach& reach) {
  std::vector<RelocationCall> out;
  for (std::size_t p = 0; p < data.passes.size(); ++p) {
    const Pass& pass = data.passes[p];
    std::vector<int> movers;
    for (int f = 0; f < reach.fingers; ++f) {
      if (reach.reachable[p][static_cast<std::size_t>(f)].size() >= 2) movers.push_back(f);
    }
    for (int f : Spread(movers, 3)) {
      const std::vector<int> ends = Spread(reach.reachable[p][static_cast<std::size_t>(f)], 2);
      RelocationCall call;
      call.pass = p;
      call.request.object_pose = pass.pose;
      call.request.from = Single(reach.fingers, f, pass.points[static_cast<std::size_t>(ends[0])]);
      call.request.to = Single(reach.fingers, f, pass.points[static_cast<std::size_t>(ends[1])]);
      call.what = "PlanRelocation of finger " + std::to_string(f) + " from " + Candidate(pass, ends[0]) + " to " +
                  Candidate(pass, ends[1]) + " " + pass.name + " in an empty world";
      out.push_back(std::move(call));
    }
  }
  return out;
}

void SameInputsSameResults(const TierData& data, const Reach& reach, const Robot& robot) {
  Failures repeat("the same call gives the same result");
  std::vector<std::string> what;
  const auto contacts = DeterminismContacts(data, reach, what);
  const KinematicsRecord first = RecordKinematics(data, robot, contacts, what, repeat);
  CompareKinematics(first, RecordKinematics(data, robot, contacts, what, repeat), "on repeat", repeat);

  // A second object reaches what the first did.
  for (int f : SomeFingers(reach.fingers, 4)) {
    std::vector<int> again;
    if (Try(repeat, "ReachableSurfacePoints(finger " + std::to_string(f) + ")",
            [&] { again = robot.ReachableSurfacePoints(f, data.passes[0].pose, data.passes[0].points); }) &&
        again != reach.reachable[0][static_cast<std::size_t>(f)]) {
      repeat.Add("ReachableSurfacePoints(finger " + std::to_string(f) + ") " + data.passes[0].name + " listed " +
                 std::to_string(reach.reachable[0][static_cast<std::size_t>(f)].size()) +
                 " candidates from a first object and " + std::to_string(again.size()) +
                 " (or others) from a second one");
    }
  }

  if (reach.capabilities.contact_sampler) {
    Failures sampler("SampleContacts with generators of the same seed gives the same contacts");
    const SamplerCalls calls = MakeSamplerCalls(data, reach);
    for (const SamplerCalls::Call& c : calls.calls) {
      const Pass& pass = data.passes[c.pass];
      const std::vector<ContactPoint>& surface = calls.surfaces[c.pass];
      Rng a(c.seed), b(c.seed);
      std::optional<RobotContacts> sa, sb;
      if (!Try(sampler, c.what, [&] { sa = robot.SampleContacts(pass.pose, surface, c.current, a); })) continue;
      if (!Try(sampler, c.what + " (again)", [&] { sb = robot.SampleContacts(pass.pose, surface, c.current, b); })) {
        continue;
      }
      if (sa.has_value() != sb.has_value() || (sa && !SameContacts(*sa, *sb))) {
        sampler.Add(c.what + ": first " + (sa ? ContactsText(*sa) : "nothing") + ", then " +
                    (sb ? ContactsText(*sb) : "nothing"));
      } else if (a.NextU64() != b.NextU64()) {
        sampler.Add(c.what + ": the same contacts, but the two generators were advanced differently");
      }
      bool ok = true;
      if (sa &&
          Try(sampler, "IsReachable of the sample of " + c.what, [&] { ok = robot.IsReachable(*sa, pass.pose); }) &&
          !ok) {
        sampler.Add(c.what + ": sampled " + ContactsText(*sa) + ", which IsReachable rejects");
      }
    }
  }

  if (reach.capabilities.relocation_planner) {
    Failures planner("PlanRelocation gives the same path on repeat");
    for (const RelocationCall& c : RelocationCalls(data, reach)) {
      const EmptyWorld world(data.passes[c.pass]);
      RelocationPath paths[2];
      bool finished = true;
      for (RelocationPath& path : paths) {
        const Deadline deadline = Deadline::After(kPlannerSeconds);
        if (!Try(planner, c.what, [&] { path = robot.PlanRelocation(c.request, world, deadline); })) {
          finished = false;
          break;
        }
        if (deadline.Expired()) {
          planner.Add(c.what + ": did not finish within " + Fmt(kPlannerSeconds) + " s");
          finished = false;
          break;
        }
      }
      if (finished && !SamePaths(paths[0], paths[1])) {
        planner.Add(c.what + ": asked twice, it gave two different paths (" +
                    std::string(RelocationStatusName(paths[0].status)) + " then " +
                    RelocationStatusName(paths[1].status) + ", " + std::to_string(paths[0].joint_waypoints.size()) +
                    " then " + std::to_string(paths[1].joint_waypoints.size()) + " joint waypoints)");
      }
    }
  }

  // Nothing the robot was asked changed what it answers.
  CompareKinematics(first, RecordKinematics(data, robot, contacts, what, repeat),
                    "after the contact sampler and the relocation planner ran", repeat);
}

void RejectsBadInputs(const TierData& data, const Reach& reach, const Robot& robot) {
  const int n = reach.fingers;
  const Pass& pass = data.passes[0];
  const Pose& pose = pass.pose;
  const EmptyWorld world(pass);
  ContactPoint contact = pass.points[0];
  for (int f = 0; f < n; ++f) {
    const auto& r = reach.reachable[0][static_cast<std::size_t>(f)];
    if (!r.empty()) {
      contact = pass.points[static_cast<std::size_t>(r.front())];
      break;
    }
  }
  auto every_method = [&](const RobotContacts& contacts, const std::string& what) {
    ExpectError([&] { robot.PointContacts(contacts, pose); }, {ErrorKind::kContract}, "PointContacts with " + what);
    ExpectError([&] { robot.InverseKinematics(contacts, pose); }, {ErrorKind::kContract},
                "InverseKinematics with " + what);
    ExpectError([&] { robot.IsReachable(contacts, pose); }, {ErrorKind::kContract}, "IsReachable with " + what);
    ExpectError([&] { robot.InCollision(contacts, pose, world); }, {ErrorKind::kContract}, "InCollision with " + what);
  };
  // Finger 0 active on a reachable candidate, the rest inactive.
  RobotContacts more;
  more.fingers.push_back(contact);
  more.fingers.resize(static_cast<std::size_t>(n + 1));
  every_method(more, "contacts for " + std::to_string(n + 1) + " fingers (the robot has " + std::to_string(n) + ")");
  every_method(RobotContacts(0), "contacts for 0 fingers (the robot has " + std::to_string(n) + ")");
  RobotContacts non_unit;
  non_unit.fingers.push_back(ContactPoint(contact.position, 2.0 * contact.normal));
  non_unit.fingers.resize(static_cast<std::size_t>(n));
  every_method(non_unit, "a contact whose normal has length 2");

  ExpectError([&] { robot.ForwardKinematics(VectorX::Zero(reach.joints + 1)); }, {ErrorKind::kContract},
              "ForwardKinematics with " + std::to_string(reach.joints + 1) + " joint values (the robot has " +
                  std::to_string(reach.joints) + " joints)");
  for (const int finger : {-1, n}) {
    ExpectError([&] { robot.ReachableSurfacePoints(finger, pose, pass.points); }, {ErrorKind::kContract},
                "ReachableSurfacePoints of finger " + std::to_string(finger) + " (the robot has " + std::to_string(n) +
                    " fingers)");
  }
}

void ExportsJointTrajectories(const TierData& data, const Reach& reach, const Robot& robot) {
  std::vector<ExecutionStep> steps;
  for (std::size_t p = 0; p < data.passes.size(); ++p) {
    const Pass& pass = data.passes[p];
    RobotContacts all(static_cast<std::size_t>(reach.fingers));
    for (int f : SomeFingers(reach.fingers, 8)) {
      for (int i : Spread(reach.reachable[p][static_cast<std::size_t>(f)], 3)) {
        steps.push_back({pass.pose, Single(reach.fingers, f, pass.points[static_cast<std::size_t>(i)]), {}});
        all.fingers[static_cast<std::size_t>(f)] = pass.points[static_cast<std::size_t>(i)];
      }
    }
    bool together = false;
    ExpectNoError([&] { together = all.NumActive() > 1 && robot.IsReachable(all, pass.pose); },
                  "IsReachable of every finger on one of its reachable candidates " + pass.name);
    if (together) steps.push_back({pass.pose, all, {}});
  }
  // A finger moving through free space between contacts, at a world point it reaches.
  for (int f = 0; f < reach.fingers; ++f) {
    const auto& r = reach.reachable[0][static_cast<std::size_t>(f)];
    if (r.empty()) continue;
    ExecutionStep free_step{data.passes[0].pose, RobotContacts(static_cast<std::size_t>(reach.fingers)), {}};
    free_step.free_fingertips.resize(static_cast<std::size_t>(reach.fingers));
    // Where the finger's reference point is when it holds that contact.
    free_step.free_fingertips[static_cast<std::size_t>(f)] =
        ReferencePoint(data.passes[0], r.back(), robot.FingertipStandoff(f));
    steps.push_back(free_step);
    break;
  }
  if (steps.empty()) GTEST_SKIP() << "no reachable contact to export";
  JointTrajectory trajectory;
  bool ok = false;
  ExpectNoError(
      [&] {
        trajectory = robot.ExportJointTrajectory(steps);
        ok = true;
      },
      "ExportJointTrajectory of " + std::to_string(steps.size()) + " steps on reachable contacts");
  if (!ok) return;
  ASSERT_EQ(trajectory.positions.size(), steps.size()) << "ExportJointTrajectory: one row per step";
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const VectorX& row = trajectory.positions[k];
    EXPECT_TRUE(row.allFinite() && row.size() == static_cast<Eigen::Index>(trajectory.joint_names.size()))
        << "ExportJointTrajectory: row " << k << " is " << Fmt(row) << " for " << trajectory.joint_names.size()
        << " joint names";
  }
}

void PointContactsAreSound(const TierData& data, const Reach& reach, const Robot& robot) {
  Failures sound("PointContacts of reachable contacts are finite, unit and at least one per active finger");
  const std::size_t cap = std::min<std::size_t>(PerFingerCap(reach.fingers), 50);
  auto check = [&](const RobotContacts& contacts, const Pose& pose, const std::string& what) {
    std::vector<ContactPoint> points;
    if (!Try(sound, "PointContacts, " + what, [&] { points = robot.PointContacts(contacts, pose); })) return;
    if (points.size() < contacts.NumActive()) {
      sound.Add(what + ": " + std::to_string(points.size()) + " point contacts for " +
                std::to_string(contacts.NumActive()) + " active fingers");
    }
    for (const ContactPoint& c : points) {
      if (!c.position.allFinite() || !c.normal.allFinite() || std::abs(c.normal.norm() - 1.0) > 1e-6) {
        sound.Add(what + ": point contact at " + Fmt(c.position) + " with normal " + Fmt(c.normal));
      }
    }
  };
  for (std::size_t p = 0; p < data.passes.size(); ++p) {
    const Pass& pass = data.passes[p];
    RobotContacts all(static_cast<std::size_t>(reach.fingers));
    for (int f = 0; f < reach.fingers; ++f) {
      const auto picks = Spread(reach.reachable[p][static_cast<std::size_t>(f)], cap);
      for (int i : picks) {
        check(Single(reach.fingers, f, pass.points[static_cast<std::size_t>(i)]), pass.pose,
              "finger " + std::to_string(f) + " on " + Candidate(pass, i) + " " + pass.name);
      }
      if (!picks.empty()) all.fingers[static_cast<std::size_t>(f)] = pass.points[static_cast<std::size_t>(picks[0])];
    }
    bool together = false;
    Try(sound, "IsReachable of every finger on its first reachable candidate " + pass.name,
        [&] { together = all.NumActive() > 1 && robot.IsReachable(all, pass.pose); });
    if (together) check(all, pass.pose, "every finger on its first reachable candidate " + pass.name);
  }
}

// Robots with visual geometry: at the joints of reachable contacts (each finger alone, and all together where
// reachable), VisualGeometry gives elements that pass its own checks, the same ones on repeat, and the same links
// in the same order for every set of joints (so that a viewer can move them).
void DrawsItsVisualGeometry(const TierData& data, const Reach& reach, const Robot& robot) {
  Failures sound("VisualGeometry at the joints of reachable contacts is sound, repeatable and keeps its links");
  std::vector<std::string> first_links;
  std::string first_what;
  int drawn = 0;
  auto check = [&](const RobotContacts& contacts, const Pose& pose, const std::string& what) {
    std::optional<VectorX> joints;
    if (!Try(sound, "InverseKinematics, " + what, [&] { joints = robot.InverseKinematics(contacts, pose); }) || !joints) {
      return;
    }
    std::vector<VisualElement> elements, again;
    if (!Try(sound, "VisualGeometry, " + what, [&] { elements = robot.VisualGeometry(*joints); })) return;
    if (!Try(sound, "VisualGeometry again, " + what, [&] { again = robot.VisualGeometry(*joints); })) return;
    ++drawn;
    bool same = elements.size() == again.size();
    for (std::size_t k = 0; same && k < elements.size(); ++k) {
      same = elements[k].link == again[k].link && elements[k].pose.ToVector() == again[k].pose.ToVector() &&
             elements[k].shape.size == again[k].shape.size;
    }
    if (!same) sound.Add(what + ": VisualGeometry of the same joints " + Fmt(*joints) + " differs on repeat");
    std::vector<std::string> links;
    for (const VisualElement& e : elements) links.push_back(e.link);
    if (first_what.empty()) {
      first_links = links;
      first_what = what;
    } else if (links != first_links) {
      sound.Add(what + ": VisualGeometry gives " + std::to_string(links.size()) + " elements, " + first_what +
                " gave " + std::to_string(first_links.size()) + " (or other links in another order); give the same "
                "elements for any joints, only their poses changing");
    }
  };
  for (std::size_t p = 0; p < data.passes.size(); ++p) {
    const Pass& pass = data.passes[p];
    RobotContacts all(static_cast<std::size_t>(reach.fingers));
    for (int f : SomeFingers(reach.fingers, 8)) {
      const auto picks = Spread(reach.reachable[p][static_cast<std::size_t>(f)], 6);
      for (int i : picks) {
        check(Single(reach.fingers, f, pass.points[static_cast<std::size_t>(i)]), pass.pose,
              "finger " + std::to_string(f) + " on " + Candidate(pass, i) + " " + pass.name);
      }
      if (!picks.empty()) all.fingers[static_cast<std::size_t>(f)] = pass.points[static_cast<std::size_t>(picks[0])];
    }
    bool together = false;
    Try(sound, "IsReachable of some fingers on their first reachable candidates " + pass.name,
        [&] { together = all.NumActive() > 1 && robot.IsReachable(all, pass.pose); });
    if (together) check(all, pass.pose, "some fingers on their first reachable candidates " + pass.name);
  }
  if (drawn == 0) GTEST_SKIP() << "no reachable contact to draw the robot at";
}

}  // namespace

void RegisterRobotTier(const std::shared_ptr<const PluginLibrary>& library, const PluginInfo& plugin) {
  if (plugin.kind != "robot") return;
  const std::string suite = "Robot/" + plugin.id;
  const std::string id = plugin.id;
  const auto data = std::make_shared<TierData>();

  using Body = void (*)(const TierData&, const Reach&, const Robot&);
  const std::pair<const char*, Body> tests[] = {
      {"InverseKinematicsMatchesForwardKinematics", &InverseMatchesForward},
      {"RejectsUnreachableContacts", &RejectsUnreachable},
      {"SameInputsSameResults", &SameInputsSameResults},
      {"RejectsBadInputs", &RejectsBadInputs},
      {"ExportsJointTrajectories", &ExportsJointTrajectories},
      {"PointContactsAreSound", &PointContactsAreSound},
      {"DrawsItsVisualGeometry", &DrawsItsVisualGeometry},
  };

  // One joint velocity limit per joint, each positive (+infinity: not known), and its names match.
  Register(suite, "NamesItsJointsAndTheirVelocityLimits", [library, id] {
    const auto robot = Configured<Robot>(library, id);
    if (!robot) return;
    ExpectNoError(
        [&] {
          EXPECT_EQ(robot->JointNames().size(), static_cast<std::size_t>(robot->NumJoints()));
          EXPECT_EQ(robot->JointVelocityLimits().size(), robot->NumJoints());
        },
        "JointNames and JointVelocityLimits");
  });
  Register(suite, "ReachesSomeCandidateContacts", [library, id, data] {
    if (const Reach* reach = GetReach(*data, library, id)) ReachesSomeCandidates(*data, *reach);
  });
  for (const auto& [name, body] : tests) {
    const std::string test = name;
    Register(suite, test, [library, id, data, test, body = body] {
      const Reach* reach = GetReach(*data, library, id);
      if (!reach) return;
      if (test == "ExportsJointTrajectories" && !reach->capabilities.joint_export) {
        GTEST_SKIP() << "'" << id << "' has no joint export";
      }
      if (test == "DrawsItsVisualGeometry" && !reach->capabilities.visual_geometry) {
        GTEST_SKIP() << "'" << id << "' has no visual geometry";
      }
      const auto robot = Configured<Robot>(library, id);
      if (!robot) return;
      body(*data, *reach, *robot);
    });
  }
}

std::vector<Probe<Robot>> RobotProbes(const TierData& data, const Reach& reach) {
  // One empty world per pass, which every thread queries at once.
  auto worlds = std::make_shared<std::vector<EmptyWorld>>();
  for (const Pass& pass : data.passes) worlds->emplace_back(pass);
  std::vector<Probe<Robot>> probes;
  auto joints_text = [](const std::optional<VectorX>& q) { return q ? Fmt(*q) : std::string("none"); };

  std::vector<std::string> what;
  const auto contacts = DeterminismContacts(data, reach, what);
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const Pose pose = data.passes[contacts[k].first].pose;
    const RobotContacts c = contacts[k].second;
    const std::size_t p = contacts[k].first;
    probes.push_back({"IsReachable, " + what[k], [c, pose](const Robot& robot) {
                        return std::string(robot.IsReachable(c, pose) ? "true" : "false");
                      }});
    probes.push_back({"InverseKinematics, and ForwardKinematics of its joints, " + what[k],
                      [c, pose, joints_text](const Robot& robot) {
                        const std::optional<VectorX> q = robot.InverseKinematics(c, pose);
                        return joints_text(q) + (q ? " -> " + Exact(robot.ForwardKinematics(*q)) : "");
                      }});
    probes.push_back({"InverseKinematics in an empty world, " + what[k],
                      [c, pose, p, worlds, joints_text](const Robot& robot) {
                        return joints_text(robot.InverseKinematics(c, pose, (*worlds)[p]));
                      }});
    probes.push_back({"InCollision in an empty world, " + what[k], [c, pose, p, worlds](const Robot& robot) {
                        return std::string(robot.InCollision(c, pose, (*worlds)[p]) ? "true" : "false");
                      }});
    probes.push_back({"PointContacts, " + what[k], [c, pose](const Robot& robot) {
                        std::string s;
                        for (const ContactPoint& point : robot.PointContacts(c, pose)) s += Exact(point) + "; ";
                        return s;
                      }});
  }

  const auto calls = std::make_shared<const SamplerCalls>(MakeSamplerCalls(data, reach));
  for (std::size_t p = 0; p < data.passes.size(); ++p) {
    const Pose pose = data.passes[p].pose;
    for (int f : SomeFingers(reach.fingers, 4)) {
      probes.push_back({"ReachableSurfacePoints(finger " + std::to_string(f) + ") of " +
                            std::to_string(calls->surfaces[p].size()) + " candidates " + data.passes[p].name,
                        [f, pose, p, calls](const Robot& robot) {
                          std::string s;
                          for (int i : robot.ReachableSurfacePoints(f, pose, calls->surfaces[p])) {
                            s += std::to_string(i) + " ";
                          }
                          return s;
                        }});
    }
  }
  if (reach.capabilities.contact_sampler) {
    for (std::size_t k = 0; k < calls->calls.size(); ++k) {
      const Pose pose = data.passes[calls->calls[k].pass].pose;
      probes.push_back({calls->calls[k].what, [k, pose, calls](const Robot& robot) {
                          const SamplerCalls::Call& c = calls->calls[k];
                          Rng rng(c.seed);
                          const std::optional<RobotContacts> sampled =
                              robot.SampleContacts(pose, calls->surfaces[c.pass], c.current, rng);
                          return (sampled ? Exact(*sampled) : std::string("nothing")) +
                                 ", then the generator gives " + std::to_string(rng.NextU64());
                        }});
    }
  }
  if (reach.capabilities.relocation_planner) {
    for (const RelocationCall& c : RelocationCalls(data, reach)) {
      const RelocationRequest request = c.request;
      probes.push_back({c.what, [request, p = c.pass, worlds](const Robot& robot) {
                          const RelocationPath path =
                              robot.PlanRelocation(request, (*worlds)[p], Deadline::After(kPlannerSeconds));
                          std::string s = std::string(RelocationStatusName(path.status)) + " " + path.failure + "; ";
                          for (const auto& tips : path.fingertip_waypoints) s += Exact(tips) + "; ";
                          for (const VectorX& q : path.joint_waypoints) s += Fmt(q) + " ";
                          s += "; order";
                          for (int f : path.order) s += " " + std::to_string(f);
                          return s;
                        }});
    }
  }
  return probes;
}

}  // namespace dexplan::conformance
