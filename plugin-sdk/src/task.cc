#include "dexplan/sdk/task.h"

#include <cmath>

DEXPLAN_SDK_NAMESPACE_BEGIN

double FeatureValue(const Features& features, const std::string& name) {
  for (const auto& f : features) {
    if (f.name == name) return f.value;
  }
  std::vector<std::string> names;
  for (const auto& f : features) names.push_back(f.name);
  throw ContractError("feature '" + name + "' is missing (features: " + JoinNames(names) + ")");
}

Task::Task() : Plugin(kInterfaceName) {}
Task::~Task() = default;

void Task::CheckProbabilities(const char* method, const std::vector<double>& p, std::size_t expected_size,
                              bool normalised) const {
  if (p.size() != expected_size) {
    ContractViolation(method, "returned " + std::to_string(p.size()) + " values, expected " +
                                  std::to_string(expected_size));
  }
  double total = 0.0;
  for (double v : p) {
    if (!(v >= 0.0) || !std::isfinite(v)) ContractViolation(method, "returned a negative or non-finite value");
    total += v;
  }
  if (!(total > 0.0)) ContractViolation(method, "returned all zeros");
  if (normalised && std::abs(total - 1.0) > 1e-9) {
    ContractViolation(method, "returned probabilities that sum to " + std::to_string(total) + ", not 1");
  }
}

void Task::CheckUnitInterval(const char* method, double value) const {
  if (!(value >= 0.0 && value <= 1.0)) {
    ContractViolation(method, "returned " + std::to_string(value) + ", outside [0, 1]");
  }
}

void Task::CheckFeatures(const char* method, const Features& features) const {
  for (const auto& f : features) {
    if (f.name.empty() || std::isnan(f.value)) ContractViolation(method, "returned an unnamed or NaN feature");
  }
}

Features Task::Level1Features(const PathSummary& path) const {
  RequireConfigured("Level1Features");
  if (path.object_poses.empty()) ContractViolation("Level1Features", "the object path is empty");
  if (path.environment_contacts.size() != path.object_poses.size()) {
    ContractViolation("Level1Features", "environment contacts are not given for every pose");
  }
  Features f = Guarded("DoLevel1Features", [&] { return DoLevel1Features(path); });
  CheckFeatures("Level1Features", f);
  return f;
}

double Task::Level1Reward(const Features& features) const {
  RequireConfigured("Level1Reward");
  const double r = Guarded("DoLevel1Reward", [&] { return DoLevel1Reward(features); });
  CheckUnitInterval("Level1Reward", r);
  return r;
}

Features Task::Level2Features(const PathSummary& path) const {
  RequireConfigured("Level2Features");
  if (path.object_poses.empty()) ContractViolation("Level2Features", "the object path is empty");
  if (path.environment_contacts.size() != path.object_poses.size()) {
    ContractViolation("Level2Features", "environment contacts are not given for every pose");
  }
  Features f = Guarded("DoLevel2Features", [&] { return DoLevel2Features(path); });
  CheckFeatures("Level2Features", f);
  return f;
}

double Task::Level2Reward(const Features& features) const {
  RequireConfigured("Level2Reward");
  const double r = Guarded("DoLevel2Reward", [&] { return DoLevel2Reward(features); });
  CheckUnitInterval("Level2Reward", r);
  return r;
}

std::vector<double> Task::ModeProbabilities(int num_modes, int previous_mode) const {
  RequireConfigured("ModeProbabilities");
  if (num_modes < 1 || previous_mode < -1 || previous_mode >= num_modes) {
    ContractViolation("ModeProbabilities", "bad arguments num_modes = " + std::to_string(num_modes) +
                                               ", previous_mode = " + std::to_string(previous_mode));
  }
  auto p = Guarded("DoModeProbabilities", [&] { return DoModeProbabilities(num_modes, previous_mode); });
  CheckProbabilities("ModeProbabilities", p, static_cast<std::size_t>(num_modes), true);
  return p;
}

std::vector<double> Task::ChildProbabilities(int num_children) const {
  RequireConfigured("ChildProbabilities");
  if (num_children < 1) ContractViolation("ChildProbabilities", "num_children must be positive");
  auto p = Guarded("DoChildProbabilities", [&] { return DoChildProbabilities(num_children); });
  CheckProbabilities("ChildProbabilities", p, static_cast<std::size_t>(num_children), true);
  return p;
}

std::vector<double> Task::RelocationTimestepWeights(int current_timestep, int last_feasible_timestep) const {
  RequireConfigured("RelocationTimestepWeights");
  if (current_timestep < 0 || last_feasible_timestep < current_timestep) {
    ContractViolation("RelocationTimestepWeights",
                      "bad arguments current_timestep = " + std::to_string(current_timestep) +
                          ", last_feasible_timestep = " + std::to_string(last_feasible_timestep));
  }
  auto w = Guarded("DoRelocationTimestepWeights",
                   [&] { return DoRelocationTimestepWeights(current_timestep, last_feasible_timestep); });
  CheckProbabilities("RelocationTimestepWeights", w,
                     static_cast<std::size_t>(last_feasible_timestep + 1 - current_timestep), false);
  return w;
}

double Task::ContactCandidateWeight(const ContactCandidate& candidate) const {
  RequireConfigured("ContactCandidateWeight");
  const double w = Guarded("DoContactCandidateWeight", [&] { return DoContactCandidateWeight(candidate); });
  if (!(w >= 0.0) || !std::isfinite(w)) ContractViolation("ContactCandidateWeight", "returned a negative or non-finite weight");
  return w;
}

double Task::Level1ValueEstimate(bool level2_passed_node) const {
  RequireConfigured("Level1ValueEstimate");
  const double v = Guarded("DoLevel1ValueEstimate", [&] { return DoLevel1ValueEstimate(level2_passed_node); });
  if (!std::isfinite(v)) ContractViolation("Level1ValueEstimate", "returned a non-finite value");
  return v;
}

double Task::ValueEstimateWeight(bool positive_reward_found) const {
  RequireConfigured("ValueEstimateWeight");
  const double l = Guarded("DoValueEstimateWeight", [&] { return DoValueEstimateWeight(positive_reward_found); });
  CheckUnitInterval("ValueEstimateWeight", l);
  return l;
}

double Task::Level2ValueEstimate() const {
  RequireConfigured("Level2ValueEstimate");
  const double v = Guarded("DoLevel2ValueEstimate", [&] { return DoLevel2ValueEstimate(); });
  if (!std::isfinite(v)) ContractViolation("Level2ValueEstimate", "returned a non-finite value");
  return v;
}

std::vector<double> Task::DoChildProbabilities(int num_children) const {
  return std::vector<double>(static_cast<std::size_t>(num_children), 1.0 / num_children);
}
double Task::DoContactCandidateWeight(const ContactCandidate&) const { return 1.0; }
double Task::DoLevel2ValueEstimate() const { return 0.0; }

DEXPLAN_SDK_NAMESPACE_END
