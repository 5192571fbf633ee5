// urdf_hand: any hand described by a URDF file plus a few lines of YAML, with no C++.
//
// The URDF (read with urdfdom, model.h) gives the links, joints, limits, mimic joints and collision elements; the
// config names the fingertips (a link, the tip point in that link's frame, the tip radius and the contact model),
// the world pose of the URDF root link, the scale (task units per URDF metre), the values of joints no finger moves
// and the link pairs exempt from self-collision. Each fingertip's chain from the root is a finger (kinematics.h);
// the joints are the fingers' joints, finger by finger, in chain order, named as in the URDF.
//
// Kinematic convention: each fingertip is a sphere of its radius. With `touch: sphere` (the default) it may touch
// the object with any point of its surface, as a real fingertip's pad does: its `point` is the sphere's centre,
// which inverse kinematics puts one radius outside the contact along the contact's outward normal and forward
// kinematics returns (the SDK's FingertipStandoff is the radius). With `touch: end` the finger touches with one
// point, its `point` (on the tip's surface, e.g. the end of the finger), which inverse kinematics puts on the
// contact itself (standoff 0). The radius is also that of the tip's contact patch (3 point contacts on it for the
// patch model, dexplan/sdk/contact.h) and of the tip sphere tested against the environment, centred one radius
// outside the contact along the normal, so that the sphere's surface touches the contact.
//
// Reachability is each finger's inverse kinematics under its joint limits (damped least squares from the nearest
// sampled configurations, then Ceres), behind a reach grid sampled at Configure that rejects most points first.
// Collision: every link's collision elements against the environment, every link but the fingertips in contact
// against the object, and links of different fingers (and the palm) against each other (collision.h).
// Relocation: each moving finger lifts off along the contact normal, travels in joint space with the other fingers
// holding (straight line, else OMPL RRTConnect + simplification, relocation.h) and approaches along the new normal.
// The joint export pushes contacts in by contact_force / contact_stiffness (equation 7).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <dexplan/sdk/contact.h>
#include <dexplan/sdk/robot.h>

#include "caches.h"
#include "collision.h"
#include "kinematics.h"
#include "model.h"
#include "parameters.h"
#include "relocation.h"
#include "visual.h"

namespace {

using dexplan::ConfigError;
using dexplan::ContactPoint;
using dexplan::Pose;
using dexplan::RobotContacts;
using urdf_hand::ClearCache;
using urdf_hand::HashDoubles;
using urdf_hand::IkCache;
using urdf_hand::NextInstanceId;
using urdf_hand::VectorX;
using Vector3 = Eigen::Vector3d;

std::string FolderOf(const std::string& file) {
  const auto slash = file.find_last_of('/');
  return slash == std::string::npos ? std::string() : file.substr(0, slash + 1);
}

std::uint32_t Mix(std::uint32_t h, double v) {
  std::uint64_t bits = 0;
  static_assert(sizeof(bits) == sizeof(v), "double is 64 bits");
  std::memcpy(&bits, &v, sizeof(v));
  h ^= static_cast<std::uint32_t>(bits ^ (bits >> 32)) + 0x9e3779b9u + (h << 6) + (h >> 2);
  return h;
}

// Inverse kinematics solutions tried for a lift-off or approach point before it counts as colliding.
constexpr int kOffContactSolutions = 4;
constexpr int kClearSolutions = 6;  // tried for a contact whose first solution's links collide

class UrdfHand final : public dexplan::Robot {
 protected:
  void DoDeclareParameters(dexplan::ParameterSchema& schema) const override { urdf_hand::DeclareParameters(schema); }

