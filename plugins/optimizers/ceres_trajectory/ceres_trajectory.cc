// ceres_trajectory: the Level-3 optimiser (appendix I-B.6, I-C.1). It takes the plan Levels 1 and 2 found, with its
// contact sequence fixed, and returns it smoother, with the forces farthest from slipping and timed at the robot's
// limits; the stages are in trajectory.h, the design in docs/optimizer.md. Deadline-bounded: where time runs out,
// a stage keeps what the stage before it had (the search's poses, the search's forces, the velocity-bound timing).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include <dexplan/sdk/contact.h>
#include <dexplan/sdk/math.h>
#include <dexplan/sdk/optimizer.h>

#include "trajectory.h"

namespace {

namespace ct = dexplan::ceres_trajectory;
using dexplan::Pose;

std::string Fixed(double x, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, x);
  return buffer;
}

class CeresTrajectory : public dexplan::Optimizer {
 protected:
  void DoDeclareParameters(dexplan::ParameterSchema& schema) const override {
    schema.AddBool("smooth", true, "smooth the object's path (stage 1); false keeps the search's poses");
    schema.AddDouble("smoothness_weight", 1.0, "weight of the poses' second differences").Unit("1").Range(0, 1e6);
    schema.AddDouble("fidelity_weight", 0.05, "weight of the distance to the search's poses").Unit("1").Range(0, 1e6);
    schema.AddDouble("contact_weight", 100.0, "weight of the contact-sequence constraints").Unit("1").Range(1e-3, 1e9);
    schema.AddInt("max_iterations", 50, "Ceres iterations per solve").Unit("1").Range(1, 10000);
    schema.AddInt("penetration_rounds", 2, "times the smoothing keeps out points it pushed into the environment")
        .Unit("1")
        .Range(0, 10);
    schema.AddInt("cone_edges", 8, "edges of the polyhedral friction cones the forces are chosen in").Unit("1").Range(3, 64);
    schema.AddInt("margin_steps", 10, "bisection steps on the friction-cone margin").Unit("1").Range(0, 40);
    schema.AddDouble("normal_force_ratio", 2.0, "largest total normal force, as a multiple of the external force")
        .Unit("1")
        .Range(0, 1e6);
    schema.AddDouble("max_speed", 0.1, "largest object speed").Unit("length/s").Range(1e-9, 1e9);
    schema.AddDouble("max_angular_speed", 0.5, "largest object angular speed").Unit("rad/s").Range(1e-9, 1e9);
    schema.AddDouble("max_acceleration", 0.5, "largest object acceleration; 0: no limit").Unit("length/s^2").Range(0, 1e9);
    schema.AddDouble("max_angular_acceleration", 2.5, "largest object angular acceleration; 0: no limit")
        .Unit("rad/s^2")
        .Range(0, 1e9);
    schema.AddDouble("joint_speed", 2.0, "largest joint speed, robots with joints, where the robot gives none of its own")
        .Unit("rad/s")
        .Range(1e-9, 1e9);
    schema.AddDouble("joint_acceleration", 10.0, "largest joint acceleration; 0: no limit").Unit("rad/s^2").Range(0, 1e9);
    schema.AddDouble("time_smoothing", 100.0,
                     "weight of the squared accelerations (over their limits) against the total time; 0: time-optimal")
        .Unit("1")
        .Range(0, 1e6);
    schema.AddDouble("finger_speed", 0.1, "fingertip speed while relocating").Unit("length/s").Range(1e-9, 1e9);
    schema.AddDouble("lift", 0.01, "how far a relocating finger lifts off and approaches").Unit("length").Range(0, 1e9);
    schema.AddDouble("relocation_time", 0.2, "shortest time of a relocation").Unit("s").Range(0, 1e9);
  }

  void DoConfigure(const dexplan::Config& config) override {
    smooth_ = config.GetBool("smooth");
    smoothing_.smoothness_weight = config.GetDouble("smoothness_weight");
    smoothing_.fidelity_weight = config.GetDouble("fidelity_weight");
    smoothing_.contact_weight = config.GetDouble("contact_weight");
    smoothing_.max_iterations = static_cast<int>(config.GetInt("max_iterations"));
    smoothing_.penetration_rounds = static_cast<int>(config.GetInt("penetration_rounds"));
    forces_.cone_edges = static_cast<int>(config.GetInt("cone_edges"));
    forces_.bisection_steps = static_cast<int>(config.GetInt("margin_steps"));
    forces_.normal_force_ratio = config.GetDouble("normal_force_ratio");
    limits_.speed = config.GetDouble("max_speed");
    limits_.angular_speed = config.GetDouble("max_angular_speed");
    limits_.acceleration = config.GetDouble("max_acceleration");
    limits_.angular_acceleration = config.GetDouble("max_angular_acceleration");
    limits_.joint_speed = config.GetDouble("joint_speed");
    limits_.joint_acceleration = config.GetDouble("joint_acceleration");
    limits_.smoothing = config.GetDouble("time_smoothing");
    limits_.max_iterations = smoothing_.max_iterations;
    finger_speed_ = config.GetDouble("finger_speed");
    lift_ = config.GetDouble("lift");
    relocation_time_ = config.GetDouble("relocation_time");
  }

