#pragma once
// The relocation routes of one delta robot's fingertip (delta_array.cc), world frame, task units.
//
// From an old contact to a new one, a fingertip leaves its contact along the outward normal by
// `relocation_distance` (less where the workspace ends first), goes out to the workspace's edge, along the edge
// circle to the angle of the new contact's lifted point (the short way, or the long way) and back in, and comes to
// the new contact along its normal; or it goes up to the workspace top, across, and down. A fingertip that loses its
// contact goes from the lifted point to the rest point, the top centre of its workspace; one that gains a contact
// comes from the rest point to the lifted point (straight, or across the top).
//
// A route is checked at points half a finger radius apart: each inside the workspace with inverse kinematics and
// min_spacing away from the other robots' fingertips (the robot's own tests, RouteChecks), clear of the
// environment, and clear of the object (the fingertip ball; within two finger radii of a contact, where the ball
// still overlaps the object as it peels off or settles, the fingertip's point only).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include <dexplan/sdk/robot.h>

namespace delta_array {

using dexplan::Vector3;

/// A number ("%.4g") and a point, for messages.
std::string Text(double value);
std::string Text(const Vector3& p);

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

/// The robots' workspaces and fingertips as routes see them, fixed when the robot is configured.
struct RouteSettings {
  std::vector<Vector3> bases;  ///< each robot's base, world frame: the centre of the bottom of its workspace
  double workspace_radius = 2.4;
  double workspace_height = 6.0;
  double finger_radius = 0.75;
  double relocation_distance = 1.5;  ///< how far a fingertip backs off a contact along its normal
  double min_spacing = 2.25;         ///< the spacing RouteChecks::Spaced tests (for messages)
};

/// The robot's own tests of a fingertip position, which every point of a route must pass.
class RouteChecks {
 public:
  virtual ~RouteChecks() = default;
  /// Inside the robot's workspace cylinder.
  virtual bool InWorkspace(int robot, const Vector3& p) const = 0;
  /// The robot has carriage heights that put its fingertip at p.
  virtual bool HasInverseKinematics(int robot, const Vector3& p) const = 0;
  /// Far enough from another robot's fingertip.
  virtual bool Spaced(const Vector3& a, const Vector3& b) const = 0;
};

class RoutePlanner {
 public:
  RoutePlanner() = default;
  explicit RoutePlanner(RouteSettings settings) : settings_(std::move(settings)) {}

  /// The candidate paths of one robot's fingertip from its old contact `from` to its new one `to` (nothing: the
  /// rest point).
  std::vector<Route> Routes(int robot, const std::optional<Tip>& from, const std::optional<Tip>& to) const;

  /// Why the robot's fingertip cannot follow the route, or "" when it can, with the other robots' fingertips at
  /// `fingertips` (world frame; nothing for those without a contact). The cheap tests run on the whole route before
  /// any collision query. Sets `expired` when the deadline passed first.
  std::string RouteProblem(const RouteChecks& checks, int robot, const Route& route,
                           const std::vector<std::optional<Vector3>>& fingertips, const dexplan::Pose& object_pose,
                           const dexplan::WorldView& world, const dexplan::Deadline& deadline, bool& expired) const;

 private:
  /// A point of a route, and whether it must keep off the object.
  struct PathSample {
    Vector3 point;
    bool check_object;
  };

  const Vector3& Base(int robot) const { return settings_.bases[static_cast<std::size_t>(robot)]; }
  double WorkspaceTop(int robot) const { return Base(robot).z() + settings_.workspace_height; }
  Vector3 RestPoint(int robot) const { return Base(robot) + Vector3(0.0, 0.0, settings_.workspace_height); }

  double RoomAlong(int robot, const Vector3& p, const Vector3& u) const;
  Vector3 Lifted(int robot, const Tip& tip) const;
  Vector3 AtTop(int robot, const Vector3& p) const { return Vector3(p.x(), p.y(), WorkspaceTop(robot)); }
  std::pair<Eigen::Vector2d, Eigen::Vector2d> EdgeDirections(int robot, const Vector3& a, const Vector3& b) const;
  std::vector<double> ArcSweeps(int robot, const Vector3& a, const Vector3& b) const;
  void AddArc(int robot, const Vector3& a, const Vector3& b, double sweep, Route& route) const;
  std::vector<PathSample> Samples(const Route& route) const;

  RouteSettings settings_;
};

}  // namespace delta_array
