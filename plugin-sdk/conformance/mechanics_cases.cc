#include "mechanics_cases.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Geometry>

#include "dexplan/sdk/contact.h"
#include "tier_support.h"

namespace dexplan::conformance {

namespace {

constexpr double kGravity = 9.81;

ObjectProperties Cube() {
  ObjectProperties o;
  o.mass = 1.0;
  o.inertia = Matrix6::Identity();
  o.inertia.bottomRightCorner<3, 3>() *= 1.0 / 6.0;  // a unit cube's rotational inertia about its centre
  o.robot_friction = 0.8;
  o.environment_friction = 0.3;
  o.external_wrench_world << 0, 0, -kGravity, 0, 0, 0;
  return o;
}

std::vector<ContactPoint> TableCorners(double half_height = 0.5) {
  std::vector<ContactPoint> c;
  for (const auto& xy : {Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(-0.5, 0.5), Eigen::Vector2d(-0.5, -0.5),
                         Eigen::Vector2d(0.5, -0.5)}) {
    c.emplace_back(Vector3(xy.x(), xy.y(), -half_height), Vector3::UnitZ());
  }
  return c;
}

void AddPatch(std::vector<ContactPoint>& to, const Vector3& p, const Vector3& n) {
  const auto points = PatchContactPoints(ContactPoint(p, n), 0.1);
  to.insert(to.end(), points.begin(), points.end());
}

// A force-closure grasp: patch fingers on the +x and -x faces and under the bottom face.
std::vector<ContactPoint> ThreePatchGrasp() {
  std::vector<ContactPoint> c;
  AddPatch(c, Vector3(0.5, 0, 0), -Vector3::UnitX());
  AddPatch(c, Vector3(-0.5, 0, 0), Vector3::UnitX());
  AddPatch(c, Vector3(0, 0, -0.5), Vector3::UnitZ());
  return c;
}

MechanicsCase Case(std::string name, std::string description, MechanicsCase::Call call, MechanicsCase::Verdict verdict) {
  MechanicsCase c;
  c.name = std::move(name);
  c.description = std::move(description);
  c.call = call;
  c.verdict = verdict;
  c.object = Cube();
  return c;
}

using Call = MechanicsCase::Call;
using Verdict = MechanicsCase::Verdict;

}  // namespace

std::vector<MechanicsCase> CanonicalMechanicsCases() {
  std::vector<MechanicsCase> cases;

  {
    MechanicsCase c = Case("grasp_at_rest", "a cube held in the air at rest by 3 patch fingers in force closure",
                           Call::kStep, Verdict::kFeasible);
    c.query.robot_contacts = ThreePatchGrasp();
    cases.push_back(c);
    c.name = "grasp_relocation";
    c.description = "the relocation check of that force-closure grasp";
    c.call = Call::kRelocation;
    cases.push_back(c);
    c.name = "grasp_tilted_at_rest";
    c.description = "the force-closure grasp at rest with the cube turned (gravity is not along an object axis)";
    c.call = Call::kStep;
    c.query.object_pose = Pose(Vector3(0.2, -0.1, 1.0), Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Vector3(1, 2, 3).normalized())));
    cases.push_back(c);
  }
  {
    MechanicsCase c = Case("no_contacts_at_rest", "a free cube under gravity, at rest, with no contacts at all",
                           Call::kStep, Verdict::kInfeasibleIfChecksForces);
    cases.push_back(c);
    c.name = "no_contacts_relocation";
    c.description = "the relocation check of a cube under gravity with no contacts at all";
    c.call = Call::kRelocation;
    cases.push_back(c);
  }
  {
    MechanicsCase c = Case("finger_under_corner_at_rest", "a cube at rest on one point finger under a bottom corner",
                           Call::kStep, Verdict::kInfeasibleIfChecksForces);
    c.query.robot_contacts = {ContactPoint(Vector3(-0.5, -0.5, -0.5), Vector3::UnitZ())};
    cases.push_back(c);
  }
  {
    MechanicsCase c = Case("two_fingers_on_top_at_rest", "a cube at rest under 2 point fingers pressing on its top face",
                           Call::kStep, Verdict::kInfeasibleIfChecksForces);
    c.query.robot_contacts = {ContactPoint(Vector3(0.25, 0, 0.5), -Vector3::UnitZ()),
                              ContactPoint(Vector3(-0.25, 0, 0.5), -Vector3::UnitZ())};
    cases.push_back(c);
  }
  {
    MechanicsCase c = Case("box_on_table_at_rest", "a cube resting on a table (4 sticking corners)", Call::kStep,
                           Verdict::kAny);
    c.query.environment_contacts = TableCorners();
    c.query.environment_mode = ContactMode::AllSticking(4);
    cases.push_back(c);
    c.name = "box_on_table_relocation";
    c.description = "the relocation check of a cube resting on a table";
    c.call = Call::kRelocation;
    c.query.environment_mode = ContactMode::AllContacting(4);
    cases.push_back(c);
  }
  {
    MechanicsCase c = Case("pivot_with_finger",
                           "a cube pivoting about its bottom +x edge (2 corners sticking, 2 separating) pushed by a "
                           "finger on the top of its -x face",
                           Call::kStep, Verdict::kAny);
    c.query.environment_contacts = TableCorners();
    using S = ContactState;
    c.query.environment_mode = ContactMode({S::kContacting, S::kSeparating, S::kSeparating, S::kContacting},
                                           std::vector<SlidingDirection>(4));
    const Vector3 w(0, 1, 0), q(0.5, 0, -0.5);
    c.query.object_twist << -w.cross(q), w;
    c.query.robot_contacts = {ContactPoint(Vector3(-0.5, 0, 0.5), Vector3::UnitX())};
    cases.push_back(c);
  }
  {
    MechanicsCase c = Case("card_sliding_under_finger",
                           "a card slid along +x on a table by a finger on top (4 corners sliding (+1, 0))", Call::kStep,
                           Verdict::kAny);
    c.query.environment_contacts = TableCorners(0.01);
    c.query.environment_mode = ContactMode(std::vector<ContactState>(4), std::vector<SlidingDirection>(4, {1, 0}));
    c.query.object_twist << 1, 0, 0, 0, 0, 0;
    c.query.robot_contacts = {ContactPoint(Vector3(0, 0, 0.01), -Vector3::UnitZ())};
    cases.push_back(c);
  }
  {
    MechanicsCase c = Case("push_cs_only", "a cube pushed along +x on a table by a patch finger, in a CS-only mode",
                           Call::kStep, Verdict::kAny);
    c.query.environment_contacts = TableCorners();
    c.query.environment_mode = ContactMode::AllContacting(4);
    c.query.object_twist << 0.5, 0, 0, 0, 0, 0;
    AddPatch(c.query.robot_contacts, Vector3(-0.5, 0, 0), Vector3::UnitX());
    cases.push_back(c);
  }
  {
    MechanicsCase c = Case("slope_with_finger",
                           "a cube on a 40 degree slope (steeper than its friction angle) held by a finger pushing "
                           "up-slope",
                           Call::kStep, Verdict::kAny);
    c.query.object_pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(40.0 * M_PI / 180.0, Vector3::UnitY()));
    c.query.environment_contacts = TableCorners();
    c.query.environment_mode = ContactMode::AllSticking(4);
    c.query.robot_contacts = {ContactPoint(Vector3(0.5, 0, 0), -Vector3::UnitX())};
    cases.push_back(c);
  }
  {
    MechanicsCase c = Case("free_fall_motion", "a free cube asked to move down and sideways, with no contacts",
                           Call::kStep, Verdict::kAny);
    c.query.object_twist << 0.3, 0, -1, 0, 0, 0;
    cases.push_back(c);
  }
  return cases;
}

