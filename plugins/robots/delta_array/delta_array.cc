// delta_array: an array of 3-DoF linear delta robots, one spherical fingertip each (appendix II-D, algorithm.md
// section 8.2).
//
// Each robot ("finger") stands at a base location (world frame): the centre of the bottom of its workspace, a
// vertical cylinder of `workspace_radius` R and `workspace_height` H. Its fingertip is a sphere of `finger_radius`
// centred at the contact point, a clearance volume around the contact as in the original; its force model is a
// patch (3 point contacts on an equilateral triangle of the finger radius perpendicular to the normal) or a point.
//
// A set of contacts is reachable when every active fingertip (world frame) lies inside its robot's cylinder and has
// linear-delta inverse kinematics (linear_delta.h), and every two active fingertips are at least `min_spacing`
// apart horizontally in the world frame (the original computed this on object-frame coordinates; dexplan uses the
// world frame it meant). Only the fingertip spheres are checked against the environment, not the links.
//
// The joints are the carriage heights, three per robot (robot<i>_actuator<j>). A robot without a contact rests at
// the top centre of its workspace; its fingertip is then out of the way and takes part in no spacing or collision
// test. With D = |base_radius - effector_radius|, L = link_length and t = tip_offset, the whole cylinder has inverse
// kinematics when R <= D / 2 (the effector centre stays inside the triangle of the rails moved in by the effector
// radius), L >= D + R and actuator_range covers [-t + sqrt(L^2 - (D + R)^2), H - t + sqrt(L^2 - max(0, D - R)^2)]:
// [6.73, 15.66] for the defaults.
//
// The relocation planner moves the robots whose contacts change one at a time, in the SDK's RelocationOrder
// (robots that gain a contact first, so that the object is never held by fewer contacts than the framework's
// relocation check assumes; then the others; each group in index order), with the object
// still. A fingertip leaves its contact along the outward normal by `relocation_distance` (less where the workspace
// ends first), goes out to the workspace's edge, along the edge circle to the angle of the new contact's lifted
// point and back in, and comes to the new contact along its normal; or, if shorter, up to the workspace top,
// across, and down. A fingertip that loses its contact goes from the lifted point to the rest point; one that gains
// a contact comes from the rest point to the lifted point (straight, or across the top). Every point of the path,
// sampled at half the finger radius, must be inside the workspace with inverse kinematics, clear of the
// environment, clear of the object (the fingertip ball; within two finger radii of a contact, where the ball still
// overlaps the object as it peels off or settles, the fingertip's point only), and min_spacing away
// from the other robots' fingertips (at their old contacts until they have moved, then at their new ones).
//
// The joint-trajectory export puts each fingertip at its free-space position when it has one, else at its contact
// pushed into the object by contact_force / contact_stiffness along the normal (appendix equation 7), falling back
// to the contact itself when the pushed point has no inverse kinematics.
//
// Lengths are in the task's length unit; the defaults are the original delta array's, in centimetres.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <dexplan/sdk/contact.h>
#include <dexplan/sdk/robot.h>

#include "linear_delta.h"

namespace {

using dexplan::ContactPoint;
using dexplan::Pose;
using dexplan::RobotContacts;
using dexplan::Vector3;
using dexplan::VectorX;

constexpr double kPi = 3.14159265358979323846;
/// Slack on the workspace and spacing bounds, against rounding in the object-to-world transform.
constexpr double kTolerance = 1e-9;

std::string Text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

std::string Text(const Vector3& p) { return "(" + Text(p.x()) + ", " + Text(p.y()) + ", " + Text(p.z()) + ")"; }

/// An object pose as a rotation matrix and a translation, so that every world point is computed the same way.
struct Frame {
  explicit Frame(const Pose& pose) : rotation(pose.Rotation()), translation(pose.position) {}
  Vector3 Point(const Vector3& p) const { return rotation * p + translation; }
  Vector3 Direction(const Vector3& d) const { return rotation * d; }
  dexplan::Matrix3 rotation;
  Vector3 translation;
};

/// A fingertip on the object, world frame; the normal points into the object.
struct Tip {
  Vector3 position;
  Vector3 normal;
};

/// A fingertip path: its waypoints, and for each segment whether the fingertip may touch the object there (only
/// while it leaves or arrives at a contact).
struct Route {
  std::string name;
  std::vector<Vector3> waypoints;
  std::vector<bool> touches_object;

