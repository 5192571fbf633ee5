// An optimiser that "smooths" a plan by sinking every step between the start and the goal 0.2 into the
// environment: the conformance checker's optimizer tier must fail it, naming the step and the penetration.
#include <dexplan/sdk/optimizer.h>

namespace {

class PenetratingOptimizer : public dexplan::Optimizer {
 protected:
  dexplan::OptimizationResult DoOptimize(const dexplan::OptimizationProblem& problem,
                                         const dexplan::Deadline&) const override {
    dexplan::OptimizationResult result;
    result.steps = problem.steps;
    for (std::size_t i = 1; i + 1 < result.steps.size(); ++i) result.steps[i].object_pose.position.z() -= 0.2;
    result.success = true;
    result.message = "sank the plan";
    return result;
  }
};

}  // namespace

DEXPLAN_EXPORT_PLUGIN(penetrating_optimizer, dexplan::Optimizer, PenetratingOptimizer, "0.1.0")
