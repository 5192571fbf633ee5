// The optimizer tier of dexplan-plugin-check: an optimizer run on the checker's small problems (a unit box on a
// table, pushed by one point finger, with and without a relocation; the box held in the air by two fingers and
// lifted) with a world, a robot and quasi-static mechanics of the checker's own.
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "conformance.h"
#include "threads_probes.h"
#include "tier_support.h"
#include "dexplan/sdk/contact.h"
#include "dexplan/sdk/math.h"
#include "dexplan/sdk/mechanics.h"
#include "dexplan/sdk/optimizer.h"
#include "dexplan/sdk/robot.h"
#include "dexplan/sdk/solvers.h"

namespace dexplan::conformance {

namespace {

constexpr double kHalf = 0.5;        // the box's half size
constexpr double kThreshold = 0.02;  // the environment contact threshold
constexpr double kPenetration = 0.05;
constexpr double kProblemSeconds = 10.0;  // the deadline of the small problems, which they are not meant to reach

/// The table z <= 0 and a unit box: contacts are the box's corners within the threshold of the table.
class TableWorld final : public WorldView {
 public:
  TableWorld() {
    for (int axis = 0; axis < 3; ++axis) {
      for (double side : {-1.0, 1.0}) {
        Vector3 p = Vector3::Zero();
        p[axis] = side * kHalf;
        surface_.emplace_back(p, -p.normalized());
      }
    }
  }
  bool ShapeCollidesWithEnvironment(const Shape& shape, const Pose& pose) const override {
    return pose.position.z() - shape.size.maxCoeff() < 0.0;
  }
  bool ShapeCollidesWithObject(const Shape&, const Pose&, const Pose&) const override { return false; }
  double DistanceToEnvironment(const Shape& shape, const Pose& pose) const override {
    return std::max(0.0, pose.position.z() - (shape.kind == Shape::Kind::kSphere ? shape.size.x() : 0.0));
  }
  std::vector<ContactPoint> EnvironmentContacts(const Pose& pose) const override {
    std::vector<ContactPoint> out;
    for (const Vector3& corner : Corners()) {
      const double z = pose.TransformPoint(corner).z();
      if (z < kThreshold) out.emplace_back(corner, pose.orientation.conjugate() * Vector3::UnitZ(), z);
    }
    return out;
  }
  const std::vector<ContactPoint>& ObjectSurfacePoints() const override { return surface_; }
  Vector3 ObjectCenter() const override { return Vector3::Zero(); }

  static std::vector<Vector3> Corners() {
    std::vector<Vector3> c;
    for (double x : {-kHalf, kHalf}) {
      for (double y : {-kHalf, kHalf}) {
        for (double z : {-kHalf, kHalf}) c.emplace_back(x, y, z);
      }
    }
    return c;
  }

 private:
  std::vector<ContactPoint> surface_;
};

/// Free point fingers without joints: every contact reachable, nothing collides.
class PointFingers final : public Robot {
 public:
  explicit PointFingers(int fingers) : fingers_(fingers) { Configure(Config()); }

 protected:
  int DoNumFingers() const override { return fingers_; }
  int DoNumJoints() const override { return 0; }
  ContactModel DoFingerContactModel(int) const override { return ContactModel::kPoint; }
  std::vector<ContactPoint> DoPointContacts(const RobotContacts& contacts, const Pose&) const override {
    std::vector<ContactPoint> out;
    for (const auto& c : contacts.fingers) {
      if (c) out.push_back(*c);
    }
    return out;
  }
  std::optional<VectorX> DoInverseKinematics(const RobotContacts&, const Pose&) const override { return VectorX(); }
  std::vector<Vector3> DoForwardKinematics(const VectorX&) const override { return {}; }
  bool DoInCollision(const RobotContacts&, const Pose&, const WorldView&) const override { return false; }

 private:
  int fingers_;
};

/// Quasi-static balance with every contacting contact as a 4-edge friction cone (a permissive model, so that the
/// problems' own steps are feasible however their contacts slide).
class TableMechanics final : public Mechanics {
 public:
  TableMechanics() { Configure(Config()); }

