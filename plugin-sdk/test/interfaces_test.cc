// The non-virtual public methods of the interfaces check inputs and outputs around the plugin's Do... methods.
#include <limits>

#include <gtest/gtest.h>

#include "dexplan/sdk/mechanics.h"
#include "dexplan/sdk/robot.h"
#include "dexplan/sdk/task.h"

namespace dexplan {
namespace {

class TestRobot : public Robot {
 public:
  bool bad_output = false;
  bool throw_foreign = false;

 protected:
  void DoDeclareParameters(ParameterSchema& s) const override { s.AddInt("fingers", 2, "fingers").Range(1, 4); }
  void DoConfigure(const Config& c) override { fingers_ = static_cast<int>(c.GetInt("fingers")); }
  int DoNumFingers() const override { return fingers_; }
  int DoNumJoints() const override { return 3 * fingers_; }
  ContactModel DoFingerContactModel(int) const override { return ContactModel::kPoint; }
  std::vector<ContactPoint> DoPointContacts(const RobotContacts& c, const Pose&) const override {
    if (throw_foreign) throw std::out_of_range("vector::at");
    std::vector<ContactPoint> out;
    for (const auto& f : c.fingers) {
      if (f) out.push_back(*f);
    }
    if (bad_output && !out.empty()) out[0].normal = Vector3(0, 0, 2);
    return out;
  }
  std::optional<VectorX> DoInverseKinematics(const RobotContacts&, const Pose&) const override {
    return VectorX::Zero(bad_output ? 1 : 3 * fingers_);
  }
  std::vector<Vector3> DoForwardKinematics(const VectorX&) const override {
    return std::vector<Vector3>(static_cast<std::size_t>(fingers_), Vector3::Zero());
  }
  bool DoInCollision(const RobotContacts&, const Pose&, const WorldView&) const override { return false; }

 private:
  int fingers_ = 0;
};

template <class F>
std::string ErrorMessage(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return std::string(ErrorKindName(e.kind())) + ": " + e.what();
  }
  return "";
}

TEST(RobotInterface, ChecksInputsAndOutputs) {
  TestRobot robot;
  robot.Configure(Config());
  RobotContacts contacts(2);
  contacts.fingers[0] = ContactPoint(Vector3(1, 0, 0), Vector3(-1, 0, 0));
  EXPECT_EQ(robot.PointContacts(contacts, Pose()).size(), 1u);
  EXPECT_EQ(robot.NumJoints(), 6);
  EXPECT_EQ(robot.JointNames(), (std::vector<std::string>{"joint_0", "joint_1", "joint_2", "joint_3", "joint_4", "joint_5"}));

  const std::string wrong_size = ErrorMessage([&] { robot.PointContacts(RobotContacts(3), Pose()); });
  EXPECT_NE(wrong_size.find("contract violation: robot '"), std::string::npos) << wrong_size;
  EXPECT_NE(wrong_size.find("PointContacts: got contacts for 3 fingers, the robot has 2"), std::string::npos) << wrong_size;

  RobotContacts non_unit(2);
  non_unit.fingers[1] = ContactPoint(Vector3::Zero(), Vector3(0, 0, 3));
  EXPECT_NE(ErrorMessage([&] { robot.IsReachable(non_unit, Pose()); }).find("normal is not a unit vector"),
            std::string::npos);
  Pose bad_pose;
  bad_pose.orientation.coeffs() << 0, 0, 0, 2;
  EXPECT_NE(ErrorMessage([&] { robot.InverseKinematics(contacts, bad_pose); }).find("invalid object pose"),
            std::string::npos);

  robot.bad_output = true;
  EXPECT_NE(ErrorMessage([&] { robot.PointContacts(contacts, Pose()); }).find("non-unit contact"), std::string::npos);
  EXPECT_NE(ErrorMessage([&] { robot.InverseKinematics(contacts, Pose()); }).find("returned 1 joint values for 6 joints"),
            std::string::npos);
  EXPECT_NE(ErrorMessage([&] { robot.ForwardKinematics(VectorX::Zero(2)); }).find("got 2 joint values for 6 joints"),
            std::string::npos);
}

TEST(RobotInterface, ForeignExceptionsBecomePluginErrors) {
  TestRobot robot;
  robot.Configure(Config());
  robot.throw_foreign = true;
  RobotContacts contacts(2);
  const std::string m = ErrorMessage([&] { robot.PointContacts(contacts, Pose()); });
  EXPECT_NE(m.find("plugin failure: robot '"), std::string::npos) << m;
  EXPECT_NE(m.find("threw std::out_of_range from DoPointContacts: vector::at"), std::string::npos) << m;
}

TEST(RobotInterface, OptionalPartsMustBeDeclared) {
  TestRobot robot;
  robot.Configure(Config());
  Rng rng(1);
  EXPECT_NE(ErrorMessage([&] { robot.SampleContacts(Pose(), {}, RobotContacts(2), rng); }).find("has no contact sampler"),
            std::string::npos);
  // The default reachable-points scan asks the robot's own reachability for each point.
  const std::vector<ContactPoint> points = {ContactPoint(Vector3(0, 0, 1), Vector3(0, 0, -1))};
  EXPECT_EQ(robot.ReachableSurfacePoints(0, Pose(), points), std::vector<int>{0});
  EXPECT_NE(ErrorMessage([&] { robot.ReachableSurfacePoints(5, Pose(), points); }).find("finger 5 does not exist"),
            std::string::npos);
}

TEST(RobotInterface, RelocationsPlaceNewFingersFirst) {
  RelocationRequest r;
  r.from = RobotContacts(4);
  r.to = RobotContacts(4);
  const ContactPoint c(Vector3(0, 0, 0), Vector3(0, 0, 1));
  r.from.fingers[0] = c;  // moves
  r.to.fingers[0] = ContactPoint(Vector3(1, 0, 0), Vector3(0, 0, 1));
  r.to.fingers[2] = c;    // placed from rest
  r.from.fingers[3] = c;  // released
  r.to.fingers[1] = c;    // placed from rest
  EXPECT_EQ(RelocationOrder(r), (std::vector<int>{1, 2, 0, 3}));
  EXPECT_FALSE(LiftsBeforePlacing(r, RelocationOrder(r)));
  // Lifting first: the placed fingers last, and the search must then check the staying fingers alone.
  EXPECT_EQ(RelocationOrder(r, false), (std::vector<int>{0, 3, 1, 2}));
  EXPECT_TRUE(LiftsBeforePlacing(r, RelocationOrder(r, false)));
  // A finger that keeps its contact lifts nothing.
  RelocationRequest keep;
  keep.from = RobotContacts(2);
  keep.to = RobotContacts(2);
  keep.from.fingers[0] = keep.to.fingers[0] = c;
  keep.to.fingers[1] = c;
  EXPECT_FALSE(LiftsBeforePlacing(keep, {0, 1}));
}

TEST(PluginBase, ConfigureOnceAndBeforeUse) {
  TestRobot robot;
  EXPECT_NE(ErrorMessage([&] { robot.NumFingers(); }).find("NumFingers: called before Configure"), std::string::npos);
  robot.Configure(Config());
  EXPECT_NE(ErrorMessage([&] { robot.Configure(Config()); }).find("Configure: called twice"), std::string::npos);
}

class UniformTask : public Task {
 public:
  bool unnormalised = false;

