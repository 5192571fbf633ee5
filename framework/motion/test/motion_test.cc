#include "dexplan/motion/motion.h"

#include <gtest/gtest.h>

#include "dexplan/sdk/errors.h"
#include "dexplan/sdk/math.h"
#include "dexplan/modes/contact_modes.h"
#include "dexplan/world/world.h"

namespace dexplan {
namespace {

// A unit cube above a floor (z = 0) and, optionally, a wall occupying x > wall_x. Contacts are the cube's corners
// within 0.02 of a surface: the detection the real world does, reduced to what these tests need.
class CubeWorld : public WorldView {
 public:
  explicit CubeWorld(double wall_x = 1e9) : wall_x_(wall_x) {}
  bool ShapeCollidesWithEnvironment(const Shape&, const Pose&) const override { return false; }
  bool ShapeCollidesWithObject(const Shape&, const Pose&, const Pose&) const override { return false; }
  double DistanceToEnvironment(const Shape&, const Pose&) const override { return 1.0; }
  std::vector<ContactPoint> EnvironmentContacts(const Pose& pose) const override {
    std::vector<ContactPoint> out;
    const Matrix3 rt = pose.Rotation().transpose();
    for (int s = 0; s < 2; ++s) {  // the floor, then the wall
      for (double x : {-0.5, 0.5}) {
        for (double y : {-0.5, 0.5}) {
          for (double z : {-0.5, 0.5}) {
            const Vector3 p(x, y, z);
            const Vector3 w = pose.TransformPoint(p);
            const double gap = s == 0 ? w.z() : wall_x_ - w.x();
            const Vector3 n = s == 0 ? Vector3::UnitZ() : Vector3(-Vector3::UnitX());
            if (gap < 0.02) out.emplace_back(p, rt * n, gap);
          }
        }
      }
    }
    return out;
  }
  const std::vector<ContactPoint>& ObjectSurfacePoints() const override { return points_; }
  Vector3 ObjectCenter() const override { return Vector3::Zero(); }