  dexplan::OptimizationResult DoOptimize(const dexplan::OptimizationProblem& problem,
                                         const dexplan::Deadline& deadline) const override {
    dexplan::OptimizationResult result;
    const std::vector<dexplan::PlanStep>& steps = problem.steps;
    const std::size_t n = steps.size();
    ct::ValidationTolerances tolerances;
    tolerances.max_step = problem.max_step;
    tolerances.penetration_limit = problem.penetration_limit;
    tolerances.contact_gap_limit = problem.contact_gap_limit;
    tolerances.translation_weight = problem.translation_weight;
    tolerances.rotation_weight = problem.rotation_weight;

    // Stage 1: smooth poses, backed off towards the search's segment by segment where a check fails.
    std::vector<Pose> original;
    for (const auto& s : steps) original.push_back(s.object_pose);
    std::vector<Pose> poses = original;
    std::string smoothing = "poses kept";
    // A Ceres solve checks its time limit only between iterations, and setting it up and one iteration take about
    // 0.1 ms per pose (a sanitizer build: twice that): a plan too long for the time left keeps its poses.
    const double smoothing_seconds = 0.4 * deadline.RemainingSeconds();
    const bool fits = 1e-4 * static_cast<double>(n) < smoothing_seconds;
    if (smooth_ && n >= 3 && !fits) smoothing = "poses kept (too many to smooth in the time left)";
    if (smooth_ && n >= 3 && fits) {
      ct::SmoothingOptions options = smoothing_;
      options.penetration_depth = 0.5 * problem.penetration_limit;
      // Smoothing may take 40 % of the time left: checking its result, the forces and the timing need the rest.
      const dexplan::Deadline smoothing_deadline = deadline.Sooner(smoothing_seconds);
      const ct::SmoothingResult smoothed = ct::SmoothPoses(steps, problem.translation_weight, problem.rotation_weight,
                                                           options, smoothing_deadline, problem.world);
      if (smoothed.solved) {
        const BackOff backed = BackOffWhereInvalid(steps, original, smoothed.poses, problem, tolerances, deadline);
        if (!backed.ok) {
          result.message = backed.message;
          return result;
        }
        poses = backed.poses;
        smoothing = "smoothed " + std::to_string(backed.moved) + " of " + std::to_string(n) + " poses" +
                    (backed.backed_off > 0 ? " (" + std::to_string(backed.backed_off) + " segments backed off)" : "");
      } else {
        smoothing = "poses kept (smoothing failed: " + smoothed.message + ")";
      }
    }

    // The robot's joints at every step, for its joint limits and the plan's trajectory (and the search's, for the
    // reference timing).
    const dexplan::Robot& robot = *problem.robot;
    const std::vector<dexplan::VectorX> joints = JointsAt(steps, poses, problem);
    bool moved = false;
    for (std::size_t i = 0; i < n && !moved; ++i) moved = !ct::Identical(poses[i], original[i]);
    const std::vector<dexplan::VectorX> original_joints = moved ? JointsAt(steps, original, problem) : joints;
    if (robot.NumJoints() > 0) {
      result.joints.joint_names = robot.JointNames();
      result.joints.positions = joints;
    }

    // Stage 2: the forces farthest from slipping, step by step.
    const dexplan::Mechanics::Capabilities capabilities = problem.mechanics->GetCapabilities();
    result.steps = steps;
    double margin_before = std::numeric_limits<double>::infinity();
    double margin_after = std::numeric_limits<double>::infinity();
    std::size_t forces_kept = 0;
    for (std::size_t i = 0; i < n; ++i) {
      dexplan::PlanStep& step = result.steps[i];
      step.object_pose = poses[i];
      const dexplan::MechanicsQuery query = StepQuery(steps, poses, i, robot);
      if (step.robot_forces.size() == query.robot_contacts.size() &&
          (step.environment_forces.empty() || step.environment_forces.size() == query.environment_contacts.size())) {
        const dexplan::MechanicsQuery before = StepQuery(steps, original, i, robot);
        margin_before = std::min(margin_before, dexplan::SmallestConeMargin(before, step.environment_forces, step.robot_forces,
                                                               problem.object, forces_.sliding_tolerance));
      }
      if (capabilities.balance == dexplan::Mechanics::Balance::kNone) continue;
      ct::StepForces forces;
      if (!deadline.Expired()) forces = ct::MaximumMarginForces(query, problem.object, capabilities, forces_);
      if (forces.found) {
        step.environment_forces = forces.environment;
        step.robot_forces = forces.robot;
        margin_after = std::min(margin_after, forces.margin);
        continue;
      }
      ++forces_kept;
      if (!ct::Identical(poses[i], original[i])) {
        // The search's forces were for another pose: the model's own, or none.
        dexplan::MechanicsQuery with_forces = query;
        with_forces.need_forces = true;
        const dexplan::MechanicsResult r = problem.mechanics->CheckStep(with_forces, problem.object);
        step.environment_forces = r.feasible ? r.environment_forces : std::vector<dexplan::Vector3>{};
        step.robot_forces = r.feasible ? r.robot_forces : std::vector<dexplan::Vector3>{};
      }
      margin_after = std::min(margin_after, dexplan::SmallestConeMargin(query, step.environment_forces, step.robot_forces,
                                                           problem.object, forces_.sliding_tolerance));
    }

    // Stage 3: time the plan at the limits.
    std::vector<double> relocation(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      if (steps[i].relocation) relocation[i] = RelocationTime(steps, i);
    }
    ct::TimingLimits limits = limits_;
    if (robot.NumJoints() > 0) limits.joint_speeds = robot.JointVelocityLimits();  // the URDF's, say, where it has them
    const ct::TimingResult timed = ct::TimeSteps(dexplan::IntervalMotions(poses, joints), relocation, limits, deadline);
    result.times = timed.timing.times;
    result.relocation_times = timed.timing.relocation;
    const ct::TimingResult reference =
        ct::FixedSpeedAtLimits(dexplan::IntervalMotions(original, original_joints), relocation, limits);
    result.reference_timing = reference.timing;
    result.success = true;
    auto degrees = [](double radians) {
      return std::isfinite(radians) ? Fixed(radians * 180.0 / M_PI, 1) + " deg" : std::string("none");
    };
    result.message = smoothing + "; smallest friction-cone margin " + degrees(margin_after) + " (search: " +
                     degrees(margin_before) + ")" +
                     (forces_kept > 0 ? ", " + std::to_string(forces_kept) + " steps' forces kept" : "") +
                     "; executes in " + Fixed(timed.timing.Total(), 2) + " s (at one fixed speed: " +
                     Fixed(reference.timing.Total(), 2) + " s)";
    return result;
  }