  Route(std::string route_name, const Vector3& start) : name(std::move(route_name)), waypoints{start} {}
  /// Goes on to p; a segment of no length is left out.
  void To(const Vector3& p, bool touching = false) {
    if ((p - waypoints.back()).norm() < 1e-12) return;
    waypoints.push_back(p);
    touches_object.push_back(touching);
  }
  double Length() const {
    double length = 0.0;
    for (std::size_t k = 1; k < waypoints.size(); ++k) length += (waypoints[k] - waypoints[k - 1]).norm();
    return length;
  }
};

struct PathSample {
  Vector3 point;
  bool check_object;
};

class DeltaArray : public dexplan::Robot {
 protected:
  void DoDeclareParameters(dexplan::ParameterSchema& schema) const override {
    schema
        .AddVectorList("locations", {Eigen::VectorXd::Zero(3)},
                       "base of each robot, world frame: the centre of the bottom of its cylindrical workspace")
        .Unit("cm")
        .Size(3);
    schema
        .AddDouble("finger_radius", 0.75, "fingertip radius: the clearance sphere at the contact and the patch radius")
        .Unit("cm")
        .Range(1e-6, 1e6);
    schema.AddDouble("workspace_radius", 2.4, "radius of each robot's cylindrical workspace")
        .Unit("cm")
        .Range(1e-6, 1e6);
    schema.AddDouble("workspace_height", 6.0, "height of each robot's cylindrical workspace above its base")
        .Unit("cm")
        .Range(1e-6, 1e6);
    schema.AddString("contact", "patch", "force model of each fingertip").Choices({"point", "patch"});
    schema
        .AddDouble("min_spacing", -1.0,
                   "least horizontal (world xy) distance between two active fingertips; negative: 3 x finger_radius")
        .Unit("cm")
        .Range(-1.0, 1e6);
    schema.AddDouble("base_radius", 6.0, "distance of each delta's three rails from its vertical axis")
        .Unit("cm")
        .Range(0.0, 1e6);
    schema.AddDouble("effector_radius", 1.0, "distance of the rod joints from the effector centre")
        .Unit("cm")
        .Range(0.0, 1e6);
    schema.AddDouble("link_length", 10.0, "length of the rods from the carriages to the effector")
        .Unit("cm")
        .Range(1e-6, 1e6);
    schema.AddDouble("tip_offset", 0.0, "height of the fingertip centre above the effector centre (negative: below)")
        .Unit("cm")
        .Range(-1e6, 1e6);
    schema.AddVector("actuator_range", Eigen::Vector2d(0.0, 30.0), "[lowest, highest] carriage height above the base")
        .Unit("cm")
        .Size(2);
    schema
        .AddDouble("relocation_distance", -1.0,
                   "how far a relocating fingertip backs off a contact along its normal; negative: 2 x finger_radius")
        .Unit("cm")
        .Range(-1.0, 1e6);
    schema.AddDouble("contact_force", 1.0, "desired normal force of a fingertip, for the exported joint trajectory")
        .Unit("N")
        .Range(0.0, 1e9);
    schema
        .AddDouble("contact_stiffness", 100.0,
                   "fingertip stiffness: the export pushes contacts contact_force / contact_stiffness into the object")
        .Unit("N/cm")
        .Range(1e-9, 1e12);
  }