  void DoConfigure(const dexplan::Config& config) override {
    const dexplan::Config& urdf_value = config.At("urdf");
    std::string path = urdf_value.AsString();
    if (path.empty()) throw ConfigError(urdf_value.location(), "'urdf' is empty: name the hand's URDF file");
    if (path.front() != '/') path = FolderOf(urdf_value.location().file) + path;
    urdf_hand::Model model = urdf_hand::LoadModel(path, urdf_value.location());

    const Eigen::VectorXd pose = config.GetVector("base_pose");
    if (!(pose.tail<4>().norm() > 1e-9)) {
      throw ConfigError(config.At("base_pose").location(), "'base_pose' has a zero quaternion; give [x y z qx qy qz qw]");
    }
    base_ = Pose::FromVector(pose);
    base_inverse_ = base_.Inverse();
    scale_ = config.GetDouble("scale");

    std::vector<urdf_hand::FingertipSpec> tips;
    std::vector<bool> sphere;
    for (const auto& entry : config.At("fingertips").AsList()) {
      urdf_hand::FingertipSpec t;
      t.link = entry.GetString("link");
      t.point = entry.GetVector("point");
      t.radius = entry.GetDouble("radius");
      t.patch = entry.GetString("model") == "patch";
      sphere.push_back(entry.GetString("touch") == "sphere");
      t.rest = entry.GetVector("rest");
      t.where = entry.location();
      tips.push_back(t);
    }
    if (tips.empty()) {
      throw ConfigError(config.At("fingertips").location(),
                        "'fingertips' is empty: name each fingertip, e.g. fingertips: [{link: index_tip, radius: 0.01}]");
    }
    std::vector<urdf_hand::JointValueSpec> values;
    for (const auto& entry : config.At("joint_values").AsList()) {
      values.push_back({entry.GetString("joint"), entry.GetDouble("value"), entry.location()});
    }
    kinematics_ = urdf_hand::Kinematics(std::move(model), std::move(tips), values, config.location(),
                                        static_cast<int>(config.GetInt("reach_samples")));
    instance_ = NextInstanceId();  // results cached for an earlier configuration are not this one's
    const urdf_hand::Model& m = kinematics_.model();
    std::vector<std::pair<int, int>> allowed;
    for (const auto& entry : config.At("allowed_collisions").AsList()) {
      std::pair<int, int> p;
      for (const char* key : {"a", "b"}) {
        const std::string& name = entry.GetString(key);
        const int link = m.FindLink(name);
        if (link < 0) {
          const std::string near = dexplan::SuggestNearest(name, m.LinkNames());
          throw ConfigError(entry.At(key).location(), "allowed_collisions: link '" + name + "' is not in " + m.file +
                                                          (near.empty() ? "" : "; did you mean '" + near + "'?"));
        }
        (key[0] == 'a' ? p.first : p.second) = link;
      }
      allowed.push_back(p);
    }
    collision_ = urdf_hand::HandCollision(kinematics_, allowed, base_, scale_);
    tip_links_.clear();
    standoff_.clear();
    for (int f = 0; f < kinematics_.NumFingers(); ++f) {
      tip_links_.push_back(kinematics_.finger(f).tip_link);
      standoff_.push_back(sphere[static_cast<std::size_t>(f)] ? scale_ * kinematics_.finger(f).radius : 0.0);
    }
    // The rest posture must be free of self-collision, or every check would fail: name the pair to allow.
    const auto rest = collision_.SelfCollision(collision_.Place(kinematics_, kinematics_.ModelValues(kinematics_.Rest())));
    if (rest) {
      // At the fingertips when allowed_collisions is not written in the file (a default has no line).
      const dexplan::SourceLocation& given = config.At("allowed_collisions").location();
      throw ConfigError(given.line > 0 ? given : config.At("fingertips").location(),
                        "links '" + m.links[static_cast<std::size_t>(rest->first)].name + "' and '" +
                            m.links[static_cast<std::size_t>(rest->second)].name + "' of " + m.file +
                            " collide at the rest joints; add {a: " + m.links[static_cast<std::size_t>(rest->first)].name +
                            ", b: " + m.links[static_cast<std::size_t>(rest->second)].name + "} to allowed_collisions");
    }
    contact_offset_ = scale_ * config.GetDouble("contact_force") / config.GetDouble("contact_stiffness");
    lift_ = scale_ * config.GetDouble("relocation_lift");
    resolution_ = config.GetDouble("relocation_resolution");
    search_iterations_ = static_cast<unsigned>(config.GetInt("relocation_search_iterations"));
  }