 private:
  struct BackOff {
    bool ok = false;
    std::vector<Pose> poses;
    std::size_t moved = 0;
    std::size_t backed_off = 0;
    std::string message;
  };

  /// The smoothed poses where they pass every check, the search's where they do not: each run of moved poses
  /// between poses that stay is a segment, blended back towards the search's by halves (1, 1/2, 1/4, then 0)
  /// while one of its steps fails.
  static BackOff BackOffWhereInvalid(const std::vector<dexplan::PlanStep>& steps, const std::vector<Pose>& original,
                                     const std::vector<Pose>& smoothed, const dexplan::OptimizationProblem& problem,
                                     const ct::ValidationTolerances& tolerances, const dexplan::Deadline& deadline) {
    BackOff out;
    const std::size_t n = steps.size();
    std::vector<int> segment(n, -1);
    int segments = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (ct::Identical(smoothed[i], original[i])) continue;
      segment[i] = i > 0 && segment[i - 1] >= 0 ? segment[i - 1] : segments++;
    }
    std::vector<double> alpha(static_cast<std::size_t>(segments), 1.0);
    std::vector<bool> reduced(static_cast<std::size_t>(segments), false);
    out.poses = smoothed;
    std::size_t from = 0;
    for (;;) {
      const auto invalid = ct::ValidateSteps(steps, out.poses, problem, tolerances, deadline, from);
      if (!invalid) break;
      if (deadline.Expired()) {
        // No time to find which segments are good: the search's poses.
        out.poses = original;
        std::fill(alpha.begin(), alpha.end(), 0.0);
        break;
      }
      const std::size_t s = invalid->step;
      bool changed = false;
      std::size_t first = s;
      for (std::size_t k : {s, s + 1}) {
        if (k >= n || segment[k] < 0) continue;
        double& a = alpha[static_cast<std::size_t>(segment[k])];
        if (a == 0.0) continue;
        a = a > 0.3 ? 0.5 * a : 0.0;
        reduced[static_cast<std::size_t>(segment[k])] = true;
        changed = true;
        for (std::size_t i = 0; i < n; ++i) {
          if (segment[i] != segment[k]) continue;
          out.poses[i] = ct::BlendPose(original[i], smoothed[i], a);
          first = std::min(first, i);
        }
      }
      if (!changed) {
        out.message = "step " + std::to_string(s) + " of the search's own plan fails a check (" + invalid->why + ")";
        return out;
      }
      from = first > 0 ? first - 1 : 0;
    }
    for (std::size_t i = 0; i < n; ++i) out.moved += segment[i] >= 0 && alpha[static_cast<std::size_t>(segment[i])] > 0.0;
    for (bool r : reduced) out.backed_off += r;
    out.ok = true;
    return out;
  }

  /// The robot's joints at every step at these poses (none for a robot without joints): its inverse kinematics in
  /// the world, or the step before's where it finds none.
  static std::vector<dexplan::VectorX> JointsAt(const std::vector<dexplan::PlanStep>& steps, const std::vector<Pose>& poses,
                                                const dexplan::OptimizationProblem& problem) {
    const dexplan::Robot& robot = *problem.robot;
    std::vector<dexplan::VectorX> joints;
    if (robot.NumJoints() == 0) return joints;
    for (std::size_t i = 0; i < steps.size(); ++i) {
      auto q = robot.InverseKinematics(steps[i].robot_contacts, poses[i], *problem.world);
      if (!q && !joints.empty()) q = joints.back();
      if (!q) q = dexplan::VectorX::Zero(robot.NumJoints());
      joints.push_back(*q);
    }
    return joints;
  }

  /// The mechanics query of step i at these poses, as the verifier builds it.
  dexplan::MechanicsQuery StepQuery(const std::vector<dexplan::PlanStep>& steps, const std::vector<Pose>& poses,
                                    std::size_t i, const dexplan::Robot& robot) const {
    const dexplan::PlanStep& step = steps[i];
    dexplan::MechanicsQuery query;
    query.object_pose = poses[i];
    query.environment_contacts = step.environment_contacts;
    if (step.robot_contacts.NumActive() > 0) query.robot_contacts = robot.PointContacts(step.robot_contacts, poses[i]);
    if (!step.relocation && i + 1 < steps.size()) {
      query.object_twist = dexplan::BodyTwistTowards(poses[i], poses[i + 1]);
      query.environment_mode =
          dexplan::ModeOfVelocity(step.environment_contacts, query.object_twist, forces_.sliding_tolerance);
    } else {
      query.environment_mode = dexplan::ContactMode::AllSticking(step.environment_contacts.size());
    }
    return query;
  }

  /// How long the fingers take at relocation step i: each finger that changes contact lifts off, travels between
  /// its contacts and approaches (a finger put down from rest: lift and approach), one after another.
  double RelocationTime(const std::vector<dexplan::PlanStep>& steps, std::size_t i) const {
    const dexplan::PlanStep& step = steps[i];
    double travel = 0.0;
    for (std::size_t f = 0; f < step.robot_contacts.size(); ++f) {
      const auto& to = step.robot_contacts.fingers[f];
      const auto* from = i > 0 && f < steps[i - 1].robot_contacts.size() ? &steps[i - 1].robot_contacts.fingers[f] : nullptr;
      const bool had = from != nullptr && from->has_value();
      if (!to && !had) continue;
      if (to && had && ((*from)->position - to->position).norm() < 1e-12) continue;  // stays
      if (to && had) {
        travel += 2.0 * lift_ + (step.object_pose.TransformPoint(to->position) -
                                 step.object_pose.TransformPoint((*from)->position)).norm();
      } else {
        travel += to ? 2.0 * lift_ : lift_;
      }
    }
    return std::max(relocation_time_, travel / finger_speed_);
  }

  bool smooth_ = true;
  ct::SmoothingOptions smoothing_;
  ct::ForceOptions forces_;
  ct::TimingLimits limits_;
  double finger_speed_ = 0.1;
  double lift_ = 0.01;
  double relocation_time_ = 0.2;
};

}  // namespace

DEXPLAN_EXPORT_PLUGIN(ceres_trajectory, dexplan::Optimizer, CeresTrajectory, "0.1.0")
