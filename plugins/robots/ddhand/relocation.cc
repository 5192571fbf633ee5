#include "relocation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace ddhand {

namespace {

using dexplan::Pose;
using dexplan::Vector3;

// Path segments are checked at about the fingertip radius, but at no more than this many points each.
constexpr double kMaxSegmentPieces = 10000.0;

// One finger's relocation at one distance outside the surface: who moves, where the other finger is, and what the
// world looks like.
struct Move {
  const dexplan::WorldView& world;
  const Pose& object_pose;
  const dexplan::Deadline& deadline;
  int finger;
  std::optional<Vector3> other;  // the other finger's contact (hand frame); nothing when it rests
  const std::vector<Site>& sites;
  Vector2 centre;                // the object's centre in the hand plane
  double offset;                 // how far outside the surface the finger travels
};

enum class Verdict { kOk, kUnreachable, kEnvironment, kObject, kDeadline };

const char* VerdictText(Verdict v) {
  switch (v) {
    case Verdict::kOk: return "is fine";
    case Verdict::kUnreachable: return "is out of reach";
    case Verdict::kEnvironment: return "collides with the environment";
    case Verdict::kObject: return "touches the object";
    case Verdict::kDeadline: return "was not checked before the deadline";
  }
  return "?";
}

Vector2 PlaneOf(const Vector3& hand_point) { return Vector2(hand_point.x(), hand_point.z()); }

// The y component of a x b, for (x, z) vectors of the hand plane: positive when b is clockwise of a as seen with
// the hand's x axis to the right and z up.
double CrossY(const Vector2& a, const Vector2& b) { return a.y() * b.x() - a.x() * b.y(); }

std::string JoinReasons(const std::vector<std::string>& reasons) {
  std::string out;
  for (const auto& r : reasons) out += (out.empty() ? "" : "; ") + r;
  return out;
}

// The ways one finger can go: reposition, place and release, each at one distance outside the surface.
class SurfaceWalk {
 public:
  SurfaceWalk(const RelocationSettings& settings, const FingerChecks& checks) : settings_(settings), checks_(checks) {}

  // Active to active: off the old contact, along the surface, onto the new one.
  FingerPath Reposition(const Move& move, const dexplan::ContactPoint& from, const dexplan::ContactPoint& to) const {
    const ContactInPlane a = InPlane(move, from);
    const ContactInPlane b = InPlane(move, to);
    return SurfacePath(move, a.tip, a.xz, b.xz, {OffsetTip(move, a.xz, a.normal)},
                       {OffsetTip(move, b.xz, b.normal), b.tip});
  }

  // Inactive to active: from rest onto the contact. As the original, the finger enters the surface walk at the
  // surface point nearest to rest; when that way is blocked (rest can be beside an obstacle the nearest surface
  // point is behind, such as the walls of a hole the object is in), it goes straight to the point off the
  // contact, or enters the walk at the next nearest surface point it can reach straight from rest, and so on.
  FingerPath Place(const Move& move, const dexplan::ContactPoint& to) const {
    const ContactInPlane b = InPlane(move, to);
    const Tip rest = RestTip(move.finger);
    const std::vector<Tip> suffix = {OffsetTip(move, b.xz, b.normal), b.tip};
    const Vector2 rest_xz = PlaneOf(HandOfWorld(rest.world));
    FingerPath result;
    const Verdict at_rest = CheckTip(move, rest);
    if (at_rest == Verdict::kDeadline) {
      result.deadline = true;
      return result;
    }
    if (at_rest != Verdict::kOk) {
      result.failure = std::string("its rest posture (rest_positions) ") + VerdictText(at_rest);
      return result;
    }
    std::vector<std::string> reasons;
    bool straight_tried = false;
    auto straight = [&]() -> bool {
      straight_tried = true;
      const auto [verdict, where] = CheckPath(move, rest, suffix);
      if (verdict == Verdict::kOk) {
        result.tips = suffix;
        return true;
      }
      if (verdict == Verdict::kDeadline) {
        result.deadline = true;
        return true;
      }
      reasons.push_back("straight from rest, " + where);
      return false;
    };
    const std::vector<int> entries = SitesByDistance(move, rest_xz);
    for (std::size_t k = 0; k < entries.size(); ++k) {
      if (k == 1 && straight()) return result;
      const Site& s = move.sites[static_cast<std::size_t>(entries[k])];
      // An entry at the contact itself is the straight way.
      if ((s.xz - b.xz).norm() <= settings_.radius) {
        if (!straight_tried && straight()) return result;
        continue;
      }
      const Tip entry = OffsetTip(move, s.xz, s.normal);
      const auto [verdict, where] = CheckPath(move, rest, {entry});
      if (verdict == Verdict::kDeadline) {
        result.deadline = true;
        return result;
      }
      if (verdict != Verdict::kOk) {
        if (k == 0) reasons.push_back("to the surface point nearest to rest, " + where);
        continue;
      }
      FingerPath path = SurfacePath(move, rest, s.xz, b.xz, {entry}, suffix);
      if (path.deadline || path.failure.empty()) return path;
      if (reasons.size() < 3) {
        reasons.push_back("entering at surface point " + std::to_string(entries[k]) + ": " + path.failure);
      }
    }
    if (!straight_tried && straight()) return result;
    result.failure = "no way from rest to the contact: " + JoinReasons(reasons);
    return result;
  }