  void DoConfigure(const dexplan::Config& config) override {
    const auto locations = config.GetVectorList("locations");
    if (locations.empty()) {
      throw dexplan::ConfigError(config.At("locations").location(),
                                 "'locations' is empty; give the base [x, y, z] of at least one robot");
    }
    for (const auto& l : locations) locations_.emplace_back(l[0], l[1], l[2]);
    finger_radius_ = config.GetDouble("finger_radius");
    workspace_radius_ = config.GetDouble("workspace_radius");
    workspace_height_ = config.GetDouble("workspace_height");
    patch_ = config.GetString("contact") == "patch";
    const double spacing = config.GetDouble("min_spacing");
    min_spacing_ = spacing < 0.0 ? 3.0 * finger_radius_ : spacing;
    const double distance = config.GetDouble("relocation_distance");
    relocation_distance_ = distance < 0.0 ? 2.0 * finger_radius_ : distance;
    contact_offset_ = config.GetDouble("contact_force") / config.GetDouble("contact_stiffness");

    delta_array::LinearDeltaGeometry geometry;
    geometry.base_radius = config.GetDouble("base_radius");
    geometry.effector_radius = config.GetDouble("effector_radius");
    geometry.link_length = config.GetDouble("link_length");
    geometry.tip_offset = config.GetDouble("tip_offset");
    const Eigen::VectorXd range = config.GetVector("actuator_range");
    geometry.actuator_min = range[0];
    geometry.actuator_max = range[1];
    if (!(geometry.actuator_min < geometry.actuator_max)) {
      throw dexplan::ConfigError(config.At("actuator_range").location(),
                                 "'actuator_range' must be [lowest, highest] with lowest < highest, got [" +
                                     Text(range[0]) + ", " + Text(range[1]) + "]");
    }
    if (std::abs(geometry.base_radius - geometry.effector_radius) < 1e-9 * (1.0 + geometry.link_length)) {
      throw dexplan::ConfigError(config.At("effector_radius").location(),
                                 "'effector_radius' must differ from 'base_radius': with equal radii every rod "
                                 "meets the robot's axis and the carriage heights do not fix the fingertip");
    }
    delta_.emplace(geometry);
    const auto rest = delta_->InverseKinematics(Vector3(0.0, 0.0, workspace_height_));
    if (!rest) {
      const double inset = std::abs(geometry.base_radius - geometry.effector_radius);
      throw dexplan::ConfigError(
          config.At("link_length").location(),
          "the rest point (the top centre of the workspace, " + Text(workspace_height_) +
              " above the base) has no inverse kinematics: it needs link_length > |base_radius - effector_radius| = " +
              Text(inset) + " and a carriage height of workspace_height - tip_offset + sqrt(link_length^2 - " +
              Text(inset) + "^2) inside actuator_range [" + Text(range[0]) + ", " + Text(range[1]) + "]");
    }
    rest_heights_ = *rest;
  }

  int DoNumFingers() const override { return NumRobots(); }
  int DoNumJoints() const override { return 3 * NumRobots(); }

  std::vector<std::string> DoJointNames() const override {
    std::vector<std::string> names;
    for (int i = 0; i < NumRobots(); ++i) {
      for (int j = 0; j < 3; ++j) names.push_back("robot" + std::to_string(i) + "_actuator" + std::to_string(j));
    }
    return names;
  }

  Capabilities DoGetCapabilities() const override {
    Capabilities capabilities;
    capabilities.relocation_planner = true;
    capabilities.joint_export = true;
    return capabilities;
  }

  dexplan::ContactModel DoFingerContactModel(int) const override {
    return patch_ ? dexplan::ContactModel::kPatch : dexplan::ContactModel::kPoint;
  }

  std::vector<ContactPoint> DoPointContacts(const RobotContacts& contacts, const Pose&) const override {
    std::vector<ContactPoint> points;
    points.reserve(contacts.size() * (patch_ ? 3 : 1));
    for (const auto& finger : contacts.fingers) {
      if (!finger) continue;
      if (patch_) {
        for (const auto& p : dexplan::PatchContactPoints(*finger, finger_radius_)) points.push_back(p);
      } else {
        points.push_back(*finger);
      }
    }
    return points;
  }

