#pragma once
// Scenes with known answers for the mechanics plugins' tests and benchmark, and the loader of the built plugins.
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include <dexplan/sdk/contact.h>
#include <dexplan/sdk/mechanics.h>
#include <dexplan/sdk/plugin_library.h>

namespace scenes {

using dexplan::ContactMode;
using dexplan::ContactPoint;
using dexplan::ContactState;
using dexplan::MechanicsQuery;
using dexplan::ObjectProperties;
using dexplan::SlidingDirection;
using dexplan::Twist;
using dexplan::Vector3;
using dexplan::Wrench;

constexpr double kGravity = 9.81;

// The built plugin libraries (compile definitions from CMake).
inline const char* LibraryOf(const std::string& id) {
  if (id == "quasistatic") return DEXPLAN_MECHANICS_QUASISTATIC;
  if (id == "quasidynamic") return DEXPLAN_MECHANICS_QUASIDYNAMIC;
  if (id == "force_closure") return DEXPLAN_MECHANICS_FORCE_CLOSURE;
  return DEXPLAN_MECHANICS_NONE;
}

// Loads a built plugin through the real loader and configures it.
inline dexplan::PluginPtr<dexplan::Mechanics> Load(const std::string& id, const dexplan::Config& config = dexplan::Config()) {
  auto plugin = dexplan::PluginLibrary::Load(LibraryOf(id))->CreateAs<dexplan::Mechanics>(id);
  plugin->Configure(config);
  return plugin;
}

// A step query with its object.
struct Scene {
  MechanicsQuery query;
  ObjectProperties object;
};

// A unit-mass object under gravity (world -z), with the given friction coefficients.
inline ObjectProperties Object(double robot_friction, double environment_friction, double mass = 1.0) {
  ObjectProperties o;
  o.mass = mass;
  o.inertia = dexplan::Matrix6::Identity() * mass;
  o.robot_friction = robot_friction;
  o.environment_friction = environment_friction;
  o.external_wrench_world << 0, 0, -mass * kGravity, 0, 0, 0;
  return o;
}

// The 4 bottom corners of a box with half extents (a, b, c) resting on a table: normals +z into the object.
inline std::vector<ContactPoint> BottomCorners(double a, double b, double c) {
  return {ContactPoint(Vector3(a, b, -c), Vector3::UnitZ()), ContactPoint(Vector3(-a, b, -c), Vector3::UnitZ()),
          ContactPoint(Vector3(-a, -b, -c), Vector3::UnitZ()), ContactPoint(Vector3(a, -b, -c), Vector3::UnitZ())};
}

inline std::vector<ContactPoint> Patch(const Vector3& p, const Vector3& n, double radius = 0.1) {
  return dexplan::PatchContactPoints(ContactPoint(p, n), radius);
}

inline void Append(std::vector<ContactPoint>& to, const std::vector<ContactPoint>& more) {
  to.insert(to.end(), more.begin(), more.end());
}

// A cube of side 1 held in the air by 3 patch fingers: on the +x and -x faces and under the bottom.
inline std::vector<ContactPoint> ThreePatchGrasp() {
  std::vector<ContactPoint> c;
  Append(c, Patch(Vector3(0.5, 0, 0), -Vector3::UnitX()));
  Append(c, Patch(Vector3(-0.5, 0, 0), Vector3::UnitX()));
  Append(c, Patch(Vector3(0, 0, -0.5), Vector3::UnitZ()));
  return c;
}

inline Scene CubeInThreePatchGrasp() {
  Scene s;
  s.object = Object(0.8, 0.3);
  s.query.robot_contacts = ThreePatchGrasp();
  return s;
}

// A box of side 1 resting on a table, nothing else.
inline Scene BoxOnTable() {
  Scene s;
  s.object = Object(0.8, 0.3);
  s.query.environment_contacts = BottomCorners(0.5, 0.5, 0.5);
  s.query.environment_mode = ContactMode::AllSticking(4);
  return s;
}

// The box on a slope of `degrees`, expressed as the object tilted about y: contacts and normals stay in the object
// frame, gravity turns. The object's +x face is the down-slope one.
inline Scene BoxOnSlope(double degrees, bool with_finger) {
  Scene s = BoxOnTable();
  s.query.object_pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(degrees * M_PI / 180.0, Vector3::UnitY()));
  if (with_finger) s.query.robot_contacts = {ContactPoint(Vector3(0.5, 0, 0), -Vector3::UnitX())};  // pushes up-slope
  return s;
}