  int DoNumFingers() const override { return kinematics_.NumFingers(); }
  int DoNumJoints() const override { return kinematics_.NumJoints(); }
  std::vector<std::string> DoJointNames() const override { return kinematics_.JointNames(); }

  // The URDF's <limit velocity=...> of each joint (in the URDF's units, as the joints are), unknown where it gives none.
  dexplan::VectorX DoJointVelocityLimits() const override {
    dexplan::VectorX limits(kinematics_.NumJoints());
    for (int f = 0; f < kinematics_.NumFingers(); ++f) {
      const urdf_hand::Finger& finger = kinematics_.finger(f);
      for (int k = 0; k < finger.size(); ++k) {
        const double v = kinematics_.model().joints[static_cast<std::size_t>(finger.joints[static_cast<std::size_t>(k)])].velocity;
        limits[finger.offset + k] = v > 0.0 ? v : std::numeric_limits<double>::infinity();
      }
    }
    return limits;
  }

  Capabilities DoGetCapabilities() const override {
    Capabilities c;
    c.relocation_planner = true;
    c.joint_export = true;
    c.visual_geometry = true;
    return c;
  }

  std::vector<dexplan::VisualElement> DoVisualGeometry(const VectorX& joints) const override {
    return urdf_hand::VisualElements(kinematics_, collision_, base_, scale_, joints);
  }

  dexplan::ContactModel DoFingerContactModel(int finger) const override {
    return kinematics_.finger(finger).patch ? dexplan::ContactModel::kPatch : dexplan::ContactModel::kPoint;
  }

  double DoFingertipStandoff(int finger) const override { return standoff_[static_cast<std::size_t>(finger)]; }

  std::vector<ContactPoint> DoPointContacts(const RobotContacts& contacts, const Pose&) const override {
    std::vector<ContactPoint> points;
    for (std::size_t f = 0; f < contacts.size(); ++f) {
      if (!contacts.fingers[f]) continue;
      const auto& finger = kinematics_.finger(static_cast<int>(f));
      if (finger.patch) {
        for (const auto& p : dexplan::PatchContactPoints(*contacts.fingers[f], scale_ * finger.radius)) points.push_back(p);
      } else {
        points.push_back(*contacts.fingers[f]);
      }
    }
    return points;
  }

  std::optional<VectorX> DoInverseKinematics(const RobotContacts& contacts, const Pose& object_pose) const override {
    return HandJoints(contacts, object_pose);
  }

  std::optional<VectorX> DoInverseKinematicsInWorld(const RobotContacts& contacts, const Pose& object_pose,
                                                    const dexplan::WorldView& world) const override {
    return HandJoints(contacts, object_pose, &world);
  }

  std::vector<Vector3> DoForwardKinematics(const VectorX& joints) const override {
    std::vector<Vector3> tips;
    for (int f = 0; f < kinematics_.NumFingers(); ++f) tips.push_back(TipWorld(f, joints));
    return tips;
  }

  bool DoIsReachable(const RobotContacts& contacts, const Pose& object_pose) const override {
    return HandJoints(contacts, object_pose).has_value();
  }

