// Known-answer tests of the ceres_trajectory stages: a jagged straight push becomes straight and evenly timed, a
// symmetric two-finger grasp gets symmetric forces away from slipping, and the time scaling meets its limits
// exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <dexplan/sdk/contact.h>
#include <dexplan/sdk/math.h>

#include "trajectory.h"

namespace dexplan::ceres_trajectory {
namespace {

/// A box of half-size 0.05 resting on the plane z = 0 (its centre at z = 0.05), its four bottom corners touching.
std::vector<ContactPoint> BottomCorners() {
  std::vector<ContactPoint> c;
  for (double x : {-0.05, 0.05}) {
    for (double y : {-0.05, 0.05}) c.emplace_back(Vector3(x, y, -0.05), Vector3::UnitZ(), 0.0);
  }
  return c;
}

/// A push along x by `steps` steps of 0.01, its poses alternately `jag` to either side of the line y = 0.
std::vector<PlanStep> JaggedPush(int steps, double jag) {
  std::vector<PlanStep> plan;
  for (int i = 0; i <= steps; ++i) {
    PlanStep s;
    const double y = (i == 0 || i == steps) ? 0.0 : (i % 2 == 0 ? jag : -jag);
    s.object_pose = Pose(Vector3(0.01 * i, y, 0.05), Eigen::Quaterniond::Identity());
    s.environment_contacts = BottomCorners();
    s.robot_contacts = RobotContacts(1);
    s.robot_contacts.fingers[0] = ContactPoint(Vector3(-0.05, 0, 0), Vector3::UnitX());
    plan.push_back(s);
  }
  return plan;
}

TEST(SmoothPoses, AJaggedStraightPushBecomesStraightAndEven) {
  const std::vector<PlanStep> plan = JaggedPush(20, 0.004);
  const SmoothingResult smoothed = SmoothPoses(plan, 1.0, 1.0, SmoothingOptions{}, Deadline::After(10));
  ASSERT_TRUE(smoothed.solved) << smoothed.message;
  ASSERT_EQ(smoothed.poses.size(), plan.size());
  // The ends stay.
  EXPECT_LT(PoseDistance(smoothed.poses.front(), plan.front().object_pose, 1, 1), 1e-12);
  EXPECT_LT(PoseDistance(smoothed.poses.back(), plan.back().object_pose, 1, 1), 1e-12);
  double worst_y = 0.0, worst_z = 0.0, worst_angle = 0.0;
  double shortest = 1e9, longest = 0.0;
  for (std::size_t i = 0; i < smoothed.poses.size(); ++i) {
    const Pose& p = smoothed.poses[i];
    worst_y = std::max(worst_y, std::abs(p.position.y()));
    worst_z = std::max(worst_z, std::abs(p.position.z() - 0.05));
    worst_angle = std::max(worst_angle, AngleBetween(p.orientation, Eigen::Quaterniond::Identity()));
    if (i > 0) {
      const double d = (p.position - smoothed.poses[i - 1].position).norm();
      shortest = std::min(shortest, d);
      longest = std::max(longest, d);
    }
  }
  EXPECT_LT(worst_y, 0.1 * 0.004) << "the path is not straight";
  EXPECT_LT(worst_z, 1e-6) << "the box leaves the table";
  EXPECT_LT(worst_angle, 1e-6) << "the box tips";
  EXPECT_LT(longest / shortest, 1.1) << "the steps are not even";
  // The corners still slide, forwards, in every step.
  for (std::size_t i = 0; i + 1 < smoothed.poses.size(); ++i) {
    const Twist twist = BodyTwistTowards(smoothed.poses[i], smoothed.poses[i + 1]);
    const ContactMode mode = ModeOfVelocity(plan[i].environment_contacts, twist, 1e-3);
    for (std::size_t k = 0; k < mode.size(); ++k) {
      EXPECT_TRUE(mode.IsContacting(k) && !mode.sliding[k].IsSticking()) << "step " << i << ", corner " << k;
    }
    EXPECT_GT(twist[0], 0.0) << "step " << i;
  }

  // Timed at the limits (time-optimal), the straight push cruises at the speed limit with a symmetric profile.
  TimingLimits limits;
  limits.speed = 0.1;
  limits.acceleration = 0.5;
  limits.smoothing = 0.0;
  const TimingResult timed = TimeSteps(IntervalMotions(smoothed.poses, {}), std::vector<double>(plan.size(), 0.0),
                                       limits, Deadline::After(10));
  const std::vector<double>& t = timed.timing.times;
  const std::size_t m = t.size() - 1;
  for (std::size_t i = 0; i < m / 2; ++i) {
    EXPECT_NEAR(t[i + 1] - t[i], t[m - i] - t[m - i - 1], 1e-3 * t.back()) << "interval " << i;
  }
  EXPECT_LE(timed.peak_speed_ratio, 1.0 + 1e-9);
  EXPECT_LE(timed.peak_acceleration_ratio, 1.0 + 1e-9);
  // The middle intervals cruise at the speed limit, evenly.
  EXPECT_NEAR(t[m / 2 + 1] - t[m / 2], 0.01 / 0.1, 1e-3);
  EXPECT_NEAR(t[m / 2] - t[m / 2 - 1], 0.01 / 0.1, 1e-3);
}

/// A pillar |x - 0.5| < 0.6, |y| < 1, z < 1 and nothing else; the object's points are a grid on the bottom face
/// of the box of half-size 0.05 * 10 = 0.5.
class PillarWorld : public WorldView {
 public:
  bool ShapeCollidesWithEnvironment(const Shape&, const Pose&) const override { return false; }
  bool ShapeCollidesWithObject(const Shape&, const Pose&, const Pose&) const override { return false; }
  double DistanceToEnvironment(const Shape&, const Pose&) const override { return 1e6; }
  std::vector<ContactPoint> EnvironmentContacts(const Pose& pose) const override {
    std::vector<ContactPoint> out;
    for (int a = -2; a <= 2; ++a) {
      for (int b = -2; b <= 2; ++b) {
        const Vector3 c(0.25 * a, 0.25 * b, -0.5);
        const Vector3 x = pose.TransformPoint(c);
        if (std::abs(x.x() - 0.5) < 0.6 && std::abs(x.y()) < 1.0 && x.z() < 1.02) {
          out.emplace_back(c, pose.orientation.conjugate() * Vector3::UnitZ(), x.z() - 1.0);
        }
      }
    }
    return out;
  }
  const std::vector<ContactPoint>& ObjectSurfacePoints() const override { return surface_; }
  Vector3 ObjectCenter() const override { return Vector3::Zero(); }

