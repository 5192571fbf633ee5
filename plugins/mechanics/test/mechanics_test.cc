// The mechanics plugins shipped with dexplan, loaded from their built libraries through the real loader, on scenes
// with known answers (scenes.h).
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <dexplan/sdk/contact.h>
#include <dexplan/sdk/errors.h>
#include <dexplan/sdk/solvers.h>

#include "scenes.h"

namespace {

using namespace scenes;
using dexplan::Config;
using dexplan::MechanicsResult;

const std::vector<std::string> kForceModels = {"quasistatic", "quasidynamic", "force_closure"};
const std::vector<std::string> kAllModels = {"quasistatic", "quasidynamic", "force_closure", "none"};

Config With(const std::string& key, Config value) {
  Config c = Config::Map();
  c.Set(key, std::move(value));
  return c;
}

// The wrench a force f at p exerts on the object.
Wrench WrenchOf(const ContactPoint& c, const Vector3& f) {
  Wrench w;
  w << f, c.position.cross(f);
  return w;
}

// A feasible verdict's forces are sound: one per contact, inside the friction cones (normal component >= 0,
// tangential <= mu * normal up to a small tolerance), zero on separating contacts, and, for a query at rest,
// balancing the external wrench.
void ExpectSoundForces(const Scene& s, const MechanicsResult& r, bool relocation = false) {
  ASSERT_TRUE(r.feasible);
  ASSERT_EQ(r.environment_forces.size(), s.query.environment_contacts.size());
  ASSERT_EQ(r.robot_forces.size(), s.query.robot_contacts.size());
  const Wrench external = External(s);
  const double scale = std::max(1.0, external.norm());
  Wrench total = external;
  auto check = [&](const ContactPoint& c, const Vector3& f, double mu, const std::string& what) {
    const double normal = f.dot(c.normal);
    const double tangential = (f - normal * c.normal).norm();
    EXPECT_GE(normal, -1e-9 * scale) << what << " pulls: " << f.transpose();
    EXPECT_LE(tangential, mu * normal + 1e-7 * scale) << what << " is outside its friction cone: " << f.transpose();
    total += WrenchOf(c, f);
  };
  for (std::size_t i = 0; i < s.query.environment_contacts.size(); ++i) {
    const std::string what = "environment force " + std::to_string(i);
    if (!relocation && !s.query.environment_mode.IsContacting(i)) {
      EXPECT_EQ(r.environment_forces[i], Vector3::Zero()) << what << " of a separating contact";
    }
    check(s.query.environment_contacts[i], r.environment_forces[i], s.object.environment_friction, what);
  }
  for (std::size_t i = 0; i < s.query.robot_contacts.size(); ++i) {
    check(s.query.robot_contacts[i], r.robot_forces[i], s.object.robot_friction, "robot force " + std::to_string(i));
  }
  if (relocation || s.query.object_twist.isZero(0.0)) {
    EXPECT_LE(total.norm(), 1e-6 * scale) << "the forces do not balance the external wrench: " << total.transpose();
  }
}

MechanicsResult Step(const std::string& id, const Scene& s, const Config& config = Config()) {
  return Load(id, config)->CheckStep(s.query, s.object);
}

Vector3 Sum(const std::vector<Vector3>& forces) {
  Vector3 t = Vector3::Zero();
  for (const auto& f : forces) t += f;
  return t;
}

// ---------------------------------------------------------------------------------------------------------------
// quasistatic

TEST(Quasistatic, BoxRestingOnATableNeedsNoFinger) {
  const Scene s = BoxOnTable();
  const MechanicsResult r = Step("quasistatic", s);
  ASSERT_TRUE(r.feasible);
  ExpectSoundForces(s, r);
  EXPECT_TRUE(r.robot_forces.empty());
  EXPECT_NEAR((Sum(r.environment_forces) - Vector3(0, 0, kGravity)).norm(), 0.0, 1e-9);
  // Minimum-norm forces share the weight evenly, by symmetry, and push straight up.
  for (const auto& f : r.environment_forces) EXPECT_NEAR((f - Vector3(0, 0, kGravity / 4)).norm(), 0.0, 1e-9) << f.transpose();
  // The NNLS forces balance too, however they share the weight.
  const MechanicsResult nnls = Step("quasistatic", s, With("minimum_norm_forces", Config::Bool(false)));
  ASSERT_TRUE(nnls.feasible);
  ExpectSoundForces(s, nnls);
  EXPECT_NEAR((Sum(nnls.environment_forces) - Vector3(0, 0, kGravity)).norm(), 0.0, 1e-9);
  // The relocation check (at rest, all sticking) holds it too; without any contact nothing does.
  EXPECT_TRUE(Load("quasistatic")->CheckRelocation(s.query, s.object).feasible);
  Scene empty;
  empty.object = s.object;
  EXPECT_FALSE(Load("quasistatic")->CheckRelocation(empty.query, empty.object).feasible);
  EXPECT_FALSE(Step("quasistatic", empty).feasible);
}

TEST(Quasistatic, MinimumNormForcesAreTheSolutionOfEquation1) {
  // The reported forces are those of min |lambda|^2 s.t. W lambda + F = 0, lambda >= 0, solved here independently.
  const Scene s = BoxOnTableWithThreePatchFingers();
  const MechanicsResult r = Step("quasistatic", s);
  ASSERT_TRUE(r.feasible);
  ExpectSoundForces(s, r);
  std::vector<Eigen::MatrixXd> blocks;
  Eigen::Index n = 0;
  for (const auto& c : s.query.environment_contacts) {
    blocks.push_back(dexplan::ContactWrenchGenerators(c, s.object.environment_friction, 4));
    n += blocks.back().cols();
  }
  for (const auto& c : s.query.robot_contacts) {
    blocks.push_back(dexplan::ContactWrenchGenerators(c, s.object.robot_friction, 4));
    n += blocks.back().cols();
  }
  Eigen::MatrixXd W(6, n);
  Eigen::Index col = 0;
  for (const auto& b : blocks) {
    W.middleCols(col, b.cols()) = b;
    col += b.cols();
  }
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  const dexplan::LseiResult lsei = dexplan::SolveLsei(I, Eigen::VectorXd::Zero(n), W, -External(s), I, Eigen::VectorXd::Zero(n));
  ASSERT_TRUE(lsei.feasible);
  col = 0;
  std::vector<Vector3> expected;
  for (const auto& b : blocks) {
    expected.push_back(b.topRows<3>() * lsei.x.segment(col, b.cols()));
    col += b.cols();
  }
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR((r.environment_forces[i] - expected[i]).norm(), 0.0, 1e-7);
  for (std::size_t i = 0; i < 9; ++i) EXPECT_NEAR((r.robot_forces[i] - expected[4 + i]).norm(), 0.0, 1e-7);
}

TEST(Quasistatic, BoxOnASteepSlopeNeedsAFingerPushingUpSlope) {
  // Friction 0.3: the friction angle is 16.7 degrees.
  const Scene gentle = BoxOnSlope(10, false);
  const MechanicsResult held = Step("quasistatic", gentle);
  ASSERT_TRUE(held.feasible);
  ExpectSoundForces(gentle, held);

  const Scene steep = BoxOnSlope(40, false);
  EXPECT_FALSE(Step("quasistatic", steep).feasible);
  EXPECT_FALSE(Load("quasistatic")->CheckRelocation(steep.query, steep.object).feasible);

  const Scene pushed = BoxOnSlope(40, true);
  const MechanicsResult r = Step("quasistatic", pushed);
  ASSERT_TRUE(r.feasible);
  ExpectSoundForces(pushed, r);
  // The finger pushes up-slope (-x in the object frame).
  EXPECT_LT(r.robot_forces[0].x(), 0.0);
}

TEST(Quasistatic, PivotingABoxAboutAnEdgeNeedsTheFinger) {
  const Scene s = PivotAboutEdge(true);
  const MechanicsResult r = Step("quasistatic", s);
  ASSERT_TRUE(r.feasible);
  ExpectSoundForces(s, r);
  // The separating corners carry nothing; the finger tips the box towards +x.
  EXPECT_EQ(r.environment_forces[1], Vector3::Zero());
  EXPECT_EQ(r.environment_forces[2], Vector3::Zero());
  EXPECT_GT(r.robot_forces[0].x(), 0.0);
  // Without the finger, nothing balances gravity's torque about the pivot edge.
  EXPECT_FALSE(Step("quasistatic", PivotAboutEdge(false)).feasible);
}

TEST(Quasistatic, SlidingACardNeedsMoreFingerFrictionThanTableFriction) {
  for (bool cs_only : {false, true}) {
    SCOPED_TRACE(cs_only ? "CS-only mode (sliding from the twist)" : "full mode, sliding (+1, 0)");
    const Scene grippy = CardSlidUnderFinger(0.8, 0.3, cs_only);
    const MechanicsResult r = Step("quasistatic", grippy);
    ASSERT_TRUE(r.feasible);
    ExpectSoundForces(grippy, r);
    // Each corner's friction is on the cone's edge, opposite the motion: f_x = -mu f_z, f_y = 0.
    for (const auto& f : r.environment_forces) {
      EXPECT_NEAR(f.x(), -0.3 * f.z(), 1e-9);
      EXPECT_NEAR(f.y(), 0.0, 1e-9);
    }
    EXPECT_GT(r.robot_forces[0].x(), 0.0);  // the finger drags the card along +x
    EXPECT_FALSE(Step("quasistatic", CardSlidUnderFinger(0.2, 0.3, cs_only)).feasible);
  }
}

TEST(Quasistatic, StickingNeedsAStillContactPoint) {
  // A full mode calling the corners sticking while the twist slides them: they slide (with the twist's direction),
  // as if the mode said (+1, 0).
  Scene s = CardSlidUnderFinger(0.2, 0.3);
  s.query.environment_mode = ContactMode::AllSticking(4);
  EXPECT_FALSE(Step("quasistatic", s).feasible);
  // A sliding mode with a twist that does not move the contacts: the direction comes from the mode's signs.
  Scene still = CardSlidUnderFinger(0.8, 0.3);
  still.query.object_twist.setZero();
  const MechanicsResult r = Step("quasistatic", still);
  ASSERT_TRUE(r.feasible);
  for (const auto& f : r.environment_forces) EXPECT_NEAR(f.x(), -0.3 * f.z(), 1e-9);
}

TEST(ForceModels, CubeHeldByThreePatchFingers) {
  const Scene s = CubeInThreePatchGrasp();
  for (const std::string& id : kForceModels) {
    SCOPED_TRACE(id);
    const MechanicsResult r = Step(id, s);
    ASSERT_TRUE(r.feasible);
    ExpectSoundForces(s, r);
    const MechanicsResult held = Load(id)->CheckRelocation(s.query, s.object);
    ASSERT_TRUE(held.feasible);
    ExpectSoundForces(s, held, true);
  }
  // Two point fingers on the top face can only push down: neither force closure nor held under gravity.
  Scene two;
  two.object = s.object;
  two.query.robot_contacts = {ContactPoint(Vector3(0.25, 0, 0.5), -Vector3::UnitZ()),
                              ContactPoint(Vector3(-0.25, 0, 0.5), -Vector3::UnitZ())};
  for (const std::string& id : kForceModels) EXPECT_FALSE(Step(id, two).feasible) << id;
}

// ---------------------------------------------------------------------------------------------------------------
// force_closure

TEST(ForceClosure, NeedsAGraspNotJustBalance) {
  // A box resting on a table is balanced but not grasped.
  EXPECT_FALSE(Step("force_closure", BoxOnTable()).feasible);
  // Without gravity there is nothing to balance, but closure is still required.
  Scene weightless = CubeInThreePatchGrasp();
  weightless.object.external_wrench_world.setZero();
  EXPECT_TRUE(Step("force_closure", weightless).feasible);
  Scene point_fingers = weightless;
  point_fingers.query.robot_contacts = {ContactPoint(Vector3(0.5, 0, 0), -Vector3::UnitX()),
                                        ContactPoint(Vector3(-0.5, 0, 0), Vector3::UnitX())};
  // Two frictional point contacts cannot resist a torque about the line through them.
  EXPECT_FALSE(Step("force_closure", point_fingers).feasible);
}

TEST(ForceClosure, CanCountTheEnvironment) {
  // A box on a table pinned by a patch finger on top: closed with the table's contacts, not without them.
  Scene s = BoxOnTable();
  s.query.robot_contacts = Patch(Vector3(0, 0, 0.5), -Vector3::UnitZ());
  EXPECT_FALSE(Step("force_closure", s).feasible);
  const MechanicsResult r = Step("force_closure", s, With("include_environment", Config::Bool(true)));
  ASSERT_TRUE(r.feasible);
  ExpectSoundForces(s, r);
  // Separating environment contacts never count.
  s.query.environment_mode = ContactMode(std::vector<ContactState>(4, ContactState::kSeparating));
  EXPECT_FALSE(Step("force_closure", s, With("include_environment", Config::Bool(true))).feasible);
}

// ---------------------------------------------------------------------------------------------------------------
// quasidynamic

TEST(Quasidynamic, AFreeCubeFallsWithinTheAngleBound) {
  // No contacts: the only motion is free fall, v* = h M^-1 F = (0, 0, -10 g). A desired twist 60 degrees off it
  // (cos 0.5 >= 0.3) is accepted, one 80 degrees off (cos 0.17) is not.
  const MechanicsResult near = Step("quasidynamic", FreeCubeMoving(60));
  ASSERT_TRUE(near.feasible);
  EXPECT_NEAR((near.resulting_twist - Twist((Twist() << 0, 0, -10 * kGravity, 0, 0, 0).finished())).norm(), 0.0, 1e-6)
      << near.resulting_twist.transpose();
  EXPECT_TRUE(near.environment_forces.empty());
  EXPECT_TRUE(near.robot_forces.empty());
  EXPECT_FALSE(Step("quasidynamic", FreeCubeMoving(80)).feasible);
  // The bound is a parameter.
  EXPECT_TRUE(Step("quasidynamic", FreeCubeMoving(80), With("min_cosine", Config::Double(0.1))).feasible);
  // The quasi-static model never lets it fall.
  EXPECT_FALSE(Step("quasistatic", FreeCubeMoving(0)).feasible);
  // Asked to hold still, a free cube cannot: it would fall.
  Scene still;
  still.object = Object(0.8, 0.3);
  EXPECT_FALSE(Step("quasidynamic", still).feasible);
}

TEST(Quasidynamic, ACubePushedAcrossATable) {
  // The finger pushes the cube along +x while the 4 corners slide (+1, 0) with friction mu N against the motion.
  // This is quasi-static pushing: sliding friction, the push and gravity balance, so the model's first stage (the
  // quasi-static check) accepts and the cube moves as asked; the dynamic stage is not needed.
  const Scene s = CubePushedAcrossTable();
  const MechanicsResult r = Step("quasidynamic", s);
  ASSERT_TRUE(r.feasible);
  ExpectSoundForces(s, r);
  EXPECT_EQ(r.resulting_twist, s.query.object_twist);
  // The finger's push along +x is the corners' sliding friction, mu times their normal forces (less than m g when
  // the finger's own friction lifts a little).
  const Vector3 table = Sum(r.environment_forces);
  EXPECT_NEAR(table.x(), -0.3 * table.z(), 1e-9);
  EXPECT_NEAR(Sum(r.robot_forces).x(), -table.x(), 1e-9);
  EXPECT_GT(Sum(r.robot_forces).x(), 0.0);
  EXPECT_TRUE(Step("quasistatic", s).feasible);
  // Without the finger nothing moves it: quasi-statically friction is unbalanced, and dynamically it would decelerate
  // (v_x < 0), which the sliding direction (+x, so v_x >= 0 at the corners) forbids.
  EXPECT_FALSE(Step("quasidynamic", CubePushedAcrossTable(false)).feasible);
}

TEST(Quasidynamic, ACubeCannotLeaveTheTableByItself) {
  // All corners separating, desired motion straight up: the dynamics only allow falling, which the separating
  // constraints (normal velocity >= 0) forbid.
  Scene s = BoxOnTable();
  s.query.environment_mode = ContactMode(std::vector<ContactState>(4, ContactState::kSeparating));
  s.query.object_twist << 0, 0, 1, 0, 0, 0;
  EXPECT_FALSE(Step("quasidynamic", s).feasible);
  // Resting there is fine (quasi-static), and so is its relocation check.
  EXPECT_TRUE(Step("quasidynamic", BoxOnTable()).feasible);
  EXPECT_TRUE(Load("quasidynamic")->CheckRelocation(BoxOnTable().query, BoxOnTable().object).feasible);
}

TEST(Quasidynamic, ADynamicMotionUnderContactReportsItsTwistAndForces) {
  // A finger under one corner cannot hold the cube (quasi-statically infeasible), but it can lower it: asked to
  // move straight down, the dynamic stage finds a motion close to that (robot contacts follow the object, so they do
  // not constrain its velocity), with the finger braking the fall from inside its friction cone. The momentum
  // balance M v* / h = W lambda + F holds for the reported forces.
  Scene s;
  s.object = Object(0.8, 0.3);
  s.query.robot_contacts = {ContactPoint(Vector3(-0.5, -0.5, -0.5), Vector3::UnitZ())};
  s.query.object_twist << 0, 0, -1, 0, 0, 0;
  EXPECT_FALSE(Step("quasistatic", s).feasible);
  const MechanicsResult r = Step("quasidynamic", s);
  ASSERT_TRUE(r.feasible);
  ExpectSoundForces(s, r);
  EXPECT_GE(r.resulting_twist.normalized().dot(s.query.object_twist.normalized()), 0.3);
  EXPECT_GT(r.robot_forces[0].z(), 0.0);
  const Wrench momentum = s.object.inertia * r.resulting_twist / 10.0;
  EXPECT_NEAR((momentum - WrenchOf(s.query.robot_contacts[0], r.robot_forces[0]) - External(s)).norm(), 0.0, 1e-6);
}

// ---------------------------------------------------------------------------------------------------------------
// none

TEST(None, AcceptsEverythingWithoutForces) {
  auto none = Load("none");
  EXPECT_FALSE(none->GetCapabilities().checks_forces);
  for (const Scene& s : {FreeCubeMoving(80), BoxOnSlope(40, false), PivotAboutEdge(false), CardSlidUnderFinger(0.2, 0.3)}) {
    const MechanicsResult r = none->CheckStep(s.query, s.object);
    EXPECT_TRUE(r.feasible);
    EXPECT_TRUE(r.environment_forces.empty());
    EXPECT_TRUE(r.robot_forces.empty());
    EXPECT_EQ(r.resulting_twist, s.query.object_twist);
    EXPECT_TRUE(none->CheckRelocation(s.query, s.object).feasible);
  }
  for (const std::string& id : kForceModels) EXPECT_TRUE(Load(id)->GetCapabilities().checks_forces) << id;
}

// ---------------------------------------------------------------------------------------------------------------
// every model

TEST(AllModels, RejectAModeOfTheWrongSize) {
  Scene s = BoxOnTable();
  s.query.environment_mode = ContactMode::AllSticking(3);
  for (const std::string& id : kAllModels) {
    auto m = Load(id);
    EXPECT_THROW(m->CheckStep(s.query, s.object), dexplan::ContractError) << id;
    EXPECT_THROW(m->CheckRelocation(s.query, s.object), dexplan::ContractError) << id;
  }
}

TEST(AllModels, ReportSoundForcesOnEveryFeasibleVerdict) {
  const std::vector<std::pair<std::string, Scene>> all = {
      {"box on table", BoxOnTable()},
      {"gentle slope", BoxOnSlope(10, false)},
      {"steep slope with finger", BoxOnSlope(40, true)},
      {"pivot with finger", PivotAboutEdge(true)},
      {"card slid", CardSlidUnderFinger(0.8, 0.3)},
      {"card slid, CS-only", CardSlidUnderFinger(0.8, 0.3, true)},
      {"three patch grasp", CubeInThreePatchGrasp()},
      {"box with three patch fingers", BoxOnTableWithThreePatchFingers()},
      {"cube pushed", CubePushedAcrossTable()},
      {"free cube", FreeCubeMoving(30)},
  };
  int feasible = 0;
  for (const std::string& id : kForceModels) {
    for (const bool minimum_norm : {true, false}) {
      auto m = Load(id, With("minimum_norm_forces", Config::Bool(minimum_norm)));
      for (const auto& [name, s] : all) {
        SCOPED_TRACE(id + (minimum_norm ? " (minimum norm): " : " (NNLS): ") + name);
        const MechanicsResult r = m->CheckStep(s.query, s.object);
        if (r.feasible) {
          ++feasible;
          if (!r.environment_forces.empty() || !r.robot_forces.empty() || !s.query.environment_contacts.empty() ||
              !s.query.robot_contacts.empty()) {
            ExpectSoundForces(s, r);
          }
        }
        const MechanicsResult held = m->CheckRelocation(s.query, s.object);
        if (held.feasible) ExpectSoundForces(s, held, true);
        // Deterministic.
        const MechanicsResult again = m->CheckStep(s.query, s.object);
        EXPECT_EQ(again.feasible, r.feasible);
        EXPECT_EQ(again.environment_forces, r.environment_forces);
        EXPECT_EQ(again.robot_forces, r.robot_forces);
        EXPECT_EQ(again.resulting_twist, r.resulting_twist);
        // The verdict alone (the search's checks): the same verdict, and no forces computed.
        MechanicsQuery verdict_only = s.query;
        verdict_only.need_forces = false;
        for (const MechanicsResult& v : {m->CheckStep(verdict_only, s.object), m->CheckRelocation(verdict_only, s.object)}) {
          EXPECT_TRUE(v.environment_forces.empty() && v.robot_forces.empty());
        }
        EXPECT_EQ(m->CheckStep(verdict_only, s.object).feasible, r.feasible);
        EXPECT_EQ(m->CheckRelocation(verdict_only, s.object).feasible, held.feasible);
        EXPECT_EQ(m->CheckStep(verdict_only, s.object).resulting_twist, r.resulting_twist);
      }
    }
  }
  EXPECT_GT(feasible, 20);
}

TEST(AllModels, ParametersAreDeclaredWithUnitsAndDocs) {
  for (const std::string& id : kAllModels) {
    auto m = Load(id);
    for (const auto& p : m->Schema().parameters()) {
      EXPECT_FALSE(p.doc.empty()) << id << "." << p.name;
      if (p.type != dexplan::ParameterType::kBool) {
        EXPECT_FALSE(p.unit.empty()) << id << "." << p.name;
      }
    }
  }
  EXPECT_EQ(Load("quasistatic")->config().GetInt("cone_edges"), 4);
  EXPECT_EQ(Load("quasidynamic")->config().GetDouble("step_duration"), 10.0);
  EXPECT_FALSE(Load("force_closure")->config().GetBool("include_environment"));
  EXPECT_TRUE(Load("none")->Schema().empty());
}

TEST(AllModels, MoreConeEdgesHoldMore) {
  // The 4-edge pyramid is inscribed in the Coulomb cone; with 16 edges a diagonal push is held that 4 edges
  // cannot: a box on the table pushed sideways along the diagonal by mu * m g * 0.9.
  Scene s = BoxOnTable();
  const double push = 0.3 * kGravity * 0.9 / std::sqrt(2.0);
  s.object.external_wrench_world << push, push, -kGravity, 0, 0, 0;
  EXPECT_FALSE(Step("quasistatic", s).feasible);
  EXPECT_TRUE(Step("quasistatic", s, With("cone_edges", Config::Int(16))).feasible);
}

}  // namespace