  bool DoInCollision(const RobotContacts& contacts, const Pose& object_pose, const dexplan::WorldView& world) const override {
    std::vector<bool> clear;
    const auto q = HandJoints(contacts, object_pose, &world, &clear);
    if (!q) return true;  // the contacts cannot be held at all
    std::vector<bool> in_contact(static_cast<std::size_t>(kinematics_.NumFingers()), false);
    for (std::size_t f = 0; f < contacts.size(); ++f) in_contact[f] = contacts.fingers[f].has_value();
    // The links ClearJoints found clear of the world are not tested against it again.
    if (HandCollides(*q, in_contact, object_pose, world, -1, false, &clear)) return true;
    // The tips in contact: their spheres, outside the object, against the environment.
    for (std::size_t f = 0; f < contacts.size(); ++f) {
      if (!contacts.fingers[f]) continue;
      const double r = scale_ * kinematics_.finger(static_cast<int>(f)).radius;
      const Vector3 p = object_pose.TransformPoint(contacts.fingers[f]->position);
      const Vector3 n = object_pose.RotateVector(contacts.fingers[f]->normal);
      if (world.SphereCollidesWithEnvironment(p - r * n, r)) return true;
    }
    return false;
  }

  std::vector<int> DoReachableSurfacePoints(int finger, const Pose& object_pose,
                                            const std::vector<ContactPoint>& surface_points) const override {
    std::vector<int> reachable;
    for (std::size_t i = 0; i < surface_points.size(); ++i) {
      if (SolveCached(finger, RootOfWorld(TargetOf(finger, object_pose, surface_points[i])))) {
        reachable.push_back(static_cast<int>(i));
      }
    }
    return reachable;
  }

  dexplan::RelocationPath DoPlanRelocation(const dexplan::RelocationRequest& request, const dexplan::WorldView& world,
                                           const dexplan::Deadline& deadline) const override {
    return PlanInSomeOrder(request, world, deadline);
  }
  // Fingers placed from rest first (nothing lifts before they hold), the others in finger order; where that has
  // no path (a finger's new contact in the way of a finger still at its old one, say), the others in the reverse
  // order (the search checks that the fingers that stay, with the placed ones, hold the object while all the
  // others are off, so their order is free), then the placed fingers last (accepted only when the fingers that
  // stay hold the object alone). The first order's failure is the one reported.
  dexplan::RelocationPath PlanInSomeOrder(const dexplan::RelocationRequest& request, const dexplan::WorldView& world,
                                         const dexplan::Deadline& deadline) const {
    const std::vector<int> placed_first = dexplan::RelocationOrder(request);
    std::vector<int> reversed = placed_first;
    const auto placed = [&](int f) {
      const auto fi = static_cast<std::size_t>(f);
      return !request.from.fingers[fi].has_value() && request.to.fingers[fi].has_value();
    };
    std::reverse(std::find_if_not(reversed.begin(), reversed.end(), placed), reversed.end());
    dexplan::RelocationPath first = Relocate(request, world, deadline, placed_first);
    std::vector<std::vector<int>> tried = {placed_first};
    for (const std::vector<int>& order : {reversed, dexplan::RelocationOrder(request, false)}) {
      if (first.status != dexplan::RelocationStatus::kNoPath) return first;
      if (std::find(tried.begin(), tried.end(), order) != tried.end()) continue;
      tried.push_back(order);
      dexplan::RelocationPath other = Relocate(request, world, deadline, order);
      if (other.status != dexplan::RelocationStatus::kNoPath) return other;
    }
    return first;
  }