  // Active to inactive: back off along the normal (steps of a tenth of the relocation distance, while reachable,
  // until clear of the object), then to rest, straight or along the surface, when one of those ways is free.
  FingerPath Release(const Move& move, const dexplan::ContactPoint& from) const {
    const ContactInPlane a = InPlane(move, from);
    FingerPath result;
    const double step = 0.1 * move.offset;
    const double far_step = std::max(step, settings_.radius);
    constexpr int kSteps = 10;
    constexpr int kExtraSteps = 20;  // beyond the relocation distance, while still touching the object
    double distance = 0.0;
    Verdict stop = Verdict::kOk;
    for (int k = 1; k <= kSteps + kExtraSteps; ++k) {
      if (k > kSteps && !result.tips.empty() && !TouchesObject(move, result.tips.back())) break;
      distance += k <= kSteps ? step : far_step;
      const Vector2 out = a.xz - distance * a.normal;
      Tip tip;
      tip.world = WorldOfHand(Vector3(out.x(), 0.0, out.y()));
      tip.normal = a.tip.normal;
      const Verdict v = CheckTip(move, tip);
      if (v == Verdict::kDeadline) {
        result.deadline = true;
        return result;
      }
      if (v != Verdict::kOk) {
        stop = v;
        break;
      }
      result.tips.push_back(tip);
    }
    if (result.tips.empty()) {
      result.failure =
          std::string("cannot leave its contact: the first step out along the normal ") + VerdictText(stop);
      return result;
    }
    if (TouchesObject(move, result.tips.back())) {
      result.failure = std::string("cannot get clear of the object: the way out along the normal ") +
                       (stop == Verdict::kOk ? "is too short" : VerdictText(stop));
      result.tips.clear();
      return result;
    }
    result.tips.back().clear = true;
    const Tip out = result.tips.back();

    Tip rest;
    rest.world = settings_.rest[static_cast<std::size_t>(move.finger)];
    rest.clear = true;
    const Verdict straight = CheckPath(move, out, {rest}).first;
    if (straight == Verdict::kDeadline) {
      result.deadline = true;
      return result;
    }
    if (straight == Verdict::kOk) {
      result.tips.push_back(rest);
      return result;
    }
    // The straight way to rest is blocked: follow the surface to the point nearest to rest, then go there.
    const int exit_site = NearestSite(move, PlaneOf(HandOfWorld(rest.world)));
    if (exit_site >= 0) {
      const Site& s = move.sites[static_cast<std::size_t>(exit_site)];
      FingerPath around = SurfacePath(move, out, a.xz, s.xz, {}, {OffsetTip(move, s.xz, s.normal), rest});
      if (around.deadline) return around;
      if (around.failure.empty()) {
        result.tips.insert(result.tips.end(), around.tips.begin(), around.tips.end());
        return result;
      }
    }
    // No free way to rest: the finger stays clear of the object where it backed off to.
    return result;
  }