 protected:
  MechanicsResult DoCheckStep(const MechanicsQuery& query, const ObjectProperties& object) const override {
    std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> blocks;
    Eigen::Index columns = 0;
    for (std::size_t k = 0; k < query.environment_contacts.size(); ++k) {
      if (!query.environment_mode.IsContacting(k)) continue;
      blocks.push_back(ContactWrenchGenerators(query.environment_contacts[k], object.environment_friction));
      columns += blocks.back().cols();
    }
    for (const ContactPoint& c : query.robot_contacts) {
      blocks.push_back(ContactWrenchGenerators(c, object.robot_friction));
      columns += blocks.back().cols();
    }
    Eigen::MatrixXd w(6, columns);
    Eigen::Index at = 0;
    for (const auto& b : blocks) {
      w.middleCols(at, b.cols()) = b;
      at += b.cols();
    }
    const Wrench target = -WorldWrenchInObjectFrame(object.external_wrench_world, query.object_pose);
    MechanicsResult r;
    r.resulting_twist = query.object_twist;
    r.feasible = columns > 0 ? SolveNnls(w, target).residual <= 1e-6 * target.norm() : target.norm() == 0.0;
    return r;
  }
};

struct SmallProblem {
  std::string name;
  std::vector<PlanStep> steps;
  int fingers = 1;
};

ContactPoint Finger(const Vector3& p, const Vector3& inward) { return ContactPoint(p, inward.normalized()); }

/// A push along x of `n` steps of 0.02 with a little jitter across, optionally with a relocation half-way.
SmallProblem Push(int n, bool relocate) {
  SmallProblem problem;
  problem.name = relocate ? "a push with a relocation" : "a push";
  const TableWorld world;
  double x = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double y = (i == 0 || i == n) ? 0.0 : 0.004 * ((i % 2) ? 1.0 : -1.0);
    PlanStep step;
    step.object_pose = Pose(Vector3(x, y, kHalf), Eigen::Quaterniond::Identity());
    step.environment_contacts = world.EnvironmentContacts(step.object_pose);
    step.environment_mode = ContactMode::AllContacting(step.environment_contacts.size());
    step.robot_contacts = RobotContacts(1);
    const bool second = relocate && i > n / 2;
    step.robot_contacts.fingers[0] = Finger(Vector3(-kHalf, second ? 0.2 : 0.0, 0.0), Vector3::UnitX());
    if (relocate && i == n / 2 + 1) {
      // The relocation step: the object rests where the step before left it while the finger moves.
      PlanStep rest = step;
      rest.object_pose = problem.steps.back().object_pose;
      rest.environment_contacts = world.EnvironmentContacts(rest.object_pose);
      rest.environment_mode = ContactMode::AllSticking(rest.environment_contacts.size());
      rest.relocation = true;
      problem.steps.push_back(rest);
      PlanStep after = rest;
      after.relocation = false;
      after.environment_mode = ContactMode::AllContacting(after.environment_contacts.size());
      problem.steps.push_back(after);
    }
    problem.steps.push_back(step);
    x += 0.02;
  }
  return problem;
}

/// The box held in the air between two fingers and lifted by `n` steps of 0.02.
SmallProblem Lift(int n) {
  SmallProblem problem;
  problem.name = "a two-finger lift";
  problem.fingers = 2;
  for (int i = 0; i <= n; ++i) {
    PlanStep step;
    step.object_pose = Pose(Vector3(0, 0, 1.0 + 0.02 * i), Eigen::Quaterniond::Identity());
    step.robot_contacts = RobotContacts(2);
    step.robot_contacts.fingers[0] = Finger(Vector3(-kHalf, 0, 0), Vector3::UnitX());
    step.robot_contacts.fingers[1] = Finger(Vector3(kHalf, 0, 0), -Vector3::UnitX());
    problem.steps.push_back(step);
  }
  return problem;
}

std::vector<SmallProblem> SmallProblems() { return {Push(12, false), Push(12, true), Lift(8)}; }

/// Runs `optimizer` on a small problem with its own robot and mechanics, and its own world unless it is given one
/// (that other runs may query at once).
struct Run {
  TableWorld world;
  PointFingers robot;
  TableMechanics mechanics;
  OptimizationProblem problem;

