// @NAME@: a dexplan task plugin, made from the dexplan task template.
//
// As it stands it is a complete task design for moving an object with few relocations: the features of the
// appendix's Table I that need no task knowledge, logistic rewards, the action probabilities of equations 4 and 6,
// and the value estimate with the lambda rule. Change the features and rewards to shape the plans you want.
// Build, then check it:
//   cmake -S . -B build && cmake --build build && ctest --test-dir build
#include <cmath>

#include <dexplan/sdk/task.h>

namespace {

double Logistic(double k, double x, double b) { return 1.0 / (1.0 + std::exp(k * x + b)); }

class @CLASS@ : public dexplan::Task {
 protected:
  // Declare every parameter: type, default, unit, range, one line of documentation.
  void DoDeclareParameters(dexplan::ParameterSchema& schema) const override {
    schema.AddDouble("same_mode_probability", 0.5, "equation 4: prior of keeping the previous contact mode").Range(0, 1);
    schema.AddDouble("value_estimate", 0.1, "Level-1 value estimate of a node a Level-2 search got past").Range(0, 1);
  }

  void DoConfigure(const dexplan::Config& config) override {
    same_mode_ = config.GetDouble("same_mode_probability");
    value_estimate_ = config.GetDouble("value_estimate");
  }

  // The Level-1 features of a plan: here the path size, the object's travel distance relative to the straight
  // start-goal distance, and the robot contact changes per finger.
  dexplan::Features DoLevel1Features(const dexplan::PathSummary& path) const override {
    double travelled = 0.0;
    for (std::size_t i = 1; i < path.object_poses.size(); ++i) {
      travelled += Distance(path, path.object_poses[i - 1], path.object_poses[i]);
    }
    const double direct = std::max(1e-9, Distance(path, path.start, path.goal));
    return {{"path_size", static_cast<double>(path.object_poses.size())},
            {"travel_distance_ratio", travelled / direct},
            {"contact_change_ratio", ContactChanges(path)}};
  }

  // The Level-1 reward in [0, 1]: a weighted sum of logistic functions fitted to hand-labelled feature values.
  double DoLevel1Reward(const dexplan::Features& f) const override {
    const double r_travel = Logistic(3.4, dexplan::FeatureValue(f, "travel_distance_ratio"), -7.6);
    const double r_size = Logistic(0.65, dexplan::FeatureValue(f, "path_size"), -4.5);
    const double r_changes = Logistic(11.1, dexplan::FeatureValue(f, "contact_change_ratio"), -4.6);
    return (0.4 * r_travel + 0.3 * r_size + 0.3 * r_changes);
  }

  // The Level-2 features of a robot-contact plan.
  dexplan::Features DoLevel2Features(const dexplan::PathSummary& path) const override {
    return {{"contact_change_ratio", ContactChanges(path)}};
  }

  // The Level-2 reward in [0, 1]: fewer relocations are better.
  double DoLevel2Reward(const dexplan::Features& f) const override {
    return Logistic(10.8, dexplan::FeatureValue(f, "contact_change_ratio"), -4.6);
  }

  // Equation 4: prefer the previous contact mode; share the rest evenly.
  std::vector<double> DoModeProbabilities(int num_modes, int previous_mode) const override {
    if (previous_mode < 0 || num_modes == 1) return std::vector<double>(static_cast<std::size_t>(num_modes), 1.0 / num_modes);
    std::vector<double> p(static_cast<std::size_t>(num_modes), (1.0 - same_mode_) / (num_modes - 1));
    p[static_cast<std::size_t>(previous_mode)] = same_mode_;
    return p;
  }

  // Equation 6: weights of relocating at timesteps current+1 .. t_max+1; the last (relocate only when the
  // contacts stop working) gets an extra half.
  std::vector<double> DoRelocationTimestepWeights(int current, int t_max) const override {
    const std::size_t n = static_cast<std::size_t>(t_max + 1 - current);  // at least 1
    std::vector<double> w(n, 0.5 / static_cast<double>(n));
    w[n - 1] += 0.5;
    return w;
  }

  // The value estimate of a Level-1 node: positive once a Level-2 search got past it.
  double DoLevel1ValueEstimate(bool level2_passed_node) const override { return level2_passed_node ? value_estimate_ : 0.0; }

  // Lambda: ignore value estimates until a positive reward has been found.
  double DoValueEstimateWeight(bool positive_reward_found) const override { return positive_reward_found ? 1.0 : 0.0; }

 private:
  static double Distance(const dexplan::PathSummary& path, const dexplan::Pose& a, const dexplan::Pose& b) {
    return path.translation_weight * (a.position - b.position).norm() +
           path.rotation_weight * a.orientation.angularDistance(b.orientation);
  }

  static double ContactChanges(const dexplan::PathSummary& path) {
    if (path.num_fingers == 0) return 0.0;
    double changes = 0.0;
    for (std::size_t k = 1; k < path.robot_path.size(); ++k) {
      const auto& before = path.robot_path[k - 1].surface_points;
      const auto& after = path.robot_path[k].surface_points;
      for (std::size_t f = 0; f < before.size() && f < after.size(); ++f) changes += before[f] != after[f] ? 1.0 : 0.0;
    }
    return changes / path.num_fingers;
  }

  double same_mode_ = 0.5;
  double value_estimate_ = 0.1;
};

}  // namespace

DEXPLAN_EXPORT_PLUGIN(@NAME@, dexplan::Task, @CLASS@, "0.1.0")