std::vector<MechanicsCase> UnusualMechanicsCases() {
  std::vector<MechanicsCase> cases;
  {
    MechanicsCase c = Case("no_friction", "the force-closure grasp and a table without any friction", Call::kStep,
                           Verdict::kAny);
    c.object.robot_friction = 0.0;
    c.object.environment_friction = 0.0;
    c.query.robot_contacts = ThreePatchGrasp();
    c.query.environment_contacts = TableCorners();
    c.query.environment_mode = ContactMode::AllSticking(4);
    cases.push_back(c);
  }
  {
    MechanicsCase c = Case("no_external_wrench", "a cube on a table with no gravity, sliding", Call::kStep, Verdict::kAny);
    c.object.external_wrench_world.setZero();
    c.query.environment_contacts = TableCorners();
    c.query.environment_mode = ContactMode::AllContacting(4);
    c.query.object_twist << 1, 0, 0, 0, 0, 0.5;
    cases.push_back(c);
  }
  {
    MechanicsCase c = Case("repeated_contacts", "the same finger contact given 5 times, on a table", Call::kStep,
                           Verdict::kAny);
    c.query.environment_contacts = TableCorners();
    c.query.environment_mode = ContactMode::AllSticking(4);
    c.query.robot_contacts.assign(5, ContactPoint(Vector3(0, 0, 0.5), -Vector3::UnitZ()));
    cases.push_back(c);
  }
  {
    // 40 patch fingers spread over the sphere of directions (a Fibonacci lattice on the cube's faces), 160
    // generators at 4 edges each: more than the SDK solvers' fixed-size paths.
    MechanicsCase c = Case("many_contacts", "a cube held by 40 point fingers all over it", Call::kStep, Verdict::kAny);
    for (int k = 0; k < 40; ++k) {
      const double z = 1.0 - (2.0 * k + 1.0) / 40.0;
      const double phi = k * M_PI * (3.0 - std::sqrt(5.0));
      const Vector3 d(std::sqrt(1 - z * z) * std::cos(phi), std::sqrt(1 - z * z) * std::sin(phi), z);
      Eigen::Index axis;
      d.cwiseAbs().maxCoeff(&axis);
      Vector3 n = Vector3::Zero();
      n[axis] = d[axis] > 0 ? -1.0 : 1.0;
      c.query.robot_contacts.emplace_back(0.5 * d / d.cwiseAbs().maxCoeff(), n);
    }
    cases.push_back(c);
    c.name = "many_contacts_moving";
    c.description = "the same 40 fingers while the cube turns about z";
    c.query.object_twist << 0, 0, 0, 0, 0, 1;
    cases.push_back(c);
  }
  {
    MechanicsCase c = Case("huge_magnitudes", "a heavy cube (weight 1e6) on a table pushed fast (twist 1e4)",
                           Call::kStep, Verdict::kAny);
    c.object.mass = 1e5;
    c.object.inertia *= 1e5;
    c.object.external_wrench_world *= 1e5;
    c.query.environment_contacts = TableCorners();
    c.query.environment_mode = ContactMode::AllContacting(4);
    c.query.object_twist << 1e4, 0, 0, 0, 0, 0;
    c.query.robot_contacts = {ContactPoint(Vector3(-0.5, 0, 0), Vector3::UnitX())};
    cases.push_back(c);
    c.name = "tiny_magnitudes";
    c.description = "a light cube (weight 1e-8) on a table pushed slowly (twist 1e-7)";
    c.object = Cube();
    c.object.mass = 1e-9;
    c.object.inertia *= 1e-9;
    c.object.external_wrench_world *= 1e-9;
    c.query.object_twist << 1e-7, 0, 0, 0, 0, 0;
    cases.push_back(c);
  }
  {
    MechanicsCase c = Case("signs_on_separating_contacts",
                           "a full mode giving sliding signs to separating contacts, the cube lifted by a finger",
                           Call::kStep, Verdict::kAny);
    c.query.environment_contacts = TableCorners();
    c.query.environment_mode = ContactMode(std::vector<ContactState>(4, ContactState::kSeparating),
                                           std::vector<SlidingDirection>(4, {-1, 1}));
    c.query.object_twist << 0, 0, 1, 0, 0, 0;
    c.query.robot_contacts = ThreePatchGrasp();
    cases.push_back(c);
  }
  return cases;
}