 private:
  // A contact (object frame) as the tip on it, and its hand-plane position and normal.
  struct ContactInPlane {
    Tip tip;
    Vector2 xz;
    Vector2 normal;
  };

  Vector3 HandOfWorld(const Vector3& world) const { return settings_.hand_inverse.TransformPoint(world); }
  Vector3 WorldOfHand(const Vector3& hand) const { return settings_.hand.TransformPoint(hand); }

  // --- collision ---

  bool TouchesObject(const Move& move, const Tip& tip) const {
    const TipGeometry g = checks_.Geometry(tip.world, tip.normal);
    for (int k = 0; k < g.count; ++k) {
      const auto i = static_cast<std::size_t>(k);
      if (move.world.ShapeCollidesWithObject(g.shapes[i], g.poses[i], move.object_pose)) return true;
    }
    return false;
  }

  // Whether the moving finger can be at `tip`: reachable with the other finger where it is, clear of the
  // environment, and (when tip.clear) clear of the object.
  Verdict CheckTip(const Move& move, const Tip& tip) const {
    if (move.deadline.Expired()) return Verdict::kDeadline;
    if (!checks_.Reaches(move.finger, HandOfWorld(tip.world), move.other)) return Verdict::kUnreachable;
    const TipGeometry g = checks_.Geometry(tip.world, tip.normal);
    for (int k = 0; k < g.count; ++k) {
      const auto i = static_cast<std::size_t>(k);
      if (move.world.ShapeCollidesWithEnvironment(g.shapes[i], g.poses[i])) return Verdict::kEnvironment;
    }
    if (tip.clear && TouchesObject(move, tip)) return Verdict::kObject;
    return Verdict::kOk;
  }

  // Checks every waypoint and the straight segments between them (from `start`, which is not itself checked) at
  // about the fingertip radius. Returns kOk, or the first problem and a description of where it is.
  std::pair<Verdict, std::string> CheckPath(const Move& move, const Tip& start, const std::vector<Tip>& tips) const {
    const Tip* previous = &start;
    const std::string count = std::to_string(tips.size());
    for (std::size_t k = 0; k < tips.size(); ++k) {
      const Tip& tip = tips[k];
      const Vector3 delta = tip.world - previous->world;
      const int pieces = static_cast<int>(std::min(std::ceil(delta.norm() / settings_.radius), kMaxSegmentPieces));
      for (int i = 1; i < pieces; ++i) {
        Tip mid;
        mid.world = previous->world + (static_cast<double>(i) / pieces) * delta;
        mid.normal = previous->normal.isZero() ? tip.normal : previous->normal;
        mid.clear = previous->clear && tip.clear;
        const Verdict v = CheckTip(move, mid);
        if (v != Verdict::kOk) {
          return {v, "the way to waypoint " + std::to_string(k + 1) + " of " + count + " " + VerdictText(v)};
        }
      }
      const Verdict v = CheckTip(move, tip);
      if (v != Verdict::kOk) return {v, "waypoint " + std::to_string(k + 1) + " of " + count + " " + VerdictText(v)};
      previous = &tip;
    }
    return {Verdict::kOk, ""};
  }

  // --- the surface walk ---

  Tip OffsetTip(const Move& move, const Vector2& xz, const Vector2& normal) const {
    const Vector2 out = xz - move.offset * normal;
    Tip tip;
    tip.world = WorldOfHand(Vector3(out.x(), 0.0, out.y()));
    tip.normal = settings_.hand.RotateVector(Vector3(normal.x(), 0.0, normal.y()));
    tip.clear = true;
    return tip;
  }

  ContactInPlane InPlane(const Move& move, const dexplan::ContactPoint& contact) const {
    ContactInPlane c;
    c.tip.world = move.object_pose.TransformPoint(contact.position);
    c.tip.normal = move.object_pose.RotateVector(contact.normal);
    c.tip.clear = false;
    c.xz = PlaneOf(HandOfWorld(c.tip.world));
    const Vector2 n = PlaneOf(settings_.hand_inverse.RotateVector(c.tip.normal));
    // A normal along the hand's y axis has no in-plane direction; any outward direction serves then, and the
    // checks decide.
    c.normal = n.norm() > 1e-9 ? n.normalized() : Vector2(0.0, -1.0);
    return c;
  }

