#include "routes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace delta_array {

namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

std::string Text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

std::string Text(const Vector3& p) { return "(" + Text(p.x()) + ", " + Text(p.y()) + ", " + Text(p.z()) + ")"; }

std::vector<Route> RoutePlanner::Routes(int robot, const std::optional<Tip>& from, const std::optional<Tip>& to) const {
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

std::string RoutePlanner::RouteProblem(const RouteChecks& checks, int robot, const Route& route,
                                       const std::vector<std::optional<Vector3>>& fingertips,
                                       const dexplan::Pose& object_pose, const dexplan::WorldView& world,
                                       const dexplan::Deadline& deadline, bool& expired) const {
  const std::vector<PathSample> samples = Samples(route);
  for (const PathSample& s : samples) {
    if (!checks.InWorkspace(robot, s.point)) return "leaves the workspace at " + Text(s.point);
    if (!checks.HasInverseKinematics(robot, s.point)) return "has no inverse kinematics at " + Text(s.point);
    for (std::size_t j = 0; j < fingertips.size(); ++j) {
      if (static_cast<int>(j) == robot || !fingertips[j]) continue;
      if (!checks.Spaced(s.point, *fingertips[j])) {
        return "comes closer than min_spacing " + Text(settings_.min_spacing) + " to robot " + std::to_string(j) +
               "'s fingertip at " + Text(*fingertips[j]) + " (at " + Text(s.point) + ")";
      }
    }
  }
  const dexplan::Shape ball = dexplan::Shape::Sphere(settings_.finger_radius);
  const dexplan::Shape point = dexplan::Shape::Sphere(1e-6);
  // Near a contact the fingertip ball (centred at its contact point) still overlaps the object while it peels
  // off or settles: within two radii of a contact the route's point itself must stay out of the object, so that
  // a contact close to the workspace's edge, where the way out along the normal is short, can still be left.
  const bool starts_on = !route.touches_object.empty() && route.touches_object.front();
  const bool ends_on = !route.touches_object.empty() && route.touches_object.back();
  const double near = 2.0 * settings_.finger_radius;
  for (const PathSample& s : samples) {
    if (deadline.Expired()) {
      expired = true;
      return "the deadline passed";
    }
    if (world.SphereCollidesWithEnvironment(s.point, settings_.finger_radius)) {
      return "collides with the environment at " + Text(s.point);
    }
    const bool peeling = (starts_on && (s.point - route.waypoints.front()).norm() < near) ||
                         (ends_on && (s.point - route.waypoints.back()).norm() < near);
    if (!s.check_object) continue;  // the segments leaving and arriving at a contact, along its normal
    const dexplan::Pose at(s.point, Eigen::Quaterniond::Identity());
    const bool hits = world.ShapeCollidesWithObject(peeling ? point : ball, at, object_pose);
    if (hits) return "runs into the object at " + Text(s.point);
  }
  return "";
}

/// How far p can move along the unit direction u and stay in the robot's workspace (p inside it).
double RoutePlanner::RoomAlong(int robot, const Vector3& p, const Vector3& u) const {
  const Vector3& base = Base(robot);
  double room = std::numeric_limits<double>::infinity();
  if (u.z() > 0.0) room = (WorkspaceTop(robot) - p.z()) / u.z();
  if (u.z() < 0.0) room = (base.z() - p.z()) / u.z();
  const Eigen::Vector2d q = p.head<2>() - base.head<2>();
  const Eigen::Vector2d v = u.head<2>();
  const double a = v.squaredNorm();
  if (a > 0.0) {
    const double b = q.dot(v);
    const double c = q.squaredNorm() - settings_.workspace_radius * settings_.workspace_radius;
    const double discriminant = b * b - a * c;
    if (discriminant >= 0.0) room = std::min(room, (-b + std::sqrt(discriminant)) / a);
  }
  return std::max(0.0, room);
}

/// Where the fingertip backs off to from a contact: along the outward normal, relocation_distance or less.
Vector3 RoutePlanner::Lifted(int robot, const Tip& tip) const {
  const Vector3 outward = -tip.normal.normalized();
  return tip.position + std::min(settings_.relocation_distance, RoomAlong(robot, tip.position, outward)) * outward;
}

/// The horizontal directions from the robot's axis to a and b (either taken from the other on the axis).
std::pair<Eigen::Vector2d, Eigen::Vector2d> RoutePlanner::EdgeDirections(int robot, const Vector3& a,
                                                                         const Vector3& b) const {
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
std::vector<double> RoutePlanner::ArcSweeps(int robot, const Vector3& a, const Vector3& b) const {
  const auto [ua, ub] = EdgeDirections(robot, a, b);
  double sweep = std::atan2(ub.y(), ub.x()) - std::atan2(ua.y(), ua.x());
  if (sweep > kPi) sweep -= 2.0 * kPi;
  if (sweep <= -kPi) sweep += 2.0 * kPi;
  if (std::abs(sweep) < 1e-9) return {0.0};
  return {sweep, sweep > 0.0 ? sweep - 2.0 * kPi : sweep + 2.0 * kPi};
}

/// Out from a to the edge circle, along it by `sweep` (the height going linearly from a's to b's), ending at the
/// edge point in b's direction; waypoints about a finger radius apart along the arc.
void RoutePlanner::AddArc(int robot, const Vector3& a, const Vector3& b, double sweep, Route& route) const {
  const Eigen::Vector2d axis = Base(robot).head<2>();
  const auto [ua, ub] = EdgeDirections(robot, a, b);
  const double start = std::atan2(ua.y(), ua.x());
  const double radius = settings_.workspace_radius;
  route.To(Vector3(axis.x() + radius * ua.x(), axis.y() + radius * ua.y(), a.z()));
  const int pieces = std::max(1, static_cast<int>(std::ceil(std::abs(sweep) * radius / settings_.finger_radius)));
  for (int k = 1; k <= pieces; ++k) {
    const double s = static_cast<double>(k) / pieces;
    const double angle = start + s * sweep;
    route.To(Vector3(axis.x() + radius * std::cos(angle), axis.y() + radius * std::sin(angle),
                     a.z() + s * (b.z() - a.z())));
  }
}

/// The route's points at most half a finger radius apart, each marked with whether it must keep off the object
/// (points on segments that leave or arrive at a contact need not).
std::vector<RoutePlanner::PathSample> RoutePlanner::Samples(const Route& route) const {
  const double step = 0.5 * settings_.finger_radius;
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

}  // namespace delta_array