  // The relocation with the fingers moving one after another in `order`.
  dexplan::RelocationPath Relocate(const dexplan::RelocationRequest& request, const dexplan::WorldView& world,
                                   const dexplan::Deadline& deadline, const std::vector<int>& order) const {
    if (deadline.Expired()) return dexplan::RelocationPath::DeadlinePassed();
    const int n = kinematics_.NumFingers();
    const Pose& pose = request.object_pose;
    auto current = HandJoints(request.from, pose, &world);
    if (!current) return dexplan::RelocationPath::NoPath("the fingers cannot hold their current contacts");
    VectorX q = *current;
    std::vector<bool> in_contact(static_cast<std::size_t>(n), false);
    for (int f = 0; f < n; ++f) in_contact[static_cast<std::size_t>(f)] = request.from.fingers[static_cast<std::size_t>(f)].has_value();
    dexplan::RelocationPath result;
    result.fingertip_waypoints.assign(static_cast<std::size_t>(n), {});
    for (const int f : order) {
      if (f < 0 || f >= n) continue;
      const auto fi = static_cast<std::size_t>(f);
      const auto& before = request.from.fingers[fi];
      const auto& after = request.to.fingers[fi];
      if (!dexplan::ContactChanged(before, after)) continue;
      const auto& finger = kinematics_.finger(f);
      const std::string who = "finger " + std::to_string(f) + " (" + finger.tip_name + ")";
      const VectorX start = q.segment(finger.offset, finger.size());
      // Every sample: within limits, no link in collision; the tip may touch the object only while lifting off
      // and approaching (it moves along the normal there).
      in_contact[fi] = false;
      auto valid_with = [&](bool tip_free) {
        return [&, tip_free](const VectorX& qf) {
          if (!kinematics_.WithinLimits(f, qf)) return false;
          VectorX hand = q;
          hand.segment(finger.offset, finger.size()) = qf;
          if (HandCollides(hand, in_contact, pose, world, f, tip_free)) return false;
          return true;
        };
      };
      const std::function<bool(const VectorX&)> near_object = valid_with(false);
      const std::function<bool(const VectorX&)> travelling = valid_with(true);
      // The joints at the new contact: the solution the search's collision check used (unseeded), else one near
      // the current joints.
      VectorX goal = finger.rest;
      if (after) {
        const Vector3 target = RootOfWorld(TargetOf(f, pose, *after));
        auto g = ClearJoints(f, target, pose, world);
        if (!g) g = kinematics_.Solve(f, target, &start);
        if (!g) return dexplan::RelocationPath::NoPath(who + ": the new contact is out of reach");
        goal = *g;
      }
      // The lift-off and approach points: off each contact along its normal, clear of everything, with a clear
      // straight move to or from the contact.
      VectorX lift = start, approach = finger.rest;
      if (before) {
        std::string why;
        const auto s = OffContact(f, pose, *before, start, travelling, near_object, &why);
        if (!s) return dexplan::RelocationPath::NoPath(who + ": lifting off along the normal: " + why);
        lift = *s;
      }
      if (after) {
        std::string why;
        const auto a = OffContact(f, pose, *after, goal, travelling, near_object, &why);
        if (!a) return dexplan::RelocationPath::NoPath(who + ": approaching along the normal: " + why);
        approach = *a;
      }
      std::vector<VectorX> waypoints;
      if (before) waypoints.push_back(lift);
      std::uint32_t seed = 17u + static_cast<std::uint32_t>(f);
      for (Eigen::Index k = 0; k < lift.size(); ++k) seed = Mix(Mix(seed, lift[k]), approach[k]);
      const urdf_hand::JointPath travel = urdf_hand::PlanJointPath(finger.lower, finger.upper, lift, approach,
                                                                   travelling, resolution_, deadline, search_iterations_, seed);
      if (travel.status == urdf_hand::JointPath::Status::kDeadline) return dexplan::RelocationPath::DeadlinePassed();
      if (travel.status != urdf_hand::JointPath::Status::kFound) {
        return dexplan::RelocationPath::NoPath(who + ": " + travel.failure);
      }
      waypoints.insert(waypoints.end(), travel.waypoints.begin(), travel.waypoints.end());
      if (after) waypoints.push_back(goal);
      for (const VectorX& w : waypoints) {
        q.segment(finger.offset, finger.size()) = w;
        result.joint_waypoints.push_back(q);
        result.fingertip_waypoints[fi].push_back(TipWorld(f, q));
      }
      q.segment(finger.offset, finger.size()) = goal;
      in_contact[fi] = after.has_value();
    }
    result.order = order;
    result.status = dexplan::RelocationStatus::kFound;
    return result;
  }

