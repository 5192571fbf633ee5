#include "dexplan/sdk/optimizer.h"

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
    for (std::size_t i = 1; i < r.times.size(); ++i) {
      if (!(r.times[i] >= r.times[i - 1])) ContractViolation("Optimize", "DoOptimize returned decreasing times");
    }
    if (!r.joints.positions.empty() && r.joints.positions.size() != r.steps.size()) {
      ContractViolation("Optimize", "DoOptimize returned a joint trajectory of another length than its steps");
    }
  }
  return r;
}

DEXPLAN_SDK_NAMESPACE_END
