#include "dexplan/sdk/optimizer.h"

#include <algorithm>
#include <cmath>

DEXPLAN_SDK_NAMESPACE_BEGIN

Optimizer::Optimizer() : Plugin(kInterfaceName) {}
Optimizer::~Optimizer() = default;

OptimizationResult Optimizer::Optimize(const OptimizationProblem& problem, const Deadline& deadline) const {
  RequireConfigured("Optimize");
  if (problem.steps.empty()) ContractViolation("Optimize", "the plan has no steps");
  if (problem.robot == nullptr || problem.mechanics == nullptr || problem.world == nullptr) {
    ContractViolation("Optimize", "the problem's robot, mechanics and world must be set");
  }
  OptimizationResult r = Guarded("DoOptimize", [&] { return DoOptimize(problem, deadline); });
  if (!r.success && r.message.empty()) ContractViolation("Optimize", "DoOptimize failed without saying why");
  if (r.success) {
    if (r.steps.empty()) ContractViolation("Optimize", "DoOptimize succeeded with an empty plan");
    if (!r.times.empty() && r.times.size() != r.steps.size()) {
      ContractViolation("Optimize", "DoOptimize returned " + std::to_string(r.times.size()) + " times for " +
                                        std::to_string(r.steps.size()) + " steps");
    }
    for (std::size_t i = 0; i < r.times.size(); ++i) {
      if (!std::isfinite(r.times[i]) || r.times[i] < 0.0) {
        ContractViolation("Optimize", "DoOptimize returned a time that is negative or not finite");
      }
      if (i > 0 && !(r.times[i] >= r.times[i - 1])) ContractViolation("Optimize", "DoOptimize returned decreasing times");
    }
    if (!r.relocation_times.empty()) {
      if (r.relocation_times.size() != r.times.size()) {
        ContractViolation("Optimize", "DoOptimize returned " + std::to_string(r.relocation_times.size()) +
                                          " relocation times for " + std::to_string(r.times.size()) + " times");
      }
      for (std::size_t i = 0; i < r.relocation_times.size(); ++i) {
        const double room = i == 0 ? r.times[0] : r.times[i] - r.times[i - 1];
        if (!(r.relocation_times[i] >= 0.0) || r.relocation_times[i] > room + 1e-9 * std::max(1.0, r.times[i])) {
          ContractViolation("Optimize", "DoOptimize returned a relocation time at step " + std::to_string(i) +
                                            " that is negative or longer than the interval before it");
        }
      }
    }
    const StepTiming& ref = r.reference_timing;
    if (!ref.times.empty() && (ref.times.size() != problem.steps.size() || ref.relocation.size() != ref.times.size())) {
      ContractViolation("Optimize", "DoOptimize returned a reference timing of another length than the plan");
    }
    if (!r.joints.positions.empty() && r.joints.positions.size() != r.steps.size()) {
      ContractViolation("Optimize", "DoOptimize returned a joint trajectory of another length than its steps");
    }
  }
  return r;
}

DEXPLAN_SDK_NAMESPACE_END
