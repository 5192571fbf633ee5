#pragma once
// The task design shared by extrinsic_dexterity and inhand (appendix I-C.2, II-A.4 to II-A.8):
// the features of Table I, rewards that are weighted sums of logistic functions of them, the action probabilities
// of equations 4 to 6 and the value estimate with the lambda rule. The two plugins differ only in their default
// reward weights. This file is compiled into each task plugin library (plugins never link each other).

#include <string>
#include <vector>

#include <dexplan/sdk/task.h>

namespace dexplan::tasks {

struct RewardDefaults {
  double travel_weight;
  double path_weight;
  double contact_change_weight;
  double environment_change_weight;
};

class LogisticTask : public Task {
 public:
  explicit LogisticTask(RewardDefaults defaults) : defaults_(defaults) {}

 protected:
  void DoDeclareParameters(ParameterSchema& schema) const override;
  void DoConfigure(const Config& config) override;
  Features DoLevel1Features(const PathSummary& path) const override;
  double DoLevel1Reward(const Features& features) const override;
  Features DoLevel2Features(const PathSummary& path) const override;
  double DoLevel2Reward(const Features& features) const override;
  std::vector<double> DoModeProbabilities(int num_modes, int previous_mode) const override;
  std::vector<double> DoRelocationTimestepWeights(int current_timestep, int last_feasible_timestep) const override;
  double DoContactCandidateWeight(const ContactCandidate& candidate) const override;
  double DoLevel1ValueEstimate(bool level2_passed_node) const override;
  double DoValueEstimateWeight(bool positive_reward_found) const override;

 private:
  struct Logistic {
    double k = 0.0, b = 0.0;
    /// 1 / (1 + exp(k x + b)): the fitted reward of a feature value x.
    double operator()(double x) const;
  };
  double GraspMeasure(const std::vector<ContactPoint>& fingertips, const std::vector<ContactPoint>& environment,
                      const Vector3& center) const;
  double ContactChangeRatio(const PathSummary& path) const;
  double AverageGraspMeasure(const PathSummary& path) const;

  RewardDefaults defaults_;
  double travel_weight_ = 0, path_weight_ = 0, contact_change_weight_ = 0, environment_change_weight_ = 0;
  Logistic travel_, path_, contact_change_, environment_change_, level2_contact_change_, grasp_;
  double level2_grasp_weight_ = 0.5;
  double grasp_length_ = 0.0;
  double same_mode_ = 0.5;
  double value_estimate_ = 0.1;
};

}  // namespace dexplan::tasks