  dexplan::JointTrajectory DoExportJointTrajectory(const std::vector<dexplan::ExecutionStep>& steps) const override {
    return dexplan::ExportFingerJoints(
        *this, steps, kinematics_.JointNames(), contact_offset_,
        [&](int f, const Vector3& world) { return kinematics_.Solve(f, RootOfWorld(world)); },
        [&](int f) { return kinematics_.finger(f).rest; }, [&](int f) { return standoff_[static_cast<std::size_t>(f)]; });
  }

 private:
  Vector3 RootOfWorld(const Vector3& world) const { return base_inverse_.TransformPoint(world) / scale_; }
  Vector3 WorldOfRoot(const Vector3& root) const { return base_.TransformPoint(scale_ * root); }

  Vector3 TipWorld(int f, const VectorX& hand_joints) const {
    const auto& finger = kinematics_.finger(f);
    return WorldOfRoot(kinematics_.Tip(f, hand_joints.segment(finger.offset, finger.size())));
  }

  // The inverse kinematics of the search's checks (ReachableSurfacePoints, IsReachable, InCollision,
  // InverseKinematics, all alike, so that they agree): damped least squares from the nearest sampled
  // configurations, without Ceres, which finds next to nothing more on targets in reach (dexplan_urdf_hand_bench:
  // both 100 %) but costs 20 times as much on the near misses, and these calls are mostly near misses.
  static urdf_hand::IkOptions SearchIk() {
    urdf_hand::IkOptions options;
    options.use_ceres = false;
    return options;
  }

  // The start of a cache key for finger f of this configuration.
  std::uint64_t Seed(int f) const { return instance_ * 0x9e3779b97f4a7c15ull + static_cast<std::uint64_t>(f); }

  // kinematics_.Solve(f, target, nullptr, SearchIk()) through this thread's cache.
  std::optional<VectorX> SolveCached(int f, const Vector3& target) const {
    thread_local IkCache cache;
    const std::uint64_t h = HashDoubles(Seed(f), target.data(), 3);
    IkCache::Entry& e = cache.slots[h % IkCache::kSlots];
    if (e.owner == instance_ && e.finger == f && e.target == target) return e.joints;
    e.joints = kinematics_.Solve(f, target, nullptr, SearchIk());
    e.owner = instance_;
    e.finger = f;
    e.target = target;
    return e.joints;
  }

  // Finger f's joints for its reference point at `target` (root frame) with the object at object_pose: the
  // search's solution (SolveCached) where finger f's links but its tip are clear of the object and the
  // environment there, else the first of a few other solutions that is (a finger can often reach a point on the
  // object's far side around it as well as through it), else the search's solution. Through this thread's cache.
  std::optional<VectorX> ClearJoints(int f, const Vector3& target, const Pose& object_pose,
                                     const dexplan::WorldView& world, bool* clear = nullptr) const {
    thread_local ClearCache cache;
    std::uint64_t h = HashDoubles(Seed(f), target.data(), 3);
    h = HashDoubles(h, object_pose.position.data(), 3);
    h = HashDoubles(h, object_pose.orientation.coeffs().data(), 4);
    ClearCache::Entry& e = cache.slots[h % ClearCache::kSlots];
    if (e.owner == instance_ && e.world == &world && e.finger == f && e.target == target &&
        e.object_pose.position == object_pose.position &&
        e.object_pose.orientation.coeffs() == object_pose.orientation.coeffs()) {
      if (clear != nullptr) *clear = e.clear;
      return e.joints;
    }
    std::optional<VectorX> joints = SolveCached(f, target);
    bool is_clear = joints && FingerClear(f, *joints, object_pose, world);
    if (joints && !is_clear) {
      for (const VectorX& q : kinematics_.Solutions(f, target, nullptr, kClearSolutions, SearchIk())) {
        if (FingerClear(f, q, object_pose, world)) {
          joints = q;
          is_clear = true;
          break;
        }
      }
    }
    if (clear != nullptr) *clear = is_clear;
    e.clear = is_clear;
    e.owner = instance_;
    e.world = &world;
    e.finger = f;
    e.target = target;
    e.object_pose = object_pose;
    e.joints = joints;
    return joints;
  }