  std::optional<VectorX> DoInverseKinematics(const RobotContacts& contacts, const Pose& object_pose) const override {
    VectorX joints(3 * NumRobots());
    if (!Reach(contacts, object_pose, &joints)) return std::nullopt;
    return joints;
  }

  std::vector<Vector3> DoForwardKinematics(const VectorX& joints) const override {
    std::vector<Vector3> tips;
    tips.reserve(locations_.size());
    for (int i = 0; i < NumRobots(); ++i) {
      const Vector3 heights = joints.segment<3>(3 * i);
      const auto tip = delta_->ForwardKinematics(heights);
      if (!tip) {
        ContractViolation("ForwardKinematics", "the carriage heights " + Text(heights) + " of robot " +
                                                   std::to_string(i) + " do not assemble: rods of length " +
                                                   Text(delta_->geometry().link_length) + " cannot meet");
      }
      tips.push_back(locations_[static_cast<std::size_t>(i)] + *tip);
    }
    return tips;
  }

  bool DoIsReachable(const RobotContacts& contacts, const Pose& object_pose) const override {
    return Reach(contacts, object_pose, nullptr);
  }

  bool DoInCollision(const RobotContacts& contacts, const Pose& object_pose,
                     const dexplan::WorldView& world) const override {
    const Frame frame(object_pose);
    for (const auto& finger : contacts.fingers) {
      if (finger && world.SphereCollidesWithEnvironment(frame.Point(finger->position), finger_radius_)) return true;
    }
    return false;
  }

  // Called for every finger at every sampled pose, so most points of a large array's robots must be rejected
  // cheaply: first against the workspace's bounding sphere in the object frame (a squared distance), and only the
  // points inside it go through the exact test of IsReachable (world point, cylinder, inverse kinematics).
  std::vector<int> DoReachableSurfacePoints(int finger, const Pose& object_pose,
                                            const std::vector<ContactPoint>& surface_points) const override {
    const Frame frame(object_pose);
    const Vector3 middle = Base(finger) + Vector3(0.0, 0.0, 0.5 * workspace_height_);
    const Vector3 centre = frame.rotation.transpose() * (middle - frame.translation);
    const double bound = std::hypot(workspace_radius_, 0.5 * workspace_height_) * (1.0 + 1e-6) + 1e-6;
    std::vector<int> reachable;
    for (std::size_t i = 0; i < surface_points.size(); ++i) {
      const Vector3& p = surface_points[i].position;
      if ((p - centre).squaredNorm() > bound * bound) continue;
      if (TipReachable(finger, frame.Point(p))) reachable.push_back(static_cast<int>(i));
    }
    return reachable;
  }

  dexplan::RelocationPath DoPlanRelocation(const dexplan::RelocationRequest& request, const dexplan::WorldView& world,
                                           const dexplan::Deadline& deadline) const override {
    // Robots gaining a contact first; where that has no path (one coming in too close to one still holding),
    // those leaving first.
    dexplan::RelocationPath path = PlanInOrder(request, world, deadline, dexplan::RelocationOrder(request, true));
    if (path.status != dexplan::RelocationStatus::kNoPath) return path;
    const std::vector<int> lift_first = dexplan::RelocationOrder(request, false);
    if (!dexplan::LiftsBeforePlacing(request, lift_first)) return path;
    dexplan::RelocationPath other = PlanInOrder(request, world, deadline, lift_first);
    if (other.status != dexplan::RelocationStatus::kNoPath) return other;
    path.failure += "; leaving first: " + other.failure;
    return path;
  }

