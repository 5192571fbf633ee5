// extrinsic_dexterity and inhand through the real loader: features, rewards, priors and value estimates.
#include <cmath>
#include <numeric>

#include <gtest/gtest.h>

#include <dexplan/sdk/plugin_library.h>
#include <dexplan/sdk/task.h>

namespace dexplan {
namespace {

PluginPtr<Task> Make(const char* library, const char* id, const Config& config = Config()) {
  auto task = PluginLibrary::Load(library)->CreateAs<Task>(id);
  task->Configure(config);
  return task;
}

double Logistic(double k, double x, double b) { return 1.0 / (1.0 + std::exp(k * x + b)); }

// A straight 2-unit push in 5 states, one finger placed once, the box on a table all along.
PathSummary Push() {
  PathSummary p;
  for (int i = 0; i < 5; ++i) {
    p.object_poses.emplace_back(Vector3(0.5 * i, 0, 0.5), Eigen::Quaterniond::Identity());
    p.environment_contacts.push_back(std::vector<ContactPoint>(4, ContactPoint(Vector3(0, 0, -0.5), Vector3::UnitZ())));
  }
  p.start = p.object_poses.front();
  p.goal = p.object_poses.back();
  p.num_fingers = 1;
  ContactPlacement placement;
  placement.timestep = 0;
  placement.surface_points = {3};
  placement.contacts = RobotContacts(1);
  placement.contacts.fingers[0] = ContactPoint(Vector3(-0.5, 0, 0), Vector3::UnitX());
  p.robot_path = {placement};
  p.last_feasible_timestep = 4;
  return p;
}

TEST(TaskPlugins, Level1FeaturesAndReward) {
  auto task = Make(EXTRINSIC_DEXTERITY_LIBRARY, "extrinsic_dexterity");
  const PathSummary path = Push();
  const Features f = task->Level1Features(path);
  EXPECT_DOUBLE_EQ(FeatureValue(f, "path_size"), 5);
  EXPECT_DOUBLE_EQ(FeatureValue(f, "object_travel_distance_ratio"), 1.0);
  EXPECT_DOUBLE_EQ(FeatureValue(f, "robot_contact_change_ratio"), 1.0 / 4);  // one placement over 4 steps
  EXPECT_DOUBLE_EQ(FeatureValue(f, "number_environment_contact_changes"), 0);
  const double expected = (0.4 * Logistic(3.39617221, 1.0, -7.59164285) + 0.3 * Logistic(0.64872688, 5, -4.52948518) +
                           0.4 * Logistic(11.14845406, 0.25, -4.59804752)) /
                          1.1;
  EXPECT_NEAR(task->Level1Reward(f), expected, 1e-12);
  // A detour is worse.
  PathSummary detour = path;
  detour.object_poses[2].position.y() = 2.0;
  EXPECT_LT(task->Level1Reward(task->Level1Features(detour)), task->Level1Reward(f));
}

TEST(TaskPlugins, InhandWeightsItsRewardDifferently) {
  auto inhand = Make(INHAND_LIBRARY, "inhand");
  const Features f = inhand->Level1Features(Push());
  const double expected = 0.4 * Logistic(3.39617221, 1.0, -7.59164285) + 0.4 * Logistic(0.64872688, 5, -4.52948518) +
                          0.2 * Logistic(11.14845406, 0.25, -4.59804752);
  EXPECT_NEAR(inhand->Level1Reward(f), expected, 1e-12);
}

TEST(TaskPlugins, Level2RewardPrefersFewerRelocationsAndGraspsNearTheCentre) {
  Config grasp = Config::Map();
  grasp.Set("grasp_characteristic_length", Config::Double(1.0));
  auto task = Make(EXTRINSIC_DEXTERITY_LIBRARY, "extrinsic_dexterity", grasp);
  PathSummary one = Push();
  PathSummary three = Push();
  for (int t : {1, 2}) {
    ContactPlacement p = three.robot_path.front();
    p.timestep = t;
    p.surface_points = {t + 10};
    three.robot_path.push_back(p);
  }
  const Features f1 = task->Level2Features(one), f3 = task->Level2Features(three);
  EXPECT_GT(task->Level2Reward(f1), task->Level2Reward(f3));
  // The grasp centroid of the finger and the 4 table contacts, relative to the centre.
  const Vector3 centroid = (Vector3(-0.5, 0, 0) + 4 * Vector3(0, 0, -0.5)) / 5;
  EXPECT_NEAR(FeatureValue(f1, "grasp_centroid_distance"), centroid.norm(), 1e-12);
  ContactCandidate near, far;
  near.contacts = RobotContacts(1);
  near.contacts.fingers[0] = ContactPoint(Vector3(0.1, 0, 0), Vector3::UnitX());
  far = near;
  far.contacts.fingers[0]->position = Vector3(2, 0, 0);
  EXPECT_GT(task->ContactCandidateWeight(near), task->ContactCandidateWeight(far));
  // Without a grasp length the grasp plays no part.
  auto plain = Make(EXTRINSIC_DEXTERITY_LIBRARY, "extrinsic_dexterity");
  EXPECT_DOUBLE_EQ(plain->ContactCandidateWeight(far), 1.0);
  EXPECT_THROW(FeatureValue(plain->Level2Features(one), "grasp_centroid_distance"), ContractError);
}

TEST(TaskPlugins, ActionPriorsAndValueEstimates) {
  auto task = Make(EXTRINSIC_DEXTERITY_LIBRARY, "extrinsic_dexterity");
  EXPECT_EQ(task->ModeProbabilities(5, 2), (std::vector<double>{0.125, 0.125, 0.5, 0.125, 0.125}));  // equation 4
  EXPECT_EQ(task->ModeProbabilities(4, -1), (std::vector<double>{0.25, 0.25, 0.25, 0.25}));
  const auto w = task->RelocationTimestepWeights(3, 6);  // candidates 4, 5, 6, 7: equation 6
  ASSERT_EQ(w.size(), 4u);
  EXPECT_DOUBLE_EQ(w[0], 0.125);
  EXPECT_DOUBLE_EQ(w[3], 0.625);
  EXPECT_DOUBLE_EQ(std::accumulate(w.begin(), w.end(), 0.0), 1.0);
  EXPECT_DOUBLE_EQ(task->Level1ValueEstimate(true), 0.1);
  EXPECT_DOUBLE_EQ(task->Level1ValueEstimate(false), 0.0);
  EXPECT_DOUBLE_EQ(task->ValueEstimateWeight(false), 0.0);  // lambda
  EXPECT_DOUBLE_EQ(task->ValueEstimateWeight(true), 1.0);
  EXPECT_DOUBLE_EQ(task->Level2ValueEstimate(), 0.0);
}

TEST(TaskPlugins, RewardWeightsCannotAllBeZero) {
  Config zero = Config::Map();
  for (const char* k : {"travel_weight", "path_weight", "contact_change_weight", "environment_change_weight"}) {
    zero.Set(k, Config::Double(0.0));
  }
  auto task = PluginLibrary::Load(INHAND_LIBRARY)->CreateAs<Task>("inhand");
  EXPECT_THROW(task->Configure(zero), ConfigError);
}

}  // namespace
}  // namespace dexplan
