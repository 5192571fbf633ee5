// Task plugins with the slips the conformance checker's task tier must catch, each in an otherwise sound design:
// unnormalised_mode_task shares the rest of equation 4's mass among all modes instead of the others, so its mode
// probabilities sum to less than 1 once there is a previous mode; nan_reward_task divides the path's travel by the
// start-to-goal distance, which is 0/0, a NaN reward, for a path that stays at its start. round_robin_task is one
// for the threads tier: it passes the task tier alone, but its relocation weights take turns through a static
// counter that every instance shares and advances without a lock, so its answers depend on the calls other
// instances made (and, on several threads at once, the counter is a data race).
#include <cmath>

#include <dexplan/sdk/math.h>
#include <dexplan/sdk/task.h>

namespace {

class SimpleTask : public dexplan::Task {
 protected:
  dexplan::Features DoLevel1Features(const dexplan::PathSummary& path) const override {
    double travelled = 0.0;
    for (std::size_t i = 1; i < path.object_poses.size(); ++i) {
      travelled += dexplan::PoseDistance(path.object_poses[i - 1], path.object_poses[i], path.translation_weight,
                                         path.rotation_weight);
    }
    const double direct = dexplan::PoseDistance(path.start, path.goal, path.translation_weight, path.rotation_weight);
    return {{"travelled", travelled}, {"direct", direct}, {"path_size", static_cast<double>(path.object_poses.size())}};
  }
  double DoLevel1Reward(const dexplan::Features& f) const override {
    const double ratio = dexplan::FeatureValue(f, "direct") > 1e-9
                             ? dexplan::FeatureValue(f, "travelled") / dexplan::FeatureValue(f, "direct")
                             : 1.0;
    return 1.0 / (1.0 + ratio);
  }
  dexplan::Features DoLevel2Features(const dexplan::PathSummary& path) const override {
    return {{"placements", static_cast<double>(path.robot_path.size())}};
  }
  double DoLevel2Reward(const dexplan::Features& f) const override {
    return 1.0 / (1.0 + dexplan::FeatureValue(f, "placements"));
  }
  std::vector<double> DoModeProbabilities(int num_modes, int previous_mode) const override {
    if (previous_mode < 0 || num_modes == 1) {
      return std::vector<double>(static_cast<std::size_t>(num_modes), 1.0 / num_modes);
    }
    std::vector<double> p(static_cast<std::size_t>(num_modes), 0.5 / (num_modes - 1));
    p[static_cast<std::size_t>(previous_mode)] = 0.5;
    return p;
  }
  std::vector<double> DoRelocationTimestepWeights(int current, int last) const override {
    return std::vector<double>(static_cast<std::size_t>(last + 1 - current), 1.0);
  }
  double DoLevel1ValueEstimate(bool passed) const override { return passed ? 0.1 : 0.0; }
  double DoValueEstimateWeight(bool found) const override { return found ? 1.0 : 0.0; }
};

class UnnormalisedModeTask : public SimpleTask {
 protected:
  std::vector<double> DoModeProbabilities(int num_modes, int previous_mode) const override {
    if (previous_mode < 0) return SimpleTask::DoModeProbabilities(num_modes, previous_mode);
    std::vector<double> p(static_cast<std::size_t>(num_modes), 0.5 / num_modes);  // should be num_modes - 1
    p[static_cast<std::size_t>(previous_mode)] = 0.5;
    return p;
  }
};

class NanRewardTask : public SimpleTask {
 protected:
  double DoLevel1Reward(const dexplan::Features& f) const override {
    const double ratio = dexplan::FeatureValue(f, "travelled") / dexplan::FeatureValue(f, "direct");
    return 1.0 / (1.0 + ratio);
  }
};

// Spreads relocations over the candidate timesteps by weighting one of them double, each call the next.
class RoundRobinTask : public SimpleTask {
 protected:
  std::vector<double> DoRelocationTimestepWeights(int current, int last) const override {
    static std::size_t turn = 0;  // the flaw: mutable state shared by every instance, unsynchronised
    std::vector<double> weights = SimpleTask::DoRelocationTimestepWeights(current, last);
    weights[turn++ % weights.size()] = 2.0;
    return weights;
  }
};

}  // namespace

DEXPLAN_EXPORT_PLUGIN(simple_task, dexplan::Task, SimpleTask, "1.0.0")
DEXPLAN_EXPORT_PLUGIN(unnormalised_mode_task, dexplan::Task, UnnormalisedModeTask, "1.0.0")
DEXPLAN_EXPORT_PLUGIN(nan_reward_task, dexplan::Task, NanRewardTask, "1.0.0")
DEXPLAN_EXPORT_PLUGIN(round_robin_task, dexplan::Task, RoundRobinTask, "1.0.0")