  // Whether finger f's links but its tip, at its joints qf (the others at rest), are clear of the object and the
  // environment.
  bool FingerClear(int f, const VectorX& qf, const Pose& object_pose, const dexplan::WorldView& world) const {
    VectorX q = kinematics_.Rest();
    const auto& finger = kinematics_.finger(f);
    q.segment(finger.offset, finger.size()) = qf;
    for (const auto& s : collision_.Place(kinematics_, kinematics_.ModelValues(q))) {
      if (collision_.FingerOf(s.link) != f || s.link == tip_links_[static_cast<std::size_t>(f)]) continue;
      if (world.ShapeCollidesWithEnvironment(s.shape, s.pose) ||
          world.ShapeCollidesWithObject(s.shape, s.pose, object_pose)) {
        return false;
      }
    }
    return true;
  }

  // Finger f's reference point for holding contact c (object frame) at object_pose, world frame: the contact
  // moved out by the finger's standoff along the outward normal (the normal points into the object).
  Vector3 TargetOf(int f, const Pose& object_pose, const ContactPoint& c) const {
    return object_pose.TransformPoint(c.position) - standoff_[static_cast<std::size_t>(f)] * object_pose.RotateVector(c.normal);
  }

  // Finger f's joints off contact c along its outward normal, by relocation_lift or, where that is out of reach,
  // by a half or a quarter of it or the least clearance, but always far enough that the travelling tip's sphere is clear of the surface
  // (a quarter of the radius beyond touching): the first of a few inverse kinematics solutions (from `at`, the
  // joints at the contact, then from sampled ones) that is `clear` and joined to `at` by a straight joint-space
  // move that is `near_clear`. Nothing, with `why`, when none is.
  std::optional<VectorX> OffContact(int f, const Pose& object_pose, const ContactPoint& c, const VectorX& at,
                                    const std::function<bool(const VectorX&)>& clear,
                                    const std::function<bool(const VectorX&)>& near_clear, std::string* why) const {
    const Vector3 p = TargetOf(f, object_pose, c);
    const Vector3 out = -object_pose.RotateVector(c.normal);
    const double r = scale_ * kinematics_.finger(f).radius;
    const double least = std::max(0.25 * r, 1.25 * r - standoff_[static_cast<std::size_t>(f)]);
    // Straight out along the normal first; where that leaves the finger's reach (a contact at the edge of it),
    // out and back towards the palm, still away from the surface.
    const Vector3 home = (base_.position - p).normalized();
    bool reached = false;
    for (const double towards_palm : {0.0, 1.0, 2.5}) {
      const Vector3 direction = (out + towards_palm * home).normalized();
      if (!(direction.dot(out) > 0.2)) continue;
      double previous = -1;
      for (const double fraction : {1.0, 0.5, 0.25, 0.0}) {  // 0: the least clearance
        const double d = std::max(least, fraction * lift_) / direction.dot(out);
        if (d == previous) continue;
        previous = d;
        for (const VectorX& q : kinematics_.Solutions(f, RootOfWorld(p + d * direction), &at, kOffContactSolutions)) {
          reached = true;
          if (clear(q) && urdf_hand::SegmentValid(q, at, resolution_, near_clear)) return q;
        }
      }
    }
    *why = reached ? "every point within reach collides, or its straight move to the contact does"
                   : "no point along the normal is within reach";
    return std::nullopt;
  }