  dexplan::RelocationPath PlanInOrder(const dexplan::RelocationRequest& request, const dexplan::WorldView& world,
                                      const dexplan::Deadline& deadline, const std::vector<int>& order) const {
    const int n = NumRobots();
    const auto count = static_cast<std::size_t>(n);
    const Frame frame(request.object_pose);
    std::vector<std::optional<Tip>> from(count), to(count);
    std::vector<std::optional<Vector3>> current(count);  // the active fingertips, world frame, as the moves go
    for (std::size_t i = 0; i < count; ++i) {
      from[i] = WorldTip(frame, request.from.fingers[i]);
      to[i] = WorldTip(frame, request.to.fingers[i]);
      if (from[i]) current[i] = from[i]->position;
    }

    dexplan::RelocationPath path;
    path.fingertip_waypoints.assign(count, {});
    path.order = order;
    std::vector<int> moved;
    for (const int i : order) {
      const auto f = static_cast<std::size_t>(i);
      if (!dexplan::ContactChanged(request.from.fingers[f], request.to.fingers[f])) {
        if (from[f] && !TipReachable(i, from[f]->position)) {
          return dexplan::RelocationPath::NoPath("robot " + std::to_string(i) + " holds a contact it cannot reach, at " +
                         Text(from[f]->position));
        }
        continue;
      }
      if (deadline.Expired()) return dexplan::RelocationPath::DeadlinePassed();
      std::vector<Route> routes = Routes(i, from[f], to[f]);
      std::stable_sort(routes.begin(), routes.end(),
                       [](const Route& a, const Route& b) { return a.Length() < b.Length(); });
      std::string problems;
      const Route* chosen = nullptr;
      for (const Route& route : routes) {
        bool expired = false;
        const std::string problem = RouteProblem(i, route, current, request.object_pose, world, deadline, expired);
        if (expired) return dexplan::RelocationPath::DeadlinePassed();
        if (problem.empty()) {
          chosen = &route;
          break;
        }
        problems += (problems.empty() ? "" : "; ") + route.name + ": the fingertip " + problem;
      }
      if (!chosen) return dexplan::RelocationPath::NoPath("robot " + std::to_string(i) + " has no relocation path (" + problems + ")");
      path.fingertip_waypoints[f] = chosen->waypoints;
      current[f] = to[f] ? std::optional<Vector3>(to[f]->position) : std::nullopt;
      moved.push_back(i);
    }

    // The actuators at every waypoint, robot after robot; each path starts at its robot's old fingertip and ends at
    // its new one, and every waypoint passed the inverse-kinematics check.
    VectorX joints(3 * n);
    for (std::size_t i = 0; i < count; ++i) {
      joints.segment<3>(3 * static_cast<Eigen::Index>(i)) =
          from[i] ? Actuators(static_cast<int>(i), from[i]->position).value() : rest_heights_;
    }
    for (int i : moved) {
      for (const Vector3& waypoint : path.fingertip_waypoints[static_cast<std::size_t>(i)]) {
        joints.segment<3>(3 * i) = Actuators(i, waypoint).value();
        path.joint_waypoints.push_back(joints);
      }
    }
    path.status = dexplan::RelocationStatus::kFound;
    return path;
  }

  dexplan::JointTrajectory DoExportJointTrajectory(const std::vector<dexplan::ExecutionStep>& steps) const override {
    // Each robot's actuator heights at its target (equation 7's pushed-in contact, a waypoint, or rest).
    return dexplan::ExportFingerJoints(
        *this, steps, DoJointNames(), contact_offset_,
        [&](int i, const Vector3& world) -> std::optional<VectorX> {
          const auto heights = Actuators(i, world);
          if (!heights) return std::nullopt;
          return VectorX(*heights);
        },
        [&](int) { return VectorX(rest_heights_); });
  }

 private:
  int NumRobots() const { return static_cast<int>(locations_.size()); }
  const Vector3& Base(int robot) const { return locations_[static_cast<std::size_t>(robot)]; }
  double WorkspaceTop(int robot) const { return Base(robot).z() + workspace_height_; }
  Vector3 RestPoint(int robot) const { return Base(robot) + Vector3(0.0, 0.0, workspace_height_); }

