#include "logistic_task.h"

#include <cmath>

#include <dexplan/sdk/math.h>

namespace dexplan::tasks {

namespace {
Eigen::VectorXd Pair(double k, double b) { return Eigen::Vector2d(k, b); }
}  // namespace

double LogisticTask::Logistic::operator()(double x) const { return 1.0 / (1.0 + std::exp(k * x + b)); }

void LogisticTask::DoDeclareParameters(ParameterSchema& s) const {
  s.AddDouble("travel_weight", defaults_.travel_weight, "Level-1 reward weight of the object travel distance ratio")
      .Range(0, 100);
  s.AddDouble("path_weight", defaults_.path_weight, "Level-1 reward weight of the path size").Range(0, 100);
  s.AddDouble("contact_change_weight", defaults_.contact_change_weight,
              "Level-1 reward weight of the robot contact change ratio")
      .Range(0, 100);
  s.AddDouble("environment_change_weight", defaults_.environment_change_weight,
              "Level-1 reward weight of the number of environment contact changes")
      .Range(0, 100);
  // The logistic fits y = 1 / (1 + exp(k x + b)) of hand-labelled feature values (appendix I-C.2).
  s.AddVector("travel_logistic", Pair(3.39617221, -7.59164285), "[k, b] of the travel-distance-ratio reward").Size(2);
  s.AddVector("path_logistic", Pair(0.64872688, -4.52948518), "[k, b] of the path-size reward").Size(2);
  s.AddVector("contact_change_logistic", Pair(11.14845406, -4.59804752), "[k, b] of the Level-1 contact-change reward")
      .Size(2);
  s.AddVector("environment_change_logistic", Pair(1.31, -4.41), "[k, b] of the environment-contact-change reward")
      .Size(2);
  s.AddVector("level2_contact_change_logistic", Pair(10.80772595, -4.59511985),
              "[k, b] of the Level-2 contact-change reward")
      .Size(2);
  s.AddVector("grasp_logistic", Pair(6.90675, -6.90675), "[k, b] of the grasp-centroid reward and sampling weight")
      .Size(2);
  s.AddDouble("level2_grasp_weight", 0.5, "Level-2 reward weight of the grasp centroid distance (when enabled)")
      .Range(0, 1);
  s.AddDouble("grasp_characteristic_length", 0.0,
              "length that normalises the grasp centroid distance; 0 leaves the grasp out of rewards and sampling")
      .Unit("m")
      .Range(0, 1e6);
  s.AddDouble("same_mode_probability", 0.5, "equation 4: prior of keeping the previous contact mode").Range(0, 1);
  s.AddDouble("value_estimate", 0.1, "Level-1 value estimate of a node a Level-2 search got past").Range(0, 1);
}

void LogisticTask::DoConfigure(const Config& c) {
  travel_weight_ = c.GetDouble("travel_weight");
  path_weight_ = c.GetDouble("path_weight");
  contact_change_weight_ = c.GetDouble("contact_change_weight");
  environment_change_weight_ = c.GetDouble("environment_change_weight");
  if (travel_weight_ + path_weight_ + contact_change_weight_ + environment_change_weight_ <= 0.0) {
    throw ConfigError(c.At("travel_weight").location(), "the Level-1 reward weights cannot all be 0");
  }
  auto logistic = [&](const char* key) {
    const Eigen::VectorXd v = c.GetVector(key);
    return Logistic{v[0], v[1]};
  };
  travel_ = logistic("travel_logistic");
  path_ = logistic("path_logistic");
  contact_change_ = logistic("contact_change_logistic");
  environment_change_ = logistic("environment_change_logistic");
  level2_contact_change_ = logistic("level2_contact_change_logistic");
  grasp_ = logistic("grasp_logistic");
  level2_grasp_weight_ = c.GetDouble("level2_grasp_weight");
  grasp_length_ = c.GetDouble("grasp_characteristic_length");
  same_mode_ = c.GetDouble("same_mode_probability");
  value_estimate_ = c.GetDouble("value_estimate");
}

double LogisticTask::GraspMeasure(const std::vector<ContactPoint>& fingertips,
                                  const std::vector<ContactPoint>& environment, const Vector3& center) const {
  Vector3 sum = Vector3::Zero();
  std::size_t n = 0;
  for (const auto& p : fingertips) sum += p.position, ++n;
  for (const auto& p : environment) sum += p.position, ++n;
  if (n == 0) return 0.0;
  return (sum / static_cast<double>(n) - center).norm() / grasp_length_;
}

// Finger contact changes per finger per step of the trajectory (the normalisation the logistic fits were made
// with; appendix I-C.2): a finger changes when its surface point differs between consecutive placements, the
// first placement (from no contact) included.
double LogisticTask::ContactChangeRatio(const PathSummary& path) const {
  if (path.num_fingers == 0 || path.robot_path.empty()) return 0.0;
  double changes = 0.0;
  std::vector<int> before(static_cast<std::size_t>(path.num_fingers), -1);
  for (const auto& placement : path.robot_path) {
    for (std::size_t f = 0; f < before.size() && f < placement.surface_points.size(); ++f) {
      changes += placement.surface_points[f] != before[f] ? 1.0 : 0.0;
    }
    before = placement.surface_points;
    before.resize(static_cast<std::size_t>(path.num_fingers), -1);
  }
  const double steps = std::max<double>(1.0, static_cast<double>(path.object_poses.size()) - 1.0);
  return changes / path.num_fingers / steps;
}

double LogisticTask::AverageGraspMeasure(const PathSummary& path) const {
  double total = 0.0;
  int count = 0;
  for (const auto& placement : path.robot_path) {
    std::vector<ContactPoint> tips;
    for (const auto& f : placement.contacts.fingers) {
      if (f) tips.push_back(*f);
    }
    if (tips.empty()) continue;
    const auto t = static_cast<std::size_t>(std::max(0, placement.timestep));
    const auto& env = t < path.environment_contacts.size() ? path.environment_contacts[t] : std::vector<ContactPoint>{};
    total += GraspMeasure(tips, env, path.object_center);
    ++count;
  }
  return count > 0 ? total / count : 0.0;
}

Features LogisticTask::DoLevel1Features(const PathSummary& path) const {
  double travelled = 0.0;
  int environment_changes = 0;
  for (std::size_t i = 1; i < path.object_poses.size(); ++i) {
    travelled += PoseDistance(path.object_poses[i - 1], path.object_poses[i], path.translation_weight,
                              path.rotation_weight);
    environment_changes += path.environment_contacts[i - 1].size() != path.environment_contacts[i].size() ? 1 : 0;
  }
  const double direct = PoseDistance(path.start, path.goal, path.translation_weight, path.rotation_weight);
  Features f = {{"path_size", static_cast<double>(path.object_poses.size())},
                {"object_travel_distance_ratio", direct > 1e-9 ? travelled / direct : 1.0},
                {"robot_contact_change_ratio", ContactChangeRatio(path)},
                {"number_environment_contact_changes", static_cast<double>(environment_changes)}};
  if (grasp_length_ > 0) f.push_back({"grasp_centroid_distance", AverageGraspMeasure(path)});
  return f;
}

double LogisticTask::DoLevel1Reward(const Features& f) const {
  const double weighted = travel_weight_ * travel_(FeatureValue(f, "object_travel_distance_ratio")) +
                          path_weight_ * path_(FeatureValue(f, "path_size")) +
                          contact_change_weight_ * contact_change_(FeatureValue(f, "robot_contact_change_ratio")) +
                          environment_change_weight_ *
                              environment_change_(FeatureValue(f, "number_environment_contact_changes"));
  // Normalised by the weights so that the reward stays in [0, 1].
  return weighted / (travel_weight_ + path_weight_ + contact_change_weight_ + environment_change_weight_);
}

Features LogisticTask::DoLevel2Features(const PathSummary& path) const {
  Features f = {{"robot_contact_change_ratio", ContactChangeRatio(path)}};
  if (grasp_length_ > 0) f.push_back({"grasp_centroid_distance", AverageGraspMeasure(path)});
  return f;
}

double LogisticTask::DoLevel2Reward(const Features& f) const {
  const double changes = level2_contact_change_(FeatureValue(f, "robot_contact_change_ratio"));
  if (grasp_length_ <= 0) return changes;
  const double grasp = grasp_(FeatureValue(f, "grasp_centroid_distance"));
  return (1.0 - level2_grasp_weight_) * changes + level2_grasp_weight_ * grasp;
}

std::vector<double> LogisticTask::DoModeProbabilities(int num_modes, int previous_mode) const {
  const auto n = static_cast<std::size_t>(num_modes);
  if (previous_mode < 0 || num_modes == 1) return std::vector<double>(n, 1.0 / num_modes);
  std::vector<double> p(n, (1.0 - same_mode_) / (num_modes - 1));
  p[static_cast<std::size_t>(previous_mode)] = same_mode_;
  return p;
}

std::vector<double> LogisticTask::DoRelocationTimestepWeights(int current, int t_max) const {
  // Equation 6 over the candidates current+1 .. t_max+1: keep the contacts as long as they work.
  const auto n = static_cast<std::size_t>(t_max + 1 - current);
  std::vector<double> w(n, 0.5 / static_cast<double>(n));
  w[n - 1] += 0.5;
  return w;
}

double LogisticTask::DoContactCandidateWeight(const ContactCandidate& candidate) const {
  if (grasp_length_ <= 0) return 1.0;
  std::vector<ContactPoint> tips;
  for (const auto& f : candidate.contacts.fingers) {
    if (f) tips.push_back(*f);
  }
  return grasp_(GraspMeasure(tips, candidate.environment_contacts, candidate.object_center));
}

double LogisticTask::DoLevel1ValueEstimate(bool level2_passed_node) const {
  return level2_passed_node ? value_estimate_ : 0.0;
}

double LogisticTask::DoValueEstimateWeight(bool positive_reward_found) const { return positive_reward_found ? 1.0 : 0.0; }

}  // namespace dexplan::tasks