  // The index of the site whose offset point is nearest to a hand-plane point, or -1 when there is none.
  int NearestSite(const Move& move, const Vector2& xz) const {
    int best = -1;
    double best_distance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < move.sites.size(); ++i) {
      const Site& s = move.sites[i];
      const double d = (s.xz - move.offset * s.normal - xz).norm();
      if (d < best_distance) {
        best_distance = d;
        best = static_cast<int>(i);
      }
    }
    return best;
  }

  // Greedy walk over the sites from `start` to `goal` in one direction around the object's centre (+1 clockwise,
  // -1 counter-clockwise): each step goes to the nearest unvisited site on that side of the current point, until
  // the goal is within the fingertip radius or nearer than every such site. Returns the visited sites in order,
  // or nothing (with the reason) when the walk does not get there within relocation_max_waypoints steps.
  std::optional<std::vector<int>> Walk(const Move& move, const Vector2& start, const Vector2& goal, int direction,
                                       std::string& why) const {
    std::vector<char> visited(move.sites.size(), 0);
    const double same = 1e-9 * settings_.scale;
    for (std::size_t i = 0; i < move.sites.size(); ++i) {
      if ((move.sites[i].xz - start).norm() <= same) visited[i] = 1;
    }
    std::vector<int> walk;
    Vector2 current = start;
    while ((goal - current).norm() > settings_.radius) {
      int best = -1;
      double best_distance = std::numeric_limits<double>::infinity();
      const Vector2 from_centre = current - move.centre;
      for (std::size_t i = 0; i < move.sites.size(); ++i) {
        if (visited[i]) continue;
        const Vector2& q = move.sites[i].xz;
        if (direction * CrossY(from_centre, q - move.centre) <= 0.0) continue;
        const double d = (q - current).norm();
        if (d < best_distance) {
          best_distance = d;
          best = static_cast<int>(i);
        }
      }
      if (best < 0 || (goal - current).norm() <= best_distance) break;
      if (walk.size() >= settings_.max_waypoints) {
        why = "did not reach the target within " + std::to_string(settings_.max_waypoints) + " surface points";
        return std::nullopt;
      }
      visited[static_cast<std::size_t>(best)] = 1;
      walk.push_back(best);
      current = move.sites[static_cast<std::size_t>(best)].xz;
    }
    return walk;
  }

  static double PathLength(const Tip& start, const std::vector<Tip>& tips) {
    double length = 0.0;
    const Vector3* previous = &start.world;
    for (const Tip& t : tips) {
      length += (t.world - *previous).norm();
      previous = &t.world;
    }
    return length;
  }

