// delta_array: an array of 3-DoF linear delta robots, one spherical fingertip each (appendix II-D).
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
// relocation check assumes; then the others; each group in index order), with the object still, each along the
// shortest of its routes (routes.h: out along the normal, around the workspace's edge or over its top, in along the
// new normal; from or to the rest point) whose every point is inside the workspace with inverse kinematics, clear of
// the environment and the object, and min_spacing away from the other robots' fingertips (at their old contacts
// until they have moved, then at their new ones).
//
// The joint-trajectory export puts each fingertip at its free-space position when it has one, else at its contact
// pushed into the object by contact_force / contact_stiffness along the normal (appendix equation 7), falling back
// to the contact itself when the pushed point has no inverse kinematics.
//
// The visual geometry (for the plan viewer) draws each robot as linear_delta.h models it: a base disc under its
// workspace at its location, its three rails (faint) from the lowest to the highest carriage height, the carriages at their heights,
// the rods from each carriage to its joint on the level effector, the effector, a stem to the fingertip where
// tip_offset is not 0, and its workspace cylinder, very faint. A robot whose carriage heights do not assemble shows
// its base, rails and workspace only.
//
// Lengths are in the task's length unit; the defaults are the original delta array's, in centimetres.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <dexplan/sdk/contact.h>
#include <dexplan/sdk/robot.h>

#include "linear_delta.h"
#include "routes.h"

namespace {

using delta_array::Route;
using delta_array::Text;
using delta_array::Tip;
using dexplan::ContactPoint;
using dexplan::Pose;
using dexplan::RobotContacts;
using dexplan::Vector3;
using dexplan::VectorX;

/// Slack on the workspace and spacing bounds, against rounding in the object-to-world transform.
constexpr double kTolerance = 1e-9;

/// An object pose as a rotation matrix and a translation, so that every world point is computed the same way.
struct Frame {
  explicit Frame(const Pose& pose) : rotation(pose.Rotation()), translation(pose.position) {}
  Vector3 Point(const Vector3& p) const { return rotation * p + translation; }
  Vector3 Direction(const Vector3& d) const { return rotation * d; }
  dexplan::Matrix3 rotation;
  Vector3 translation;
};

class DeltaArray final : public dexplan::Robot, private delta_array::RouteChecks {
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
    delta_array::RouteSettings routes;
    routes.bases = locations_;
    routes.workspace_radius = workspace_radius_;
    routes.workspace_height = workspace_height_;
    routes.finger_radius = finger_radius_;
    routes.relocation_distance = distance < 0.0 ? 2.0 * finger_radius_ : distance;
    routes.min_spacing = min_spacing_;
    routes_ = delta_array::RoutePlanner(std::move(routes));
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
    capabilities.visual_geometry = true;
    return capabilities;
  }

  std::vector<dexplan::VisualElement> DoVisualGeometry(const VectorX& joints) const override {
    using dexplan::VisualElement;
    constexpr std::uint32_t kLink = 0x4a6fa5, kBody = 0x37474f, kRail = 0x78909c;
    constexpr double kPi = 3.14159265358979323846;
    const delta_array::LinearDeltaGeometry& g = delta_->geometry();
    const double thin = 0.2 * finger_radius_;
    std::vector<VisualElement> elements;
    elements.reserve(static_cast<std::size_t>(NumRobots()) * 14);
    for (int i = 0; i < NumRobots(); ++i) {
      const std::string name = "robot" + std::to_string(i);
      const Vector3& base = Base(i);
      const Vector3 heights = joints.segment<3>(3 * i);
      elements.push_back(VisualElement::Segment(name + "_base", i, base - Vector3(0, 0, thin), base,
                                                workspace_radius_, kBody, 0.45));
      const auto tip = delta_->ForwardKinematics(heights);
      const Vector3 effector = tip ? Vector3(base + *tip - Vector3(0, 0, g.tip_offset)) : Vector3(base);
      for (int j = 0; j < 3; ++j) {
        const double angle = kPi / 2.0 + 2.0 * kPi * j / 3.0;  // the rails' angles, as in linear_delta.cc
        const Vector3 out(std::cos(angle), std::sin(angle), 0.0);
        const Vector3 rail = base + g.base_radius * out;
        const std::string leg = name + "_" + std::to_string(j);
        elements.push_back(VisualElement::Segment(leg + "_rail", i, rail + Vector3(0, 0, g.actuator_min),
                                                  rail + Vector3(0, 0, g.actuator_max), 0.5 * thin, kRail, 0.35));
        if (!tip) continue;
        const Vector3 carriage = rail + Vector3(0, 0, heights[j]);
        elements.push_back(VisualElement::Primitive(leg + "_carriage", i, dexplan::Shape::Box(Vector3::Constant(4 * thin)),
                                                    Pose(carriage, Eigen::Quaterniond::Identity()), kBody));
        elements.push_back(VisualElement::Segment(leg + "_rod", i, carriage, effector + g.effector_radius * out,
                                                  0.5 * thin, kLink));
      }
      if (tip) {
        elements.push_back(VisualElement::Segment(name + "_effector", i, effector - Vector3(0, 0, 0.5 * thin),
                                                  effector + Vector3(0, 0, 0.5 * thin),
                                                  std::max(g.effector_radius, 2 * thin), kLink));
        if (std::abs(g.tip_offset) > 0.0) {
          elements.push_back(VisualElement::Segment(name + "_stem", i, effector, base + *tip, 0.5 * thin, kLink));
        }
      }
      elements.push_back(VisualElement::Segment(name + "_workspace", i, base, base + Vector3(0, 0, workspace_height_),
                                                workspace_radius_, kLink, 0.08));
    }
    return elements;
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
      std::vector<Route> routes = routes_.Routes(i, from[f], to[f]);
      std::stable_sort(routes.begin(), routes.end(),
                       [](const Route& a, const Route& b) { return a.Length() < b.Length(); });
      std::string problems;
      const Route* chosen = nullptr;
      for (const Route& route : routes) {
        bool expired = false;
        const std::string problem =
            routes_.RouteProblem(*this, i, route, current, request.object_pose, world, deadline, expired);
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

  /// Inside the robot's workspace cylinder (inclusive, up to rounding).
  bool InWorkspace(int robot, const Vector3& p) const override {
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
  bool HasInverseKinematics(int robot, const Vector3& p) const override { return Actuators(robot, p).has_value(); }
  bool TipReachable(int robot, const Vector3& p) const { return InWorkspace(robot, p) && Actuators(robot, p); }
  /// At least min_spacing apart horizontally (world xy).
  bool Spaced(const Vector3& a, const Vector3& b) const override {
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

  std::vector<Vector3> locations_;
  double finger_radius_ = 0.75;
  double workspace_radius_ = 2.4;
  double workspace_height_ = 6.0;
  bool patch_ = true;
  double min_spacing_ = 2.25;
  double contact_offset_ = 0.01;
  std::optional<delta_array::LinearDelta> delta_;
  Vector3 rest_heights_ = Vector3::Zero();
  delta_array::RoutePlanner routes_;
};

}  // namespace

DEXPLAN_EXPORT_PLUGIN(delta_array, dexplan::Robot, DeltaArray, "1.0.0")