 private:
  double wall_x_;
  std::vector<ContactPoint> points_;
};

bool AlwaysFeasible(const Pose&, const Pose&, const Twist&, const std::vector<ContactPoint>&, const ContactMode&) {
  return true;
}

Pose At(double x, double y, double z, const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  return Pose(Vector3(x, y, z), q);
}

ContactMode Cs(const std::string& s) {
  std::vector<ContactState> states;
  for (char c : s) states.push_back(c == '0' ? ContactState::kContacting : ContactState::kSeparating);
  return ContactMode(states);
}

TEST(VelocityUnderMode, ProjectsTheDesiredTwistOntoTheMode) {
  const CubeWorld world;
  const auto contacts = world.EnvironmentContacts(At(0, 0, 0.5));
  ASSERT_EQ(contacts.size(), 4u);
  Twist desired;
  desired << 1, 0.5, 1, 0, 0, 0;
  // Sticking everywhere: the cube cannot move.
  EXPECT_NEAR(VelocityUnderMode(contacts, ContactMode::AllSticking(4), desired).norm(), 0.0, 1e-9);
  // Contacting, tangential motion free: the vertical part is removed.
  Twist expected;
  expected << 1, 0.5, 0, 0, 0, 0;
  EXPECT_NEAR((VelocityUnderMode(contacts, Cs("0000"), desired) - expected).norm(), 0.0, 1e-9);
  // Sliding along +x only.
  ContactMode slide = ContactMode::AllSticking(4);
  for (auto& s : slide.sliding) s = {1, 0};
  expected << 1, 0, 0, 0, 0, 0;
  EXPECT_NEAR((VelocityUnderMode(contacts, slide, desired) - expected).norm(), 0.0, 1e-9);
  // Separating: can lift, cannot push down.
  EXPECT_NEAR((VelocityUnderMode(contacts, Cs("1111"), desired) - desired).norm(), 0.0, 1e-9);
  Twist down;
  down << 0, 0, -1, 0, 0, 0;
  EXPECT_NEAR(VelocityUnderMode(contacts, Cs("1111"), down).norm(), 0.0, 1e-9);
  EXPECT_THROW(VelocityUnderMode(contacts, Cs("00"), desired), ContractError);
}

TEST(ExtendWithContactMode, SlidesAlongTheFloorToTheTarget) {
  const CubeWorld world;
  const Pose start = At(0, 0, 0.5);
  const auto contacts = world.EnvironmentContacts(start);
  const ExtendResult r = ExtendWithContactMode(world, start, contacts, At(1, 0.5, 0.5), Cs("0000"), AlwaysFeasible);
  EXPECT_EQ(r.reason, StopReason::kReachedTarget) << StopReasonName(r.reason);
  EXPECT_NEAR((r.path.back().position - Vector3(1, 0.5, 0.5)).norm(), 0.0, 1e-3);
  for (const auto& p : r.path) EXPECT_NEAR(p.position.z(), 0.5, 1e-3);  // kept on the floor
  EXPECT_EQ(r.contacts.size(), 4u);
  EXPECT_GT(r.path.size(), 10u);  // in steps of at most 0.04
}

TEST(ExtendWithContactMode, StopsWhenTheModeAllowsNoMoreProgress) {
  const CubeWorld world;
  const Pose start = At(0, 0, 0.5);
  const ExtendResult r =
      ExtendWithContactMode(world, start, world.EnvironmentContacts(start), At(0.5, 0, 1.5), Cs("0000"), AlwaysFeasible);
  EXPECT_EQ(r.reason, StopReason::kZeroVelocity) << StopReasonName(r.reason);
  EXPECT_NEAR(r.path.back().position.x(), 0.5, 1e-3);  // all the progress the floor allows
  EXPECT_NEAR(r.path.back().position.z(), 0.5, 1e-3);
}

TEST(ExtendWithContactMode, PivotsAboutAnEdgeUntilTheNextFaceLands) {
  const CubeWorld world;
  const Pose start = At(0, 0, 0.5);
  const auto contacts = world.EnvironmentContacts(start);
  // Rotate by 90 degrees about the y axis through the edge x = +0.5, z = 0: the cube ends one unit over.
  const Eigen::Quaterniond q(Eigen::AngleAxisd(M_PI / 2, Vector3::UnitY()));
  const Pose target = At(1, 0, 0.5, q);
  // Corners in order (x, y, z) = (-,-,-), (-,-,+)...: the floor contacts are those with z = -0.5; keep x = +0.5.
  ContactMode pivot(std::vector<ContactState>(contacts.size(), ContactState::kSeparating));
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    if (contacts[i].position.x() > 0) pivot.states[i] = ContactState::kContacting;
  }
  MotionOptions options;
  options.max_steps = 400;
  const ExtendResult r = ExtendWithContactMode(world, start, contacts, target, pivot, AlwaysFeasible, options);
  EXPECT_TRUE(r.reason == StopReason::kNewContact || r.reason == StopReason::kReachedTarget) << StopReasonName(r.reason);
  EXPECT_LT(AngleBetween(r.path.back().orientation, q), 0.1);
  EXPECT_NEAR((r.path.back().position - Vector3(1, 0, 0.5)).norm(), 0.0, 0.05);
  // The pivot edge never left the floor.
  for (const auto& p : r.path) {
    EXPECT_NEAR(p.TransformPoint(Vector3(0.5, 0, -0.5)).z(), 0.0, 3e-3);
  }
}

TEST(ExtendWithContactMode, StopsAtANewContact) {
  const CubeWorld world(2.0);  // a wall at x = 2
  const Pose start = At(0, 0, 0.5);
  const ExtendResult r =
      ExtendWithContactMode(world, start, world.EnvironmentContacts(start), At(3, 0, 0.5), Cs("0000"), AlwaysFeasible);
  EXPECT_EQ(r.reason, StopReason::kNewContact) << StopReasonName(r.reason);
  EXPECT_NEAR(r.path.back().position.x(), 1.5, 0.03);
  EXPECT_EQ(r.contacts.size(), 8u);  // the floor's 4 and the wall's 4
}

TEST(ExtendWithContactMode, ARefusedStepStopsTheExtension) {
  const CubeWorld world;
  const Pose start = At(0, 0, 0.5);
  int calls = 0;
  const StepCheck refuse_third = [&](const Pose&, const Pose&, const Twist&, const std::vector<ContactPoint>&,
                                     const ContactMode&) {
    return ++calls < 3;
  };
  const ExtendResult r =
      ExtendWithContactMode(world, start, world.EnvironmentContacts(start), At(1, 0, 0.5), Cs("0000"), refuse_third);
  EXPECT_EQ(r.reason, StopReason::kInfeasible);
  EXPECT_EQ(r.path.size(), 3u);
}

TEST(ExtendWithContactMode, ChecksEachStepAsMadeWithTheModeOfItsMotion) {
  // Level 2 and the verifier derive each step's twist and mode from consecutive poses: the check during the
  // extension must see exactly those, or paths it passed fail there.
  const CubeWorld world;
  const Pose start = At(0, 0, 0.51);  // drifted off the floor: the first step is projected back onto it
  std::vector<Pose> poses;
  std::vector<Twist> twists;
  std::vector<ContactMode> modes;
  std::vector<Pose> nexts;
  const StepCheck record = [&](const Pose& pose, const Pose& next, const Twist& velocity,
                               const std::vector<ContactPoint>& contacts, const ContactMode& mode) {
    poses.push_back(pose);
    nexts.push_back(next);
    twists.push_back(velocity);
    modes.push_back(mode);
    EXPECT_EQ(mode, ModeOfVelocity(contacts, velocity));
    return true;
  };
  const ExtendResult r =
      ExtendWithContactMode(world, start, world.EnvironmentContacts(start), At(0.5, 0, 0.5), Cs("0000"), record);
  ASSERT_GE(r.path.size(), 3u);
  ASSERT_EQ(twists.size(), r.path.size() - 1);
  for (std::size_t j = 0; j + 1 < r.path.size(); ++j) {
    EXPECT_TRUE(poses[j].position.isApprox(r.path[j].position, 1e-12));
    EXPECT_EQ(nexts[j].position, r.path[j + 1].position) << "step " << j;
    EXPECT_EQ(nexts[j].orientation.coeffs(), r.path[j + 1].orientation.coeffs()) << "step " << j;
    EXPECT_TRUE(twists[j].isApprox(BodyTwistTowards(r.path[j], r.path[j + 1]), 1e-9)) << "step " << j;
  }
  // The first step moved down onto the floor as well as along it: its twist is not the unprojected one.
  EXPECT_LT(twists[0][2], -1e-3);
}

TEST(ExtendWithContactMode, ProjectsDriftingContactsBackOntoTheFloor) {
  const CubeWorld world;
  const Pose start = At(0, 0, 0.51);  // a 0.01 gap, still in contact
  const auto contacts = world.EnvironmentContacts(start);
  ASSERT_EQ(contacts.size(), 4u);
  const ExtendResult r = ExtendWithContactMode(world, start, contacts, At(0.3, 0, 0.51), Cs("0000"), AlwaysFeasible);
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_NEAR(r.path[1].position.z(), 0.5, 1e-3);
}

// A maintained contact whose gap no motion closes (here: a world that reports the same gap wherever the cube is)
// fails the projection, and it stops as soon as its Gauss-Newton iterations stop closing the gap, not after all of
// them: every iteration is a full contact detection.
TEST(ProjectToContactsMaintained, GivesUpWhenTheGapsStopClosing) {
  class StuckWorld : public CubeWorld {
   public:
    std::vector<ContactPoint> EnvironmentContacts(const Pose&) const override {
      ++calls;
      return {ContactPoint(Vector3(0, 0, -0.5), Vector3::UnitZ(), 0.01)};
    }
    mutable int calls = 0;
  };
  const StuckWorld world;
  Pose pose = At(0, 0, 0.51);
  std::vector<ContactPoint> contacts;
  const MotionOptions options;
  ASSERT_GE(options.projection_iterations, 10);
  EXPECT_FALSE(ProjectToContactsMaintained(world, world.EnvironmentContacts(pose), pose, contacts, options));
  EXPECT_LE(world.calls, 1 + 5) << "of at most " << options.projection_iterations + 1;
  // A gap that can be closed still is.
  const CubeWorld floor;
  pose = At(0, 0, 0.51);
  EXPECT_TRUE(ProjectToContactsMaintained(floor, floor.EnvironmentContacts(pose), pose, contacts, options));
  EXPECT_NEAR(pose.position.z(), 0.5, options.projection_tolerance);
}

// The occluded-grasp start (configs/ddhand_occluded_grasp.yaml) in the real world: a 3.4 x 3.4 x 1 block lying on
// the table (top z = 0) with its end face against a 1.5 cube standing on the table (its face at x = 0), touching or
// penetrating both by 1e-4. The block must be able to move towards standing on end against the cube: pivoting
// about its top edge at the cube, the edge on the table lifting. (The block's edge on the table, just under the
// cube, used to touch the cube's bottom face, which lies on the table: a contact pushing down where the table pushes
// up pinned that edge, and no mode moved the block at all.)
TEST(ExtendWithContactMode, ABlockPressedIntoTheCornerOfATableAndACubeCanPivotUp) {
  ObjectDescription spec;
  spec.geometry.kind = Geometry::Kind::kBox;
  spec.geometry.size = Vector3(3.4, 3.4, 1);
  PhysicsDescription physics;
  Rng rng(1);
  auto body = [](const Vector3& size, const Vector3& at) {
    EnvironmentBody b;
    b.geometry.kind = Geometry::Kind::kBox;
    b.geometry.size = size;
    b.pose = Pose(at, Eigen::Quaterniond::Identity());
    return b;
  };
  ContactDetectionOptions options;
  options.threshold = physics.contact_threshold;
  const World world(ObjectModel::Build(spec, physics, rng),
                    Environment({body(Vector3(20, 20, 1), Vector3(0, 0, -0.5)),
                                 body(Vector3(1.5, 1.5, 1.5), Vector3(0.75, 0, 0.75))}),
                    options);
  const Pose goal(Vector3(-0.5, 0, 1.7), Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Vector3::UnitY())));
  for (const auto& [x, z] : std::vector<std::pair<double, double>>{
           {-1.6999, 0.4999}, {-1.7, 0.4999}, {-1.6999, 0.5}, {-1.7, 0.5}, {-1.7001, 0.4999}}) {
    SCOPED_TRACE(::testing::Message() << "start x " << x << ", z " << z);
    const Pose start(Vector3(x, 0, z), Eigen::Quaterniond::Identity());
    const auto contacts = world.EnvironmentContacts(start);
    ASSERT_FALSE(contacts.empty());
    for (const auto& c : contacts) EXPECT_GT(c.normal.z(), -1e-9) << "a contact pushes the block down into the table";
    const Pose target = SteerTowards(start, goal, 0.5, 120 * M_PI / 180);
    double furthest = 0.0;
    double lift = 0.0;
    for (const ContactMode& mode : EnumerateCsModes(contacts)) {
      const ExtendResult r = ExtendWithContactMode(world, start, contacts, target, mode, AlwaysFeasible);
      furthest = std::max(furthest, PoseDistance(start, r.path.back(), 1.0, 1.0));
      // The far end of the block (x = -1.7 in its frame) rises.
      lift = std::max(lift, r.path.back().TransformPoint(Vector3(-1.7, 0, -0.5)).z());
    }
    EXPECT_GT(furthest, 0.3);
    EXPECT_GT(lift, 0.3);
  }
}

TEST(TrackContacts, MatchesNearestFirstAndEachOnce) {
  const std::vector<ContactPoint> before = {ContactPoint(Vector3(0, 0, 0), Vector3::UnitZ()),
                                            ContactPoint(Vector3(1, 0, 0), Vector3::UnitZ())};
  const std::vector<ContactPoint> now = {ContactPoint(Vector3(1.01, 0, 0), Vector3::UnitZ()),
                                         ContactPoint(Vector3(0.02, 0, 0), Vector3::UnitZ()),
                                         ContactPoint(Vector3(0.03, 0, 0), Vector3::UnitX()),
                                         ContactPoint(Vector3(0.04, 0, 0), Vector3::UnitZ())};
  EXPECT_EQ(TrackContacts(before, now), (std::vector<int>{1, 0, -1, -1}));
}

}  // namespace
}  // namespace dexplan