std::vector<std::string> CheckMechanicsResult(const MechanicsCase& c, const MechanicsResult& r, bool checks_forces,
                                              bool check_verdict) {
  std::vector<std::string> problems;
  const std::string where = "case '" + c.name + "' (" + c.description + "), " + c.CallName() + ": ";
  auto problem = [&](const std::string& what) { problems.push_back(where + what); };

  if (check_verdict) {
    if (c.verdict == MechanicsCase::Verdict::kFeasible && !r.feasible) {
      problem("every mechanics model must find it feasible, but it was found infeasible");
    }
    if (c.verdict == MechanicsCase::Verdict::kInfeasibleIfChecksForces && checks_forces && r.feasible) {
      problem("a model that checks forces (Capabilities::checks_forces) must find it infeasible, but it was found "
              "feasible");
    }
  }
  if (!r.resulting_twist.allFinite()) problem("the resulting twist is not finite");

  const std::size_t ne = c.query.environment_contacts.size(), nr = c.query.robot_contacts.size();
  if (!r.feasible) {
    if (!r.environment_forces.empty() || !r.robot_forces.empty()) {
      problem("an infeasible result reports forces (they must be empty)");
    }
    return problems;
  }
  const bool have_forces = !r.environment_forces.empty() || !r.robot_forces.empty();
  if (checks_forces || have_forces) {
    if (r.environment_forces.size() != ne) {
      problem("reports " + std::to_string(r.environment_forces.size()) + " environment forces for " +
              std::to_string(ne) + " environment contacts" +
              (checks_forces ? " (a feasible result of a model that checks forces has one per contact)" : ""));
    }
    if (r.robot_forces.size() != nr) {
      problem("reports " + std::to_string(r.robot_forces.size()) + " robot forces for " + std::to_string(nr) +
              " robot contacts" +
              (checks_forces ? " (a feasible result of a model that checks forces has one per contact)" : ""));
    }
  }
  if (r.environment_forces.size() != ne || r.robot_forces.size() != nr) return problems;
  if (ne + nr == 0 && !checks_forces) return problems;

  const Wrench external = WorldWrenchInObjectFrame(c.object.external_wrench_world, c.query.object_pose);
  double largest = external.norm();
  for (const auto& f : r.environment_forces) largest = std::max(largest, f.norm());
  for (const auto& f : r.robot_forces) largest = std::max(largest, f.norm());
  const double tol = 1e-6 * std::max(largest, 1e-300);
  Wrench total = external;
  auto check = [&](const char* kind, std::size_t i, const ContactPoint& p, const Vector3& f, double mu) {
    const std::string name = std::string(kind) + " force " + std::to_string(i) + " " + Fmt(f, 6);
    if (!f.allFinite()) {
      problem(name + " is not finite");
      return;
    }
    const double normal = f.dot(p.normal);
    const double tangential = (f - normal * p.normal).norm();
    if (normal < -tol) problem(name + " pulls on the object (normal component " + std::to_string(normal) + " < 0)");
    if (tangential > mu * std::max(normal, 0.0) + tol) {
      problem(name + " is outside its friction cone (tangential " + std::to_string(tangential) + " > mu " +
              std::to_string(mu) + " x normal " + std::to_string(normal) + ")");
    }
    total.head<3>() += f;
    total.tail<3>() += p.position.cross(f);
  };
  for (std::size_t i = 0; i < ne; ++i) {
    const Vector3& f = r.environment_forces[i];
    if (c.call == MechanicsCase::Call::kStep && !c.query.environment_mode.IsContacting(i) && f.norm() > tol) {
      problem("environment force " + std::to_string(i) + " " + Fmt(f, 6) +
              " acts on a separating contact (must be zero)");
    }
    check("environment", i, c.query.environment_contacts[i], f, c.object.environment_friction);
  }
  for (std::size_t i = 0; i < nr; ++i) check("robot", i, c.query.robot_contacts[i], r.robot_forces[i], c.object.robot_friction);
  if (checks_forces && c.AtRest() && total.norm() > 1e-5 * std::max(external.norm(), 1e-300)) {
    std::ostringstream s;
    s << "at rest, the forces do not balance the external wrench: the net wrench is " << total.transpose()
      << " for an external wrench " << external.transpose() << " (object frame)";
    problem(s.str());
  }
  return problems;
}

std::string CompareMechanicsResults(const MechanicsResult& a, const MechanicsResult& b) {
  std::ostringstream s;
  if (a.feasible != b.feasible) s << "the verdict changed (" << a.feasible << " then " << b.feasible << "); ";
  if (a.environment_forces != b.environment_forces) s << "the environment forces changed; ";
  if (a.robot_forces != b.robot_forces) s << "the robot forces changed; ";
  if (a.resulting_twist != b.resulting_twist) {
    s << "the resulting twist changed (" << a.resulting_twist.transpose() << " then " << b.resulting_twist.transpose()
      << "); ";
  }
  return s.str();
}

std::string MechanicsResultText(const MechanicsResult& result) {
  return std::string(result.feasible ? "feasible" : "infeasible") + ", environment forces " +
         Exact(result.environment_forces) + ", robot forces " + Exact(result.robot_forces) + ", twist " +
         Fmt(Eigen::VectorXd(result.resulting_twist));
}

}  // namespace dexplan::conformance