  /// Inside the robot's workspace cylinder (inclusive, up to rounding).
  bool InWorkspace(int robot, const Vector3& p) const {
    const Vector3& base = Base(robot);
    const double dx = p.x() - base.x();
    const double dy = p.y() - base.y();
    const double r = workspace_radius_ + kTolerance;
    if (dx * dx + dy * dy > r * r) return false;
    return p.z() >= base.z() - kTolerance && p.z() <= base.z() + workspace_height_ + kTolerance;
  }
  /// The carriage heights that put the robot's fingertip at the world point p, or nothing.
  std::optional<Vector3> Actuators(int robot, const Vector3& p) const {
    return delta_->InverseKinematics(p - Base(robot));
  }
  bool TipReachable(int robot, const Vector3& p) const { return InWorkspace(robot, p) && Actuators(robot, p); }
  /// At least min_spacing apart horizontally (world xy).
  bool Spaced(const Vector3& a, const Vector3& b) const {
    if (min_spacing_ <= kTolerance) return true;
    const double least = min_spacing_ - kTolerance;
    return (a.head<2>() - b.head<2>()).squaredNorm() >= least * least;
  }

  /// The reachability test; fills `joints` (3 per robot) when given.
  bool Reach(const RobotContacts& contacts, const Pose& object_pose, VectorX* joints) const {
    const Frame frame(object_pose);
    std::vector<Vector3> active;
    active.reserve(contacts.size());
    for (int i = 0; i < NumRobots(); ++i) {
      const auto& finger = contacts.fingers[static_cast<std::size_t>(i)];
      if (!finger) {
        if (joints) joints->segment<3>(3 * i) = rest_heights_;
        continue;
      }
      const Vector3 tip = frame.Point(finger->position);
      if (!InWorkspace(i, tip)) return false;
      const auto heights = Actuators(i, tip);
      if (!heights) return false;
      if (joints) joints->segment<3>(3 * i) = *heights;
      for (const Vector3& other : active) {
        if (!Spaced(tip, other)) return false;
      }
      active.push_back(tip);
    }
    return true;
  }

  static std::optional<Tip> WorldTip(const Frame& frame, const std::optional<ContactPoint>& contact) {
    if (!contact) return std::nullopt;
    return Tip{frame.Point(contact->position), frame.Direction(contact->normal)};
  }

  /// How far p can move along the unit direction u and stay in the robot's workspace (p inside it).
  double RoomAlong(int robot, const Vector3& p, const Vector3& u) const {
    const Vector3& base = Base(robot);
    double room = std::numeric_limits<double>::infinity();
    if (u.z() > 0.0) room = (WorkspaceTop(robot) - p.z()) / u.z();
    if (u.z() < 0.0) room = (base.z() - p.z()) / u.z();
    const Eigen::Vector2d q = p.head<2>() - base.head<2>();
    const Eigen::Vector2d v = u.head<2>();
    const double a = v.squaredNorm();
    if (a > 0.0) {
      const double b = q.dot(v);
      const double c = q.squaredNorm() - workspace_radius_ * workspace_radius_;
      const double discriminant = b * b - a * c;
      if (discriminant >= 0.0) room = std::min(room, (-b + std::sqrt(discriminant)) / a);
    }
    return std::max(0.0, room);
  }
  /// Where the fingertip backs off to from a contact: along the outward normal, relocation_distance or less.
  Vector3 Lifted(int robot, const Tip& tip) const {
    const Vector3 outward = -tip.normal.normalized();
    return tip.position + std::min(relocation_distance_, RoomAlong(robot, tip.position, outward)) * outward;
  }
  Vector3 AtTop(int robot, const Vector3& p) const { return Vector3(p.x(), p.y(), WorkspaceTop(robot)); }