// A box 1 x 1 x 2 (half extents 0.5, 0.5, 1) pivoting about its bottom +x edge, lifting its -x side: the +x corners
// stick, the -x corners separate, the twist rotates about the edge (the line x = 0.5, z = -1 along y). The finger
// pushes on the -x face at its top edge towards +x.
inline Scene PivotAboutEdge(bool with_finger) {
  Scene s;
  s.object = Object(0.8, 0.5);
  s.query.environment_contacts = BottomCorners(0.5, 0.5, 1.0);
  using S = ContactState;
  s.query.environment_mode = ContactMode({S::kContacting, S::kSeparating, S::kSeparating, S::kContacting},
                                         std::vector<SlidingDirection>(4));
  const Vector3 w(0, 1, 0), q(0.5, 0, -1.0);
  s.query.object_twist << -w.cross(q), w;
  if (with_finger) s.query.robot_contacts = {ContactPoint(Vector3(-0.5, 0, 1.0), Vector3::UnitX())};
  return s;
}

// A card (1 x 1 x 0.02) pinned to the table by one finger on top and slid along +x: the 4 corners slide (+1, 0);
// the twist is v = (1, 0, 0, 0, 0, 0). `cs_only` gives the same step as a CS-only mode (sliding from the twist).
inline Scene CardSlidUnderFinger(double robot_friction, double environment_friction, bool cs_only = false) {
  Scene s;
  s.object = Object(robot_friction, environment_friction);
  s.query.environment_contacts = BottomCorners(0.5, 0.5, 0.01);
  s.query.environment_mode = cs_only ? ContactMode::AllContacting(4)
                                     : ContactMode(std::vector<ContactState>(4), std::vector<SlidingDirection>(4, {1, 0}));
  s.query.object_twist << 1, 0, 0, 0, 0, 0;
  s.query.robot_contacts = {ContactPoint(Vector3(0, 0, 0.01), -Vector3::UnitZ())};
  return s;
}

// A cube of side 1 on a table pushed along +x by a point finger at the centre of its -x face; the corners slide
// (+1, 0) and the twist is v = (1, 0, 0, 0, 0, 0).
inline Scene CubePushedAcrossTable(bool with_finger = true) {
  Scene s = BoxOnTable();
  s.query.environment_mode = ContactMode(std::vector<ContactState>(4), std::vector<SlidingDirection>(4, {1, 0}));
  s.query.object_twist << 1, 0, 0, 0, 0, 0;
  if (with_finger) s.query.robot_contacts = {ContactPoint(Vector3(-0.5, 0, 0), Vector3::UnitX())};
  return s;
}

// A free cube (no contacts) under gravity with a desired twist `degrees` away from straight down, in the x-z plane.
inline Scene FreeCubeMoving(double degrees) {
  Scene s;
  s.object = Object(0.8, 0.3);
  const double a = degrees * M_PI / 180.0;
  s.query.object_twist << std::sin(a), 0, -std::cos(a), 0, 0, 0;
  return s;
}

// The benchmark scene: the box on the table with 3 patch fingers (on the +x, -x and top faces): 4 environment
// contacts and 9 robot point contacts.
inline Scene BoxOnTableWithThreePatchFingers() {
  Scene s = BoxOnTable();
  Append(s.query.robot_contacts, Patch(Vector3(0.5, 0, 0), -Vector3::UnitX()));
  Append(s.query.robot_contacts, Patch(Vector3(-0.5, 0, 0), Vector3::UnitX()));
  Append(s.query.robot_contacts, Patch(Vector3(0, 0, 0.5), -Vector3::UnitZ()));
  return s;
}

// The object-frame external wrench of a scene.
inline Wrench External(const Scene& s) {
  return dexplan::WorldWrenchInObjectFrame(s.object.external_wrench_world, s.query.object_pose);
}

}  // namespace scenes
