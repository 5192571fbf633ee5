// @NAME@: a dexplan Level-3 optimiser plugin, made from the dexplan optimizer template.
//
// As it stands it times the plan at fixed speeds (each step takes as long as the object needs at the given speeds,
// a relocation at least a fixed time; dexplan::FixedSpeedTiming) and computes the robot's joint trajectory by
// inverse kinematics at every step, failing clearly where a step cannot be reached. Replace DoOptimize with your
// trajectory optimisation (plugins/optimizers/ceres_trajectory in dexplan's sources is a complete one). Build,
// then check:
//   cmake -S . -B build && cmake --build build && ctest --test-dir build
#include <string>

#include <dexplan/sdk/optimizer.h>
#include <dexplan/sdk/timing.h>

namespace {

class @CLASS@ : public dexplan::Optimizer {
 protected:
  // Declare every parameter: type, default, unit, range, one line of documentation.
  void DoDeclareParameters(dexplan::ParameterSchema& schema) const override {
    schema.AddDouble("max_speed", 0.1, "largest object speed").Unit("m/s").Range(1e-9, 1e9);
    schema.AddDouble("max_angular_speed", 0.5, "largest object angular speed").Unit("rad/s").Range(1e-9, 1e9);
    schema.AddDouble("relocation_time", 1.0, "time for one finger relocation").Unit("s").Range(0, 1e9);
  }

  void DoConfigure(const dexplan::Config& config) override {
    speed_ = config.GetDouble("max_speed");
    angular_speed_ = config.GetDouble("max_angular_speed");
    relocation_time_ = config.GetDouble("relocation_time");
  }

  // Refine the plan within the deadline. Return success with the refined steps, their times and the joint
  // trajectory, or a failure with a message that says which step failed and why.
  dexplan::OptimizationResult DoOptimize(const dexplan::OptimizationProblem& problem,
                                         const dexplan::Deadline& deadline) const override {
    dexplan::OptimizationResult result;
    result.steps = problem.steps;
    const dexplan::Robot& robot = *problem.robot;
    result.joints.joint_names = robot.JointNames();
    for (std::size_t i = 0; i < problem.steps.size() && robot.NumJoints() > 0; ++i) {
      if (deadline.Expired()) {
        result.message = "the deadline passed at step " + std::to_string(i);
        return result;
      }
      const dexplan::PlanStep& step = problem.steps[i];
      const auto q = robot.InverseKinematics(step.robot_contacts, step.object_pose, *problem.world);
      if (!q) {
        result.message = "step " + std::to_string(i) + ": the robot cannot reach its contacts";
        return result;
      }
      result.joints.positions.push_back(*q);
    }
    const dexplan::StepTiming timing = dexplan::FixedSpeedTiming(problem.steps, speed_, angular_speed_, relocation_time_);
    result.times = timing.times;
    result.relocation_times = timing.relocation;
    result.success = true;
    result.message = "timed " + std::to_string(problem.steps.size()) + " steps over " + std::to_string(timing.Total()) + " s";
    return result;
  }

 private:
  double speed_ = 0.1;
  double angular_speed_ = 0.5;
  double relocation_time_ = 1.0;
};

}  // namespace

DEXPLAN_EXPORT_PLUGIN(@NAME@, dexplan::Optimizer, @CLASS@, "0.1.0")