  explicit Run(const SmallProblem& p, const WorldView* shared_world = nullptr) : robot(p.fingers) {
    problem.steps = p.steps;
    problem.object.mass = 1.0;
    problem.object.robot_friction = 0.8;
    problem.object.environment_friction = 0.3;
    problem.robot = &robot;
    problem.mechanics = &mechanics;
    problem.world = shared_world != nullptr ? shared_world : &world;
    problem.max_step = 0.1;
    problem.penetration_limit = kPenetration;
    problem.contact_gap_limit = 0.03;
  }
};

/// What is wrong with a successful result for `input`, as the framework's verifier would see it (empty: nothing).
std::vector<std::string> ResultProblems(const OptimizationProblem& input, const OptimizationResult& r) {
  std::vector<std::string> problems;
  auto at = [](std::size_t i, const std::string& what) { return "step " + std::to_string(i) + ": " + what; };
  if (r.steps.size() != input.steps.size()) {
    problems.push_back("returned " + std::to_string(r.steps.size()) + " steps for " +
                       std::to_string(input.steps.size()) + " (dexplan keeps the search's plan then)");
    return problems;
  }
  const std::size_t n = r.steps.size();
  for (std::size_t i = 0; i < n; ++i) {
    const PlanStep& in = input.steps[i];
    const PlanStep& out = r.steps[i];
    if (!out.object_pose.IsValid()) {
      problems.push_back(at(i, "the object pose is not valid"));
      continue;
    }
    const bool fixed = i == 0 || i + 1 == n || in.relocation || (i + 1 < n && input.steps[i + 1].relocation);
    if (fixed && PoseDistance(in.object_pose, out.object_pose, 1, 1) > 1e-9) {
      problems.push_back(at(i, in.relocation ? "a relocation step's pose moved (the object rests while fingers move)"
                                             : "the start or the goal pose moved"));
    }
    for (const ContactPoint& c : input.world->EnvironmentContacts(out.object_pose)) {
      if (c.signed_distance < -input.penetration_limit) {
        problems.push_back(at(i, "the object penetrates the environment by " + Fmt(-c.signed_distance) +
                                     ", more than the penetration limit " + Fmt(input.penetration_limit)));
        break;
      }
    }
    for (const ContactPoint& c : in.environment_contacts) {
      const double gap = input.world->DistanceToEnvironment(
          Shape::Sphere(1e-6), Pose(out.object_pose.TransformPoint(c.position), Eigen::Quaterniond::Identity()));
      if (gap > input.contact_gap_limit) {
        problems.push_back(at(i, "an environment contact of the plan is " + Fmt(gap) + " off the environment"));
        break;
      }
    }
    if (i + 1 < n && PoseDistance(out.object_pose, r.steps[i + 1].object_pose, 1, 1) > input.max_step) {
      problems.push_back(at(i, "the object jumps further than max_step to the next step"));
    }
    auto finite = [](const std::vector<Vector3>& forces) {
      for (const Vector3& f : forces) {
        if (!f.allFinite()) return false;
      }
      return true;
    };
    if (!finite(out.environment_forces) || !finite(out.robot_forces)) problems.push_back(at(i, "a force is not finite"));
  }
  return problems;
}

bool SameSteps(const std::vector<PlanStep>& a, const std::vector<PlanStep>& b, std::string& what) {
  if (a.size() != b.size()) {
    what = std::to_string(a.size()) + " steps, then " + std::to_string(b.size());
    return false;
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].object_pose.ToVector() != b[i].object_pose.ToVector()) {
      what = "step " + std::to_string(i) + "'s pose " + PoseText(a[i].object_pose) + ", then " + PoseText(b[i].object_pose);
      return false;
    }
    if (a[i].robot_forces != b[i].robot_forces || a[i].environment_forces != b[i].environment_forces) {
      what = "step " + std::to_string(i) + "'s forces";
      return false;
    }
    if (a[i].relocation != b[i].relocation || a[i].environment_contacts.size() != b[i].environment_contacts.size() ||
        a[i].robot_contacts.NumActive() != b[i].robot_contacts.NumActive()) {
      what = "step " + std::to_string(i) + "'s contacts";
      return false;
    }
  }
  return true;
}

}  // namespace

