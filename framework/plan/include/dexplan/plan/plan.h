#pragma once
/// @file
/// A manipulation plan as dexplan writes it: every step of the object's motion with its environment contacts and
/// mode, where the fingers are, when they relocate, the contact forces, the robot's joints, and how the plan was
/// found.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dexplan/sdk/config.h"
#include "dexplan/sdk/robot.h"
#include "dexplan/sdk/task.h"
#include "dexplan/sdk/types.h"

namespace dexplan {

/// Where each finger touches: the index of an object surface point, or -1 for a finger not in contact.
using Placement = std::vector<int>;

/// The reward of one Level-1 iteration (0 when its rollout reached no plan), and the best so far.
struct RewardSample {
  int iteration = 0;
  double reward = 0.0;
  double best_reward = 0.0;
  double seconds = 0.0;  ///< since the start of the search
};

/// Why the search's feasibility checks refused candidate robot contacts, counted by cause.
struct RejectionCounts {
  std::uint64_t checked = 0;              ///< placements with fingers checked for the robot holding them
  std::uint64_t unreachable = 0;          ///< a finger cannot reach its contact
  std::uint64_t in_collision = 0;         ///< reachable, but the robot collides (world, object or itself)
  std::uint64_t mechanics = 0;            ///< held, but the task mechanics refuse the motion with these contacts
  std::uint64_t relocation_not_held = 0;  ///< a regrasp: the fingers present meanwhile cannot hold the object still
  std::uint64_t relocation_no_path = 0;   ///< a regrasp: the robot's relocation planner finds no path
  /// From a sample of the robot's refusals (the first 64 of each kind, then every 16th): how often each finger
  /// on its own (the others free) could not reach its contact, or collided; and collisions no finger has on its
  /// own (fingers against each other).
  std::uint64_t sampled = 0;
  std::vector<std::uint64_t> unreachable_by_finger;
  std::vector<std::uint64_t> collision_by_finger;
  std::uint64_t collision_between_fingers = 0;
  std::uint64_t refused() const {
    return unreachable + in_collision + mechanics + relocation_not_held + relocation_no_path;
  }
};

/// Why a search found no plan (or how close it came): written as no-plan.json, printed by `dexplan plan`.
struct SearchDiagnosis {
  double closest_distance = -1.0;  ///< the pose metric from the goal to the closest object pose reached
  Pose closest_pose;
  double goal_threshold = 0.0;
  int goal_paths = 0;                ///< RRT paths that reached the goal region
  int level2_searches = 0;           ///< Level-2 searches for finger contacts along those paths
  double level2_best_held = 0.0;     ///< the largest share of a path's timesteps a finger sequence held (0 to 1)
  RejectionCounts rrt;               ///< the RRT's contact checks while extending
  RejectionCounts level2;            ///< Level 2's candidates
  /// One line naming the most common cause, with what to try.
  std::string Cause() const;
};

/// What the search did to find a plan: its counts and timings, recorded in plan.json.
struct SearchStats {
  double time_to_first_plan_s = -1.0;
  double total_time_s = 0.0;
  int level1_iterations = 0;
  int level1_nodes = 0;
  int rrt_nodes = 0;
  int level2_searches = 0;
  std::uint64_t mechanics_checks = 0;  ///< calls of the mechanics plugin
  bool stopped_by_budget = false;
  /// The parallel search's workers, and the one whose plan this is (docs/parallel.md).
  int threads = 1;
  int worker = 0;
  /// Times the search (that worker's) gave up stalled and started again (search.restart_checks).
  int restarts = 0;
  /// One sample per Level-1 iteration, in order.
  std::vector<RewardSample> reward_history;
  SearchDiagnosis diagnosis;
};

struct PluginRecord {
  std::string kind;
  std::string id;
  std::string version;
  Config config;
};

/// How the fingers travel at one relocation step, from the robot's relocation planner.
struct RelocationMotion {
  int step = -1;  ///< the relocation step (its contacts are the new ones; the step before holds the old ones)
  RelocationPath path;
};

/// The joint trajectory that executes a plan, from the robot's joint export: one row per plan step (fingers on
/// their contacts, pushed in by the contact-force offset), and before each relocation step the rows of the
/// fingers travelling to their new contacts.
struct ExecutionTrajectory {
  JointTrajectory joints;
  std::vector<int> steps;         ///< the plan step each row belongs to
  std::vector<bool> travelling;   ///< the row is a relocation waypoint (a finger between contacts)
  bool empty() const { return joints.positions.empty(); }
};

/// A triangle mesh of the robot's visual geometry, shared by the parts that draw it: its vertices and triangles,
/// or a mesh file (absolute path) scaled per axis, which the page that draws it embeds.
struct VisualMesh {
  std::vector<Vector3> vertices;
  std::vector<std::array<int, 3>> triangles;
  std::string file;
  Vector3 scale = Vector3::Ones();
  bool operator==(const VisualMesh& other) const;
};

/// One part the viewer draws for the robot: what a VisualElement is, without its pose.
struct VisualPart {
  std::string link;
  int finger = -1;
  bool is_mesh = false;  ///< a mesh (meshes[mesh]) rather than a primitive (shape)
  Shape shape;
  int mesh = -1;
  std::uint32_t color = 0x8c96a0;
  double opacity = 1.0;
  /// The same link, finger, mesh or shape (sizes within 1e-7 relative, against rounding), colour and opacity.
  bool Matches(const VisualPart& other) const;
};

/// A part's pose from one step on: where it is drawn, or nothing (no longer drawn).
struct VisualChange {
  int part = -1;
  std::optional<Pose> pose;
};

/// The robot's visual geometry over a plan (robots with Capabilities::visual_geometry), for the plan viewer:
/// every mesh once, every part once, and per step the parts whose pose changed since the step before. Stored as
/// changes because most parts of a large robot stay put from step to step (a 64-robot delta array's 768 parts over
/// 1000 steps would take 60 MB as a full table).
struct RobotVisual {
  std::vector<VisualMesh> meshes;
  std::vector<VisualPart> parts;
  /// Per step, the parts that changed, in increasing part order (a part not drawn before the step of its first
  /// change).
  std::vector<std::vector<VisualChange>> changes;
  /// Each part's pose at the last step added (nothing where it is not drawn).
  std::vector<std::optional<Pose>> last;
  std::size_t num_steps() const { return changes.size(); }
  bool empty() const { return changes.empty(); }
  /// Every part's pose at `step` (replays the changes up to it).
  std::vector<std::optional<Pose>> PosesAt(std::size_t step) const;
  /// Adds one step drawn with these elements: each is matched to the first part it Matches not yet used in the
  /// step, or becomes a new part; meshes are shared.
  void AddStep(const std::vector<VisualElement>& elements);
  /// Adds one step with every part's pose (one per part; nothing where it is not drawn).
  void AddPoses(const std::vector<std::optional<Pose>>& poses);
};

/// How executable a plan is (dexplan/plan/plan_metrics.h): its duration, how hard it accelerates, how far its
/// forces are from slipping.
struct TrajectoryMetrics {
  double execution_s = 0.0;  ///< the timed plan's duration
  /// The time integrals of the squared object accelerations (StepAccelerations: the sum of |a|^2 times its
  /// duration), time-normalised: times the duration cubed, which is what they would be were the plan retimed
  /// uniformly to last one second (so a plan slowed down does not look smoother for it). Linear (length^2) and
  /// angular (rad^2).
  double linear_acceleration = 0.0;
  double angular_acceleration = 0.0;
  /// The same for the joints (sum over joints, rad^2), robots with joints and plans with joints at every step.
  std::optional<double> joint_acceleration;
  /// The smallest friction-cone margin over the plan's recorded forces (SmallestConeMargin per step, radians); none
  /// when no step records forces on a sticking contact.
  std::optional<double> min_cone_margin;
};

/// What Level 3 did to a found plan.
struct Level3Report {
  bool ran = false;   ///< an optimizer ran on the plan
  bool kept = false;  ///< its result verified and is the plan
  double seconds = 0.0;
  /// The search's plan, timed by FixedSpeedTiming at the optimizer's max_speed and max_angular_speed (or the
  /// template's 0.1 and 0.5 where it has none) with 1 s relocations.
  TrajectoryMetrics before;
  /// The optimizer's plan, with its timing (when kept).
  std::optional<TrajectoryMetrics> after;
};

struct Plan {
  // How it was made.
  std::string dexplan_version;
  std::string sdk_version;
  std::string task_file;
  std::uint64_t seed = 0;
  double time_budget_s = 0.0;
  std::vector<PluginRecord> plugins;