  // The hand's joints holding these contacts (rest for fingers without one), or nothing: the search's inverse
  // kinematics (SolveCached), so that every check of one set of contacts sees the same joints; in a world, each
  // finger's ClearJoints (what InCollision, PlanRelocation and a plan's joints use).
  // `clear`, in a world: per finger, whether its links (but the tip) are known clear of the object and the
  // environment at these joints (ClearJoints tested them).
  std::optional<VectorX> HandJoints(const RobotContacts& contacts, const Pose& object_pose,
                                    const dexplan::WorldView* world = nullptr,
                                    std::vector<bool>* clear = nullptr) const {
    VectorX q = kinematics_.Rest();
    if (clear != nullptr) clear->assign(static_cast<std::size_t>(kinematics_.NumFingers()), false);
    for (std::size_t f = 0; f < contacts.size(); ++f) {
      if (!contacts.fingers[f]) continue;
      const int finger = static_cast<int>(f);
      const Vector3 target = RootOfWorld(TargetOf(finger, object_pose, *contacts.fingers[f]));
      bool finger_clear = false;
      const auto qf = world != nullptr ? ClearJoints(finger, target, object_pose, *world, &finger_clear)
                                       : SolveCached(finger, target);
      if (clear != nullptr) (*clear)[f] = finger_clear;
      if (!qf) return std::nullopt;
      q.segment(kinematics_.finger(finger).offset, kinematics_.finger(finger).size()) = *qf;
    }
    return q;
  }

  // Whether the hand at joints q collides: links against the environment, links against the object (but the tips
  // of fingers in contact), links of different fingers against each other. With `only` >= 0, only that finger's
  // links are tested against the world (the others hold still and were checked); `tip_free`: that finger's tip is
  // travelling, so its tip sphere is tested against the object too. `known_clear`: per finger, links already
  // found clear of the world at these joints (ClearJoints), tested for self-collision only.
  bool HandCollides(const VectorX& q, const std::vector<bool>& in_contact, const Pose& object_pose,
                    const dexplan::WorldView& world, int only, bool tip_free = false,
                    const std::vector<bool>* known_clear = nullptr) const {
    const std::vector<urdf_hand::PlacedShape> placed = collision_.Place(kinematics_, kinematics_.ModelValues(q));
    for (const auto& s : placed) {
      const int group = collision_.FingerOf(s.link);
      if (only >= 0 && group != only) continue;
      if (group >= 0 && known_clear != nullptr && (*known_clear)[static_cast<std::size_t>(group)]) continue;
      const bool tip = group >= 0 && s.link == tip_links_[static_cast<std::size_t>(group)];
      const bool tip_in_contact = tip && in_contact[static_cast<std::size_t>(group)];
      // The tip link of a finger in contact is represented by its tip sphere outside the object instead.
      if (!tip_in_contact && world.ShapeCollidesWithEnvironment(s.shape, s.pose)) return true;
      // Against the object: every link but a tip in contact, or a moving tip lifting off or approaching.
      const bool tip_near_object = tip && group == only && !tip_free;
      if (!tip_in_contact && !tip_near_object && world.ShapeCollidesWithObject(s.shape, s.pose, object_pose)) return true;
    }
    if (only >= 0 && tip_free) {
      const double r = scale_ * kinematics_.finger(only).radius;
      const Pose at(TipWorld(only, q), Eigen::Quaterniond::Identity());
      if (world.ShapeCollidesWithObject(dexplan::Shape::Sphere(r), at, object_pose)) return true;
      if (world.ShapeCollidesWithEnvironment(dexplan::Shape::Sphere(r), at)) return true;
    }
    return collision_.SelfCollision(placed).has_value();
  }

  urdf_hand::Kinematics kinematics_;
  urdf_hand::HandCollision collision_;
  std::vector<int> tip_links_;
  std::uint64_t instance_ = 0;     ///< this configuration's id, for the IK cache
  std::vector<double> standoff_;  ///< per finger, task units: the radius for touch: sphere, else 0
  Pose base_;
  Pose base_inverse_;
  double scale_ = 1.0;
  double contact_offset_ = 1e-3;
  double lift_ = 0.02;
  double resolution_ = 0.05;
  unsigned search_iterations_ = 2000;
};

}  // namespace

DEXPLAN_EXPORT_PLUGIN(urdf_hand, dexplan::Robot, UrdfHand, "0.1.0")