  /// The candidate paths of one robot's fingertip.
  std::vector<Route> Routes(int robot, const std::optional<Tip>& from, const std::optional<Tip>& to) const {
    std::vector<Route> routes;
    if (from && to) {
      const Vector3 lift = Lifted(robot, *from);
      const Vector3 land = Lifted(robot, *to);
      for (const double sweep : ArcSweeps(robot, lift, land)) {
        Route route(sweep >= 0.0 ? "around the workspace edge (counter-clockwise)"
                                 : "around the workspace edge (clockwise)",
                    from->position);
        route.To(lift, true);
        AddArc(robot, lift, land, sweep, route);
        route.To(land);
        route.To(to->position, true);
        routes.push_back(std::move(route));
      }
      Route over("over the workspace top", from->position);
      over.To(lift, true);
      over.To(AtTop(robot, lift));
      over.To(AtTop(robot, land));
      over.To(land);
      over.To(to->position, true);
      routes.push_back(std::move(over));
    } else if (to) {
      const Vector3 land = Lifted(robot, *to);
      Route straight("from the rest point", RestPoint(robot));
      straight.To(land);
      straight.To(to->position, true);
      routes.push_back(std::move(straight));
      Route across("from the rest point across the workspace top", RestPoint(robot));
      across.To(AtTop(robot, land));
      across.To(land);
      across.To(to->position, true);
      routes.push_back(std::move(across));
    } else if (from) {
      const Vector3 lift = Lifted(robot, *from);
      Route straight("to the rest point", from->position);
      straight.To(lift, true);
      straight.To(RestPoint(robot));
      routes.push_back(std::move(straight));
      Route across("to the rest point across the workspace top", from->position);
      across.To(lift, true);
      across.To(AtTop(robot, lift));
      across.To(RestPoint(robot));
      routes.push_back(std::move(across));
    }
    return routes;
  }

  /// The horizontal directions from the robot's axis to a and b (either taken from the other on the axis).
  std::pair<Eigen::Vector2d, Eigen::Vector2d> EdgeDirections(int robot, const Vector3& a, const Vector3& b) const {
    const Eigen::Vector2d axis = Base(robot).head<2>();
    const Eigen::Vector2d da = a.head<2>() - axis;
    const Eigen::Vector2d db = b.head<2>() - axis;
    const bool a_off = da.norm() > 1e-9;
    const bool b_off = db.norm() > 1e-9;
    Eigen::Vector2d ua(1.0, 0.0);
    if (a_off) {
      ua = da.normalized();
    } else if (b_off) {
      ua = db.normalized();
    }
    const Eigen::Vector2d ub = b_off ? Eigen::Vector2d(db.normalized()) : ua;
    return {ua, ub};
  }
  /// The angles to sweep along the edge circle from a's direction to b's: the short way, then the long way.
  std::vector<double> ArcSweeps(int robot, const Vector3& a, const Vector3& b) const {
    const auto [ua, ub] = EdgeDirections(robot, a, b);
    double sweep = std::atan2(ub.y(), ub.x()) - std::atan2(ua.y(), ua.x());
    if (sweep > kPi) sweep -= 2.0 * kPi;
    if (sweep <= -kPi) sweep += 2.0 * kPi;
    if (std::abs(sweep) < 1e-9) return {0.0};
    return {sweep, sweep > 0.0 ? sweep - 2.0 * kPi : sweep + 2.0 * kPi};
  }
  /// Out from a to the edge circle, along it by `sweep` (the height going linearly from a's to b's), ending at the
  /// edge point in b's direction; waypoints about a finger radius apart along the arc.
  void AddArc(int robot, const Vector3& a, const Vector3& b, double sweep, Route& route) const {
    const Eigen::Vector2d axis = Base(robot).head<2>();
    const auto [ua, ub] = EdgeDirections(robot, a, b);
    const double start = std::atan2(ua.y(), ua.x());
    const double radius = workspace_radius_;
    route.To(Vector3(axis.x() + radius * ua.x(), axis.y() + radius * ua.y(), a.z()));
    const int pieces = std::max(1, static_cast<int>(std::ceil(std::abs(sweep) * radius / finger_radius_)));
    for (int k = 1; k <= pieces; ++k) {
      const double s = static_cast<double>(k) / pieces;
      const double angle = start + s * sweep;
      route.To(Vector3(axis.x() + radius * std::cos(angle), axis.y() + radius * std::sin(angle),
                       a.z() + s * (b.z() - a.z())));
    }
  }