  // The problem.
  int num_fingers = 0;
  Pose start;
  Pose goal;
  double goal_threshold = 0.0;
  double translation_weight = 1.0;
  double rotation_weight = 1.0;

  // The plan: one entry per step, in order. A relocation step keeps the object where the previous step left it
  // and changes the robot contacts.
  bool found = false;
  std::vector<PlanStep> steps;
  std::vector<Placement> placements;  ///< surface point index per finger, per step
  std::vector<int> timesteps;         ///< the Level-2 timestep each step belongs to
  JointTrajectory joints;             ///< robot joint values per step (empty when the robot has none)
  std::vector<double> step_times;     ///< seconds from the start per step, where a Level-3 optimizer timed the plan
  /// With step_times: seconds of finger travel at each relocation step, at the end of the interval before it (0 for
  /// the other steps; dexplan/sdk/timing.h).
  std::vector<double> relocation_times;
  std::vector<RelocationMotion> relocation_motions;  ///< per relocation step, for robots with a relocation planner
  ExecutionTrajectory execution;      ///< for robots with a joint export
  RobotVisual visual;                 ///< per step, from `joints`, for robots with visual geometry

  // How good it is.
  Features level1_features;
  Features level2_features;
  double level1_reward = 0.0;
  double level2_reward = 0.0;
  /// Relocation steps that lift or move a finger holding the object (regrasps); putting fingers down from rest
  /// is not counted.
  int relocations = 0;
  int environment_contact_changes = 0;

  // The search (not part of the plan's content: timings differ between runs).
  SearchStats stats;
  std::string optimizer_message;
  Level3Report level3;
};

/// The fingers' contacts just before step `i` (none before the first step).
RobotContacts ContactsBefore(const Plan& plan, std::size_t i);

/// The relocation paths of every relocation step of `plan`, from the robot's planner (empty when it has none).
std::vector<RelocationMotion> PlanRelocationMotions(const Robot& robot, const WorldView& world, const Plan& plan);

/// The execution trajectory of `plan` with its relocation motions, from the robot's joint export (empty when it
/// has none).
ExecutionTrajectory ExportExecution(const Robot& robot, const Plan& plan);

/// The robot's visual geometry at every step of `plan`, from its joints (`plan.joints`, one row per step); empty
/// when the robot has none or the plan has no joints per step.
RobotVisual ExportVisual(const Robot& robot, const Plan& plan);

}  // namespace dexplan