 protected:
  Features DoLevel1Features(const PathSummary& p) const override {
    return {{"path_size", static_cast<double>(p.object_poses.size())}};
  }
  double DoLevel1Reward(const Features& f) const override { return FeatureValue(f, "path_size") > 1 ? 1.5 : 0.5; }
  Features DoLevel2Features(const PathSummary&) const override { return {}; }
  double DoLevel2Reward(const Features&) const override { return 0.0; }
  std::vector<double> DoModeProbabilities(int n, int) const override {
    return std::vector<double>(static_cast<std::size_t>(n), unnormalised ? 1.0 : 1.0 / n);
  }
  std::vector<double> DoRelocationTimestepWeights(int c, int t) const override {
    return std::vector<double>(static_cast<std::size_t>(t + 1 - c), 1.0);
  }
  double DoLevel1ValueEstimate(bool passed) const override { return passed ? 0.1 : 0.0; }
  double DoValueEstimateWeight(bool found) const override { return found ? 1.0 : 0.0; }
};

TEST(TaskInterface, ChecksProbabilitiesAndRewards) {
  UniformTask task;
  task.Configure(Config());
  EXPECT_EQ(task.ModeProbabilities(4, 2).size(), 4u);
  EXPECT_EQ(task.ChildProbabilities(3), (std::vector<double>{1.0 / 3, 1.0 / 3, 1.0 / 3}));
  EXPECT_EQ(task.RelocationTimestepWeights(2, 5).size(), 4u);
  EXPECT_NE(ErrorMessage([&] { task.ModeProbabilities(3, 3); }).find("bad arguments"), std::string::npos);
  task.unnormalised = true;
  EXPECT_NE(ErrorMessage([&] { task.ModeProbabilities(4, 0); }).find("sum to 4"), std::string::npos);
  PathSummary path;
  path.object_poses.resize(2);
  EXPECT_NE(ErrorMessage([&] { task.Level1Features(path); }).find("environment contacts are not given"),
            std::string::npos);
  path.environment_contacts.resize(2);
  const Features f = task.Level1Features(path);
  EXPECT_NE(ErrorMessage([&] { task.Level1Reward(f); }).find("returned 1.5"), std::string::npos);
  EXPECT_NE(ErrorMessage([&] { FeatureValue(f, "nope"); }).find("feature 'nope' is missing (features: path_size)"),
            std::string::npos);
}

class FreeMechanics : public Mechanics {
 protected:
  MechanicsResult DoCheckStep(const MechanicsQuery& q, const ObjectProperties&) const override {
    MechanicsResult r;
    r.feasible = q.environment_mode.size() == 0 || q.environment_mode.IsCsOnly() ||
                 q.environment_mode.sliding[0].IsSticking();
    return r;
  }
};

TEST(MechanicsInterface, ChecksTheQueryAndRelocationDefaultsToStickingAtRest) {
  FreeMechanics m;
  m.Configure(Config());
  MechanicsQuery q;
  q.environment_contacts.emplace_back(Vector3::Zero(), Vector3::UnitZ());
  EXPECT_NE(ErrorMessage([&] { m.CheckStep(q, ObjectProperties{}); }).find("the contact mode has 0 entries for 1"),
            std::string::npos);
  q.environment_mode = ContactMode(std::vector<ContactState>{ContactState::kContacting}, {SlidingDirection{1, 0}});
  EXPECT_FALSE(m.CheckStep(q, ObjectProperties{}).feasible);
  EXPECT_TRUE(m.CheckRelocation(q, ObjectProperties{}).feasible);  // the default makes every contact stick
  q.object_twist[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(ErrorMessage([&] { m.CheckStep(q, ObjectProperties{}); }).find("the object twist is not finite"),
            std::string::npos);
  EXPECT_EQ(q.environment_mode.ToString(), "0|+0");
}

}  // namespace
}  // namespace dexplan