  /// The route's points at most half a finger radius apart, each marked with whether it must keep off the object
  /// (points on segments that leave or arrive at a contact need not).
  std::vector<PathSample> Samples(const Route& route) const {
    const double step = 0.5 * finger_radius_;
    const auto& w = route.waypoints;
    const auto& touching = route.touches_object;
    const std::size_t segments = touching.size();
    std::vector<PathSample> samples;
    samples.push_back({w[0], segments == 0 || !touching[0]});
    for (std::size_t k = 0; k < segments; ++k) {
      const Vector3 delta = w[k + 1] - w[k];
      const int pieces = std::max(1, static_cast<int>(std::ceil(delta.norm() / step)));
      for (int j = 1; j <= pieces; ++j) {
        const bool end = j == pieces;
        const bool check = !touching[k] || (end && k + 1 < segments && !touching[k + 1]);
        samples.push_back({end ? w[k + 1] : Vector3(w[k] + (static_cast<double>(j) / pieces) * delta), check});
      }
    }
    return samples;
  }

  /// Why the robot's fingertip cannot follow the route, or "" when it can. The cheap tests run on the whole route
  /// before any collision query.
  std::string RouteProblem(int robot, const Route& route, const std::vector<std::optional<Vector3>>& fingertips,
                           const Pose& object_pose, const dexplan::WorldView& world, const dexplan::Deadline& deadline,
                           bool& expired) const {
    const std::vector<PathSample> samples = Samples(route);
    for (const PathSample& s : samples) {
      if (!InWorkspace(robot, s.point)) return "leaves the workspace at " + Text(s.point);
      if (!Actuators(robot, s.point)) return "has no inverse kinematics at " + Text(s.point);
      for (std::size_t j = 0; j < fingertips.size(); ++j) {
        if (static_cast<int>(j) == robot || !fingertips[j]) continue;
        if (!Spaced(s.point, *fingertips[j])) {
          return "comes closer than min_spacing " + Text(min_spacing_) + " to robot " + std::to_string(j) +
                 "'s fingertip at " + Text(*fingertips[j]) + " (at " + Text(s.point) + ")";
        }
      }
    }
    const dexplan::Shape ball = dexplan::Shape::Sphere(finger_radius_);
    const dexplan::Shape point = dexplan::Shape::Sphere(1e-6);
    // Near a contact the fingertip ball (centred at its contact point) still overlaps the object while it peels
    // off or settles: within two radii of a contact the route's point itself must stay out of the object, so that
    // a contact close to the workspace's edge, where the way out along the normal is short, can still be left.
    const bool starts_on = !route.touches_object.empty() && route.touches_object.front();
    const bool ends_on = !route.touches_object.empty() && route.touches_object.back();
    const double near = 2.0 * finger_radius_;
    for (const PathSample& s : samples) {
      if (deadline.Expired()) {
        expired = true;
        return "the deadline passed";
      }
      if (world.SphereCollidesWithEnvironment(s.point, finger_radius_)) {
        return "collides with the environment at " + Text(s.point);
      }
      const bool peeling = (starts_on && (s.point - route.waypoints.front()).norm() < near) ||
                           (ends_on && (s.point - route.waypoints.back()).norm() < near);
      if (!s.check_object) continue;  // the segments leaving and arriving at a contact, along its normal
      const bool hits = world.ShapeCollidesWithObject(peeling ? point : ball,
                                                      Pose(s.point, Eigen::Quaterniond::Identity()), object_pose);
      if (hits) return "runs into the object at " + Text(s.point);
    }
    return "";
  }

  std::vector<Vector3> locations_;
  double finger_radius_ = 0.75;
  double workspace_radius_ = 2.4;
  double workspace_height_ = 6.0;
  bool patch_ = true;
  double min_spacing_ = 2.25;
  double relocation_distance_ = 1.5;
  double contact_offset_ = 0.01;
  std::optional<delta_array::LinearDelta> delta_;
  Vector3 rest_heights_ = Vector3::Zero();
};

}  // namespace

DEXPLAN_EXPORT_PLUGIN(delta_array, dexplan::Robot, DeltaArray, "1.0.0")