void RegisterOptimizerTier(const std::shared_ptr<const PluginLibrary>& library, const PluginInfo& plugin) {
  if (plugin.kind != "optimizer") return;
  const std::string suite = "Optimizer/" + plugin.id;
  const std::string id = plugin.id;
  const auto problems = std::make_shared<const std::vector<SmallProblem>>(SmallProblems());

  for (std::size_t k = 0; k < problems->size(); ++k) {
    const std::string name = (*problems)[k].name;
    std::string test = name;
    for (char& c : test) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    // The result verifies, or it fails saying why; the same input gives the same output; the input stays.
    Register(suite, "Problem_" + test, [library, id, problems, k] {
      const SmallProblem& p = (*problems)[k];
      const auto optimizer = Configured<Optimizer>(library, id);
      if (!optimizer) return;
      Run run(p);
      const std::vector<PlanStep> before = run.problem.steps;
      OptimizationResult first, second;
      bool ran = false;
      ExpectNoError(
          [&] {
            first = optimizer->Optimize(run.problem, Deadline::After(kProblemSeconds));
            second = optimizer->Optimize(run.problem, Deadline::After(kProblemSeconds));
            ran = true;
          },
          "Optimize on " + p.name);
      if (!ran) return;
      std::string change;
      EXPECT_TRUE(SameSteps(before, run.problem.steps, change)) << p.name << ": Optimize modified its input (" << change << ")";
      if (first.success) {
        for (const std::string& problem : ResultProblems(run.problem, first)) ADD_FAILURE() << p.name << ", " << problem;
      } else {
        EXPECT_FALSE(first.message.empty()) << p.name << ": a failure must say why";
      }
      EXPECT_EQ(first.success, second.success) << p.name << ": the same input succeeded once and failed once";
      EXPECT_TRUE(SameSteps(first.steps, second.steps, change)) << p.name << ": the same input gave another result (" << change << ")";
      EXPECT_EQ(first.times, second.times) << p.name << ": the same input gave other times";
    });
  }

  // Deadline-bounded: on a long problem it returns within 10 % of its deadline (and promptly when it has passed).
  Register(suite, "RespectsItsDeadline", [library, id] {
    const auto optimizer = Configured<Optimizer>(library, id);
    if (!optimizer) return;
    const SmallProblem p = Push(1500, true);
    for (const double seconds : {0.0, 0.3}) {
      Run run(p);
      const auto start = std::chrono::steady_clock::now();
      OptimizationResult r;
      bool ran = false;
      ExpectNoError(
          [&] {
            r = optimizer->Optimize(run.problem, Deadline::After(seconds));
            ran = true;
          },
          "Optimize on a 1500-step push with a deadline of " + Fmt(seconds) + " s");
      if (!ran) return;
      const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      EXPECT_LE(took, 1.1 * seconds + 0.05) << "Optimize with a deadline of " << seconds << " s took " << took << " s";
      if (r.success) {
        for (const std::string& problem : ResultProblems(run.problem, r)) ADD_FAILURE() << "at the deadline, " << problem;
      }
    }
  });
}

std::vector<Probe<Optimizer>> OptimizerProbes() {
  const auto world = std::make_shared<const TableWorld>();
  std::vector<Probe<Optimizer>> probes;
  for (const SmallProblem& p : SmallProblems()) {
    probes.push_back({"Optimize on " + p.name, [p, world](const Optimizer& optimizer) {
                        const Run run(p, world.get());
                        const OptimizationResult r = optimizer.Optimize(run.problem, Deadline::After(kProblemSeconds));
                        std::string s = std::string(r.success ? "success: " : "failure: ") + r.message + "; steps";
                        for (const PlanStep& step : r.steps) {
                          s += " " + Exact(step.object_pose) + (step.relocation ? " relocation" : "") + " forces " +
                               Exact(step.environment_forces) + " " + Exact(step.robot_forces) + ";";
                        }
                        s += " joints";
                        for (const std::string& name : r.joints.joint_names) s += " " + name;
                        for (const VectorX& q : r.joints.positions) s += " " + Fmt(q);
                        for (const auto* times : {&r.times, &r.relocation_times, &r.reference_timing.times,
                                                  &r.reference_timing.relocation}) {
                          s += "; times " + Exact(*times);
                        }
                        return s;
                      }});
  }
  return probes;
}

}  // namespace dexplan::conformance