  // The shorter of the clockwise and counter-clockwise surface paths from `start` that pass every check: the tips
  // `prefix`, the walk's offset points from `walk_start` to `goal`, then `suffix`.
  FingerPath SurfacePath(const Move& move, const Tip& start, const Vector2& walk_start, const Vector2& goal,
                         const std::vector<Tip>& prefix, const std::vector<Tip>& suffix) const {
    struct Candidate {
      const char* label;
      std::vector<Tip> tips;
      double length;
    };
    std::vector<Candidate> candidates;
    std::vector<std::string> reasons;
    for (const auto& [direction, label] : {std::pair<int, const char*>{1, "clockwise"}, {-1, "counter-clockwise"}}) {
      std::string why;
      const auto walk = Walk(move, walk_start, goal, direction, why);
      if (!walk) {
        reasons.push_back(std::string("the ") + label + " walk " + why);
        continue;
      }
      std::vector<Tip> tips = prefix;
      for (int i : *walk) {
        const Site& s = move.sites[static_cast<std::size_t>(i)];
        tips.push_back(OffsetTip(move, s.xz, s.normal));
      }
      tips.insert(tips.end(), suffix.begin(), suffix.end());
      const bool duplicate = std::any_of(candidates.begin(), candidates.end(), [&](const Candidate& c) {
        return c.tips.size() == tips.size() &&
               std::equal(c.tips.begin(), c.tips.end(), tips.begin(),
                          [](const Tip& a, const Tip& b) { return a.world == b.world; });
      });
      if (duplicate) continue;
      const double length = PathLength(start, tips);
      candidates.push_back({label, std::move(tips), length});
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate& a, const Candidate& b) { return a.length < b.length; });
    FingerPath result;
    for (auto& c : candidates) {
      const auto [verdict, where] = CheckPath(move, start, c.tips);
      if (verdict == Verdict::kOk) {
        result.tips = std::move(c.tips);
        return result;
      }
      if (verdict == Verdict::kDeadline) {
        result.deadline = true;
        return result;
      }
      reasons.push_back(std::string("on the ") + c.label + " path, " + where);
    }
    result.failure = "no way along the surface: " + JoinReasons(reasons);
    return result;
  }

  // The sites ordered by the distance of their offset points from a hand-plane point, nearest first (ties by
  // index, so the order is deterministic).
  std::vector<int> SitesByDistance(const Move& move, const Vector2& xz) const {
    std::vector<std::pair<double, int>> order;
    order.reserve(move.sites.size());
    for (std::size_t i = 0; i < move.sites.size(); ++i) {
      const Site& s = move.sites[i];
      order.emplace_back((s.xz - move.offset * s.normal - xz).norm(), static_cast<int>(i));
    }
    std::sort(order.begin(), order.end());
    std::vector<int> sites;
    sites.reserve(order.size());
    for (const auto& [distance, i] : order) sites.push_back(i);
    return sites;
  }

  Tip RestTip(int finger) const {
    Tip rest;
    rest.world = settings_.rest[static_cast<std::size_t>(finger)];
    rest.clear = true;
    return rest;
  }

  const RelocationSettings& settings_;
  const FingerChecks& checks_;
};

}  // namespace

Outline RelocationPlanner::OutlineOf(const dexplan::WorldView& world, const Pose& object_pose) const {
  const Pose object_in_hand = settings_.hand_inverse * object_pose;
  const double band = std::max(settings_.plane_tolerance, settings_.radius);
  Outline outline;
  for (const auto& point : world.ObjectSurfacePoints()) {
    const Vector3 h = object_in_hand.TransformPoint(point.position);
    if (!(std::abs(h.y()) <= band)) continue;
    const Vector3 n = object_in_hand.RotateVector(point.normal);
    const Vector2 in_plane = PlaneOf(n);
    if (in_plane.norm() < 0.5) continue;  // a normal mostly along the hand's y axis: no way to it in the plane
    outline.sites.push_back({PlaneOf(h), in_plane.normalized()});
  }
  outline.centre = PlaneOf(settings_.hand_inverse.TransformPoint(object_pose.TransformPoint(world.ObjectCenter())));
  return outline;
}

FingerPath RelocationPlanner::PlanFinger(const FingerChecks& checks, const FingerRelocation& request) const {
  // The distances outside the surface, in order: relocation_distance, then half of it when the rod (radius r)
  // still clears the surface by r / 2 there.
  std::vector<double> offsets = {settings_.relocation_distance};
  if (0.5 * settings_.relocation_distance >= 1.5 * settings_.radius) {
    offsets.push_back(0.5 * settings_.relocation_distance);
  }
  const SurfaceWalk walk(settings_, checks);
  FingerPath path;
  for (const double offset : offsets) {
    const Move move{request.world, request.object_pose, request.deadline, request.finger, request.other,
                    request.outline.sites, request.outline.centre, offset};
    FingerPath attempt;
    if (request.before && request.after) {
      attempt = walk.Reposition(move, *request.before, *request.after);
    } else if (request.before) {
      attempt = walk.Release(move, *request.before);
    } else {
      attempt = walk.Place(move, *request.after);
    }
    const bool first = path.tips.empty() && path.failure.empty() && !path.deadline;
    if (first || attempt.deadline || attempt.failure.empty()) path = std::move(attempt);
    if (path.deadline || path.failure.empty()) break;
  }
  if (!path.deadline && !path.failure.empty() && offsets.size() > 1) {
    path.failure += " (and at half the relocation distance)";
  }
  return path;
}

}  // namespace ddhand