 private:
  std::vector<ContactPoint> surface_;
};

TEST(SmoothPoses, WithTheWorldSmoothingKeepsTheObjectOutOfTheEnvironment) {
  // Over the pillar: up beside it, across its top 1 cm clear, down beside it. Smoothing rounds the corners of that
  // path, into the pillar, unless the world keeps the object out.
  std::vector<PlanStep> plan;
  for (int i = 0; i <= 40; ++i) {
    const double x = -1.5 + 0.1 * i;
    const double bottom = 1.01 - std::max(0.0, std::abs(x - 0.5) - 1.1);
    PlanStep s;
    s.object_pose = Pose(Vector3(x, 0, bottom + 0.5), Eigen::Quaterniond::Identity());
    s.robot_contacts = RobotContacts(1);
    plan.push_back(s);
  }
  const PillarWorld world;
  auto deepest = [&](const std::vector<Pose>& poses) {
    double d = 0.0;
    for (const Pose& p : poses) {
      for (const ContactPoint& c : world.EnvironmentContacts(p)) d = std::min(d, c.signed_distance);
    }
    return d;
  };
  ASSERT_GE(deepest([&] { std::vector<Pose> p; for (const auto& s : plan) p.push_back(s.object_pose); return p; }()), 0.0);
  const SmoothingResult blind = SmoothPoses(plan, 1.0, 1.0, SmoothingOptions{}, Deadline::After(10));
  ASSERT_TRUE(blind.solved);
  EXPECT_LT(deepest(blind.poses), -0.05) << "the test's arch does not straighten into the pillar";
  const SmoothingResult seeing = SmoothPoses(plan, 1.0, 1.0, SmoothingOptions{}, Deadline::After(10), &world);
  ASSERT_TRUE(seeing.solved) << seeing.message;
  EXPECT_GT(deepest(seeing.poses), -SmoothingOptions{}.penetration_depth) << seeing.message;
}

TEST(SmoothPoses, KeepsTheEndsAndTheRelocationsWhereTheyAre) {
  std::vector<PlanStep> plan = JaggedPush(10, 0.004);
  // A relocation at step 5: the object rests there for two steps.
  PlanStep rest = plan[5];
  rest.relocation = true;
  plan.insert(plan.begin() + 5, rest);
  plan[5].object_pose = plan[6].object_pose;
  const SmoothingResult smoothed = SmoothPoses(plan, 1.0, 1.0, SmoothingOptions{}, Deadline::After(10));
  ASSERT_TRUE(smoothed.solved);
  for (std::size_t i : {std::size_t{0}, std::size_t{5}, std::size_t{6}, plan.size() - 1}) {
    EXPECT_LT(PoseDistance(smoothed.poses[i], plan[i].object_pose, 1, 1), 1e-12) << "step " << i;
  }
}

TEST(TimeSteps, WithoutAccelerationLimitsEveryStepMeetsItsVelocityLimitExactly) {
  std::vector<Pose> poses;
  const double lengths[] = {0.02, 0.005, 0.013, 0.0, 0.03};
  double x = 0.0;
  poses.emplace_back(Vector3::Zero(), Eigen::Quaterniond::Identity());
  for (double l : lengths) {
    x += l;
    poses.emplace_back(Vector3(x, 0, 0), Eigen::Quaterniond::Identity());
  }
  // One rotating step: 0.2 rad at 0.5 rad/s takes longer than its translation.
  poses.emplace_back(Vector3(x + 0.01, 0, 0), Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Vector3::UnitZ())));
  TimingLimits limits;
  limits.speed = 0.1;
  limits.angular_speed = 0.5;
  limits.acceleration = 0.0;
  limits.angular_acceleration = 0.0;
  const TimingResult timed = TimeSteps(IntervalMotions(poses, {}), std::vector<double>(poses.size(), 0.0), limits,
                                       Deadline::After(10));
  const std::vector<double>& t = timed.timing.times;
  ASSERT_EQ(t.size(), poses.size());
  for (std::size_t i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(t[i + 1] - t[i], lengths[i] / 0.1) << "interval " << i;
  EXPECT_DOUBLE_EQ(t[6] - t[5], 0.2 / 0.5);
  EXPECT_DOUBLE_EQ(timed.peak_speed_ratio, 1.0);
}

TEST(TimeSteps, TheTightestStepMeetsTheVelocityLimitAndNoAccelerationExceedsItsLimit) {
  std::vector<Pose> poses;
  for (int i = 0; i <= 40; ++i) poses.emplace_back(Vector3(0.01 * i, 0, 0), Eigen::Quaterniond::Identity());
  TimingLimits limits;
  limits.speed = 0.05;
  limits.acceleration = 0.2;
  limits.smoothing = 0.0;
  const TimingResult timed = TimeSteps(IntervalMotions(poses, {}), std::vector<double>(poses.size(), 0.0), limits,
                                       Deadline::After(10));
  EXPECT_NEAR(timed.peak_speed_ratio, 1.0, 1e-9);
  EXPECT_LE(timed.peak_acceleration_ratio, 1.0 + 1e-9);
  // Over 0.4 m at 0.05 m/s with 0.2 m/s^2: the cruise time plus the ramps, 7.75 s + 2 x 0.25 s (within the
  // discrete accelerations' approximation).
  EXPECT_GT(timed.timing.Total(), 8.25 * 0.99);
  EXPECT_LT(timed.timing.Total(), 8.25 * 1.15);
}

TEST(TimeSteps, SmoothingTradesTimeForGentlerAccelerationsWithinTheLimits) {
  std::vector<Pose> poses;
  for (int i = 0; i <= 40; ++i) poses.emplace_back(Vector3(0.01 * i, 0, 0), Eigen::Quaterniond::Identity());
  const std::vector<IntervalMotion> motions = IntervalMotions(poses, {});
  auto squared_acceleration = [&](const StepTiming& t) {
    double sum = 0.0;
    for (const StepAcceleration& a : StepAccelerations(motions, t)) sum += a.linear.squaredNorm() * a.duration;
    return sum * std::pow(t.Total(), 3);  // time-normalised, as dexplan bench measures it
  };
  TimingLimits limits;
  limits.speed = 0.05;
  limits.acceleration = 0.2;
  limits.smoothing = 0.0;
  const TimingResult fastest = TimeSteps(motions, std::vector<double>(poses.size(), 0.0), limits, Deadline::After(10));
  limits.smoothing = 100.0;
  const TimingResult smooth = TimeSteps(motions, std::vector<double>(poses.size(), 0.0), limits, Deadline::After(10));
  EXPECT_LE(smooth.peak_speed_ratio, 1.0 + 1e-9);
  EXPECT_LE(smooth.peak_acceleration_ratio, 1.0 + 1e-9);
  EXPECT_GT(smooth.timing.Total(), fastest.timing.Total());
  EXPECT_LT(squared_acceleration(smooth.timing), 0.5 * squared_acceleration(fastest.timing));
}

TEST(TimeSteps, JointLimitsAndRelocationTimesCount) {
  std::vector<Pose> poses(4, Pose());
  poses[1].position.x() = 0.001;
  poses[2].position.x() = 0.001;  // rest: the relocation at step 2 moves the fingers only
  poses[3].position.x() = 0.002;
  std::vector<VectorX> joints(4, VectorX::Zero(2));
  joints[1] << 0.4, 0.0;  // 0.4 rad at 2 rad/s: 0.2 s, longer than 0.001 m at 0.1 m/s
  joints[2] = joints[1];
  joints[3] << 0.4, -0.1;
  TimingLimits limits;
  limits.acceleration = limits.angular_acceleration = limits.joint_acceleration = 0.0;
  std::vector<double> relocation(4, 0.0);
  relocation[2] = 1.5;
  const TimingResult timed = TimeSteps(IntervalMotions(poses, joints), relocation, limits, Deadline::After(10));
  const std::vector<double>& t = timed.timing.times;
  EXPECT_NEAR(t[1] - t[0], 0.2, 1e-12);
  EXPECT_NEAR(t[2] - t[1], 1.5, 1e-12);
  EXPECT_NEAR(t[3] - t[2], 0.05, 1e-12);
}

TEST(MaximumMarginForces, ASymmetricTwoFingerGraspGetsSymmetricForcesAwayFromSlipping) {
  MechanicsQuery query;
  query.robot_contacts = {ContactPoint(Vector3(-0.05, 0, 0), Vector3::UnitX()),
                          ContactPoint(Vector3(0.05, 0, 0), -Vector3::UnitX())};
  ObjectProperties object;
  object.robot_friction = 0.8;
  object.external_wrench_world << 0, 0, -1, 0, 0, 0;
  Mechanics::Capabilities capabilities;
  const StepForces forces = MaximumMarginForces(query, object, capabilities, ForceOptions{});
  ASSERT_TRUE(forces.found);
  ASSERT_EQ(forces.robot.size(), 2u);
  const Vector3& a = forces.robot[0];
  const Vector3& b = forces.robot[1];
  // Mirror images through the plane x = 0, together holding the weight.
  EXPECT_NEAR(a.x(), -b.x(), 1e-6);
  EXPECT_NEAR(a.y(), b.y(), 1e-6);
  EXPECT_NEAR(a.z(), b.z(), 1e-6);
  EXPECT_NEAR(a.z() + b.z(), 1.0, 1e-6);
  EXPECT_NEAR(a.y(), 0.0, 1e-6);
  // Squeezing to about the budget (a total normal force of 2): within it, the best is each normal 1 and each
  // tangential 1/2, a margin of atan(0.8) - atan(0.5). The minimum-norm weights at the bisection's shrinking spread
  // over the cone's edges, which squeezes a little more: a margin at least that, a squeeze not far past it.
  const double best = std::atan(0.8) - std::atan(0.5);
  EXPECT_GT(forces.margin, best - 0.02);
  EXPECT_GT(a.x(), 0.9);
  EXPECT_LT(a.x(), 1.5);
  EXPECT_NEAR(FrictionConeMargin(a, Vector3::UnitX(), 0.8), forces.margin, 1e-9);
}

TEST(MaximumMarginForces, SlidingContactsPushOnTheirConeEdgeAndStickingOnesInside) {
  // The box pushed along +x on the table by one finger at its back face: its corners slide.
  MechanicsQuery query;
  query.environment_contacts = BottomCorners();
  query.object_twist << 0.01, 0, 0, 0, 0, 0;
  query.environment_mode = ModeOfVelocity(query.environment_contacts, query.object_twist, 1e-3);
  query.robot_contacts = {ContactPoint(Vector3(-0.05, 0, 0), Vector3::UnitX())};
  ObjectProperties object;
  object.environment_friction = 0.3;
  object.robot_friction = 0.8;
  const StepForces forces = MaximumMarginForces(query, object, Mechanics::Capabilities{}, ForceOptions{});
  ASSERT_TRUE(forces.found);
  Vector3 total = Vector3::Zero();
  for (const Vector3& f : forces.environment) {
    total += f;
    if (f.norm() > 1e-9) {
      EXPECT_NEAR(-f.x() / f.z(), 0.3, 1e-6) << "sliding friction opposes the motion";
    }
  }
  total += forces.robot[0];
  EXPECT_NEAR(total.z(), 1.0, 1e-6);  // holds the weight
  EXPECT_NEAR(total.x(), 0.0, 1e-6);
  // The finger pushes straight: only the corners' friction to overcome, no tangential force needed.
  EXPECT_NEAR(forces.robot[0].x(), 0.3, 1e-6);
  EXPECT_NEAR(forces.margin, std::atan(0.8), 0.02);
}

}  // namespace
}  // namespace dexplan::ceres_trajectory
