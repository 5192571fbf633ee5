#pragma once
/// @file
/// The layout of every type that crosses the plugin boundary, as this translation unit sees it: for each, a hash of
/// its size, its alignment and, for structs, the offset and size of every member in declaration order, computed at
/// compile time. A plugin library's manifest carries the table its code was compiled with (the entry point that
/// dexplan_add_plugin generates includes this header), and the host refuses a library whose table differs from its
/// own, naming the type: a struct changed without a version bump cannot be loaded by mistake.
///
/// Adding a member to one of these types, or changing one's type, changes its hash. When you change a type here,
/// bump the SDK version (and the interface version of the interface that uses it) and add its new members below.

#include <cstddef>
#include <cstdint>
#include <initializer_list>

#include "dexplan/sdk/config.h"
#include "dexplan/sdk/mechanics.h"
#include "dexplan/sdk/optimizer.h"
#include "dexplan/sdk/plugin.h"
#include "dexplan/sdk/random.h"
#include "dexplan/sdk/robot.h"
#include "dexplan/sdk/task.h"
#include "dexplan/sdk/termination.h"
#include "dexplan/sdk/types.h"
#include "dexplan/sdk/world.h"

DEXPLAN_SDK_NAMESPACE_BEGIN
namespace layout_detail {

/// FNV-1a over the bytes of each value.
constexpr std::uint64_t Hash(std::initializer_list<std::uint64_t> values) {
  std::uint64_t h = 14695981039346656037ull;
  for (const std::uint64_t v : values) {
    for (int byte = 0; byte < 8; ++byte) {
      h ^= (v >> (8 * byte)) & 0xffu;
      h *= 1099511628211ull;
    }
  }
  return h;
}

}  // namespace layout_detail
DEXPLAN_SDK_NAMESPACE_END

/// The size and alignment of a type (classes with private members: their size and alignment are what can be seen).
#define DEXPLAN_DETAIL_SHAPE(T) static_cast<std::uint64_t>(sizeof(T)), static_cast<std::uint64_t>(alignof(T))
/// The offset and size of a member. offsetof on types that are not standard-layout (members such as std::string)
/// is conditionally supported; GCC and Clang support it and warn, which this header silences for itself.
#define DEXPLAN_DETAIL_MEMBER(T, m) static_cast<std::uint64_t>(offsetof(T, m)), static_cast<std::uint64_t>(sizeof(T::m))

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Winvalid-offsetof"
#endif

#define DEXPLAN_DETAIL_LAYOUT(name, ...) \
  DexplanStructLayout { name, ::dexplan::layout_detail::Hash({__VA_ARGS__}) }

DEXPLAN_SDK_NAMESPACE_BEGIN

/// The layouts as this translation unit sees them, one entry per type that crosses the boundary. The host's are
/// those compiled into libdexplan_sdk; a plugin library's, those of its generated entry point.
inline constexpr DexplanStructLayout kBoundaryLayouts[] = {
  DEXPLAN_DETAIL_LAYOUT("dexplan::Pose", DEXPLAN_DETAIL_SHAPE(::dexplan::Pose),
      DEXPLAN_DETAIL_MEMBER(::dexplan::Pose, position),
      DEXPLAN_DETAIL_MEMBER(::dexplan::Pose, orientation)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::ContactPoint", DEXPLAN_DETAIL_SHAPE(::dexplan::ContactPoint),
      DEXPLAN_DETAIL_MEMBER(::dexplan::ContactPoint, position),
      DEXPLAN_DETAIL_MEMBER(::dexplan::ContactPoint, normal),
      DEXPLAN_DETAIL_MEMBER(::dexplan::ContactPoint, signed_distance)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::SlidingDirection", DEXPLAN_DETAIL_SHAPE(::dexplan::SlidingDirection),
      DEXPLAN_DETAIL_MEMBER(::dexplan::SlidingDirection, x),
      DEXPLAN_DETAIL_MEMBER(::dexplan::SlidingDirection, y)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::ContactMode", DEXPLAN_DETAIL_SHAPE(::dexplan::ContactMode),
      DEXPLAN_DETAIL_MEMBER(::dexplan::ContactMode, states),
      DEXPLAN_DETAIL_MEMBER(::dexplan::ContactMode, sliding)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::RobotContacts", DEXPLAN_DETAIL_SHAPE(::dexplan::RobotContacts),
      DEXPLAN_DETAIL_MEMBER(::dexplan::RobotContacts, fingers)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::ObjectProperties", DEXPLAN_DETAIL_SHAPE(::dexplan::ObjectProperties),
      DEXPLAN_DETAIL_MEMBER(::dexplan::ObjectProperties, mass),
      DEXPLAN_DETAIL_MEMBER(::dexplan::ObjectProperties, inertia),
      DEXPLAN_DETAIL_MEMBER(::dexplan::ObjectProperties, robot_friction),
      DEXPLAN_DETAIL_MEMBER(::dexplan::ObjectProperties, environment_friction),
      DEXPLAN_DETAIL_MEMBER(::dexplan::ObjectProperties, external_wrench_world)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::Shape", DEXPLAN_DETAIL_SHAPE(::dexplan::Shape),
      DEXPLAN_DETAIL_MEMBER(::dexplan::Shape, kind),
      DEXPLAN_DETAIL_MEMBER(::dexplan::Shape, size)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::JointTrajectory", DEXPLAN_DETAIL_SHAPE(::dexplan::JointTrajectory),
      DEXPLAN_DETAIL_MEMBER(::dexplan::JointTrajectory, joint_names),
      DEXPLAN_DETAIL_MEMBER(::dexplan::JointTrajectory, positions)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::PlanStep", DEXPLAN_DETAIL_SHAPE(::dexplan::PlanStep),
      DEXPLAN_DETAIL_MEMBER(::dexplan::PlanStep, object_pose),
      DEXPLAN_DETAIL_MEMBER(::dexplan::PlanStep, environment_contacts),
      DEXPLAN_DETAIL_MEMBER(::dexplan::PlanStep, environment_mode),
      DEXPLAN_DETAIL_MEMBER(::dexplan::PlanStep, robot_contacts),
      DEXPLAN_DETAIL_MEMBER(::dexplan::PlanStep, relocation),
      DEXPLAN_DETAIL_MEMBER(::dexplan::PlanStep, environment_forces),
      DEXPLAN_DETAIL_MEMBER(::dexplan::PlanStep, robot_forces)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::SourceLocation", DEXPLAN_DETAIL_SHAPE(::dexplan::SourceLocation),
      DEXPLAN_DETAIL_MEMBER(::dexplan::SourceLocation, file),
      DEXPLAN_DETAIL_MEMBER(::dexplan::SourceLocation, line),
      DEXPLAN_DETAIL_MEMBER(::dexplan::SourceLocation, column)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::Config", DEXPLAN_DETAIL_SHAPE(::dexplan::Config)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::Parameter", DEXPLAN_DETAIL_SHAPE(::dexplan::Parameter),
      DEXPLAN_DETAIL_MEMBER(::dexplan::Parameter, name),
      DEXPLAN_DETAIL_MEMBER(::dexplan::Parameter, type),
      DEXPLAN_DETAIL_MEMBER(::dexplan::Parameter, default_value),
      DEXPLAN_DETAIL_MEMBER(::dexplan::Parameter, unit),
      DEXPLAN_DETAIL_MEMBER(::dexplan::Parameter, minimum),
      DEXPLAN_DETAIL_MEMBER(::dexplan::Parameter, maximum),
      DEXPLAN_DETAIL_MEMBER(::dexplan::Parameter, size),
      DEXPLAN_DETAIL_MEMBER(::dexplan::Parameter, choices),
      DEXPLAN_DETAIL_MEMBER(::dexplan::Parameter, doc),
      DEXPLAN_DETAIL_MEMBER(::dexplan::Parameter, entry)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::ParameterSchema", DEXPLAN_DETAIL_SHAPE(::dexplan::ParameterSchema)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::Plugin", DEXPLAN_DETAIL_SHAPE(::dexplan::Plugin)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::Rng", DEXPLAN_DETAIL_SHAPE(::dexplan::Rng)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::Deadline", DEXPLAN_DETAIL_SHAPE(::dexplan::Deadline)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::WorldView", DEXPLAN_DETAIL_SHAPE(::dexplan::WorldView)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::MechanicsQuery", DEXPLAN_DETAIL_SHAPE(::dexplan::MechanicsQuery),
      DEXPLAN_DETAIL_MEMBER(::dexplan::MechanicsQuery, object_pose),
      DEXPLAN_DETAIL_MEMBER(::dexplan::MechanicsQuery, object_twist),
      DEXPLAN_DETAIL_MEMBER(::dexplan::MechanicsQuery, environment_contacts),
      DEXPLAN_DETAIL_MEMBER(::dexplan::MechanicsQuery, environment_mode),
      DEXPLAN_DETAIL_MEMBER(::dexplan::MechanicsQuery, robot_contacts),
      DEXPLAN_DETAIL_MEMBER(::dexplan::MechanicsQuery, need_forces)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::MechanicsResult", DEXPLAN_DETAIL_SHAPE(::dexplan::MechanicsResult),
      DEXPLAN_DETAIL_MEMBER(::dexplan::MechanicsResult, feasible),
      DEXPLAN_DETAIL_MEMBER(::dexplan::MechanicsResult, environment_forces),
      DEXPLAN_DETAIL_MEMBER(::dexplan::MechanicsResult, robot_forces),
      DEXPLAN_DETAIL_MEMBER(::dexplan::MechanicsResult, resulting_twist)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::Mechanics::Capabilities",
      DEXPLAN_DETAIL_SHAPE(::dexplan::Mechanics::Capabilities),
      DEXPLAN_DETAIL_MEMBER(::dexplan::Mechanics::Capabilities, checks_forces),
      DEXPLAN_DETAIL_MEMBER(::dexplan::Mechanics::Capabilities, balance),
      DEXPLAN_DETAIL_MEMBER(::dexplan::Mechanics::Capabilities, step_duration),
      DEXPLAN_DETAIL_MEMBER(::dexplan::Mechanics::Capabilities, environment_forces)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::Mechanics", DEXPLAN_DETAIL_SHAPE(::dexplan::Mechanics)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::Feature", DEXPLAN_DETAIL_SHAPE(::dexplan::Feature),
      DEXPLAN_DETAIL_MEMBER(::dexplan::Feature, name),
      DEXPLAN_DETAIL_MEMBER(::dexplan::Feature, value)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::ContactPlacement", DEXPLAN_DETAIL_SHAPE(::dexplan::ContactPlacement),
      DEXPLAN_DETAIL_MEMBER(::dexplan::ContactPlacement, timestep),
      DEXPLAN_DETAIL_MEMBER(::dexplan::ContactPlacement, surface_points),
      DEXPLAN_DETAIL_MEMBER(::dexplan::ContactPlacement, contacts)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::PathSummary", DEXPLAN_DETAIL_SHAPE(::dexplan::PathSummary),
      DEXPLAN_DETAIL_MEMBER(::dexplan::PathSummary, object_poses),
      DEXPLAN_DETAIL_MEMBER(::dexplan::PathSummary, environment_contacts),
      DEXPLAN_DETAIL_MEMBER(::dexplan::PathSummary, robot_path),
      DEXPLAN_DETAIL_MEMBER(::dexplan::PathSummary, last_feasible_timestep),
      DEXPLAN_DETAIL_MEMBER(::dexplan::PathSummary, start),
      DEXPLAN_DETAIL_MEMBER(::dexplan::PathSummary, goal),
      DEXPLAN_DETAIL_MEMBER(::dexplan::PathSummary, translation_weight),
      DEXPLAN_DETAIL_MEMBER(::dexplan::PathSummary, rotation_weight),
      DEXPLAN_DETAIL_MEMBER(::dexplan::PathSummary, num_fingers),
      DEXPLAN_DETAIL_MEMBER(::dexplan::PathSummary, object_center)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::ContactCandidate", DEXPLAN_DETAIL_SHAPE(::dexplan::ContactCandidate),
      DEXPLAN_DETAIL_MEMBER(::dexplan::ContactCandidate, timestep),
      DEXPLAN_DETAIL_MEMBER(::dexplan::ContactCandidate, contacts),
      DEXPLAN_DETAIL_MEMBER(::dexplan::ContactCandidate, environment_contacts),
      DEXPLAN_DETAIL_MEMBER(::dexplan::ContactCandidate, object_center)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::Task", DEXPLAN_DETAIL_SHAPE(::dexplan::Task)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::RelocationRequest", DEXPLAN_DETAIL_SHAPE(::dexplan::RelocationRequest),
      DEXPLAN_DETAIL_MEMBER(::dexplan::RelocationRequest, object_pose),
      DEXPLAN_DETAIL_MEMBER(::dexplan::RelocationRequest, from),
      DEXPLAN_DETAIL_MEMBER(::dexplan::RelocationRequest, to)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::RelocationPath", DEXPLAN_DETAIL_SHAPE(::dexplan::RelocationPath),
      DEXPLAN_DETAIL_MEMBER(::dexplan::RelocationPath, status),
      DEXPLAN_DETAIL_MEMBER(::dexplan::RelocationPath, failure),
      DEXPLAN_DETAIL_MEMBER(::dexplan::RelocationPath, fingertip_waypoints),
      DEXPLAN_DETAIL_MEMBER(::dexplan::RelocationPath, joint_waypoints),
      DEXPLAN_DETAIL_MEMBER(::dexplan::RelocationPath, order)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::ExecutionStep", DEXPLAN_DETAIL_SHAPE(::dexplan::ExecutionStep),
      DEXPLAN_DETAIL_MEMBER(::dexplan::ExecutionStep, object_pose),
      DEXPLAN_DETAIL_MEMBER(::dexplan::ExecutionStep, contacts),
      DEXPLAN_DETAIL_MEMBER(::dexplan::ExecutionStep, free_fingertips)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::FingertipTarget", DEXPLAN_DETAIL_SHAPE(::dexplan::FingertipTarget),
      DEXPLAN_DETAIL_MEMBER(::dexplan::FingertipTarget, kind),
      DEXPLAN_DETAIL_MEMBER(::dexplan::FingertipTarget, aim),
      DEXPLAN_DETAIL_MEMBER(::dexplan::FingertipTarget, surface)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::Robot::Capabilities", DEXPLAN_DETAIL_SHAPE(::dexplan::Robot::Capabilities),
      DEXPLAN_DETAIL_MEMBER(::dexplan::Robot::Capabilities, relocation_planner),
      DEXPLAN_DETAIL_MEMBER(::dexplan::Robot::Capabilities, contact_sampler),
      DEXPLAN_DETAIL_MEMBER(::dexplan::Robot::Capabilities, joint_export),
      DEXPLAN_DETAIL_MEMBER(::dexplan::Robot::Capabilities, visual_geometry)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::VisualElement", DEXPLAN_DETAIL_SHAPE(::dexplan::VisualElement),
      DEXPLAN_DETAIL_MEMBER(::dexplan::VisualElement, kind),
      DEXPLAN_DETAIL_MEMBER(::dexplan::VisualElement, link),
      DEXPLAN_DETAIL_MEMBER(::dexplan::VisualElement, finger),
      DEXPLAN_DETAIL_MEMBER(::dexplan::VisualElement, pose),
      DEXPLAN_DETAIL_MEMBER(::dexplan::VisualElement, shape),
      DEXPLAN_DETAIL_MEMBER(::dexplan::VisualElement, vertices),
      DEXPLAN_DETAIL_MEMBER(::dexplan::VisualElement, triangles),
      DEXPLAN_DETAIL_MEMBER(::dexplan::VisualElement, mesh_file),
      DEXPLAN_DETAIL_MEMBER(::dexplan::VisualElement, mesh_scale),
      DEXPLAN_DETAIL_MEMBER(::dexplan::VisualElement, color),
      DEXPLAN_DETAIL_MEMBER(::dexplan::VisualElement, opacity)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::Robot", DEXPLAN_DETAIL_SHAPE(::dexplan::Robot)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::OptimizationProblem", DEXPLAN_DETAIL_SHAPE(::dexplan::OptimizationProblem),
      DEXPLAN_DETAIL_MEMBER(::dexplan::OptimizationProblem, steps),
      DEXPLAN_DETAIL_MEMBER(::dexplan::OptimizationProblem, object),
      DEXPLAN_DETAIL_MEMBER(::dexplan::OptimizationProblem, robot),
      DEXPLAN_DETAIL_MEMBER(::dexplan::OptimizationProblem, mechanics),
      DEXPLAN_DETAIL_MEMBER(::dexplan::OptimizationProblem, world),
      DEXPLAN_DETAIL_MEMBER(::dexplan::OptimizationProblem, translation_weight),
      DEXPLAN_DETAIL_MEMBER(::dexplan::OptimizationProblem, rotation_weight),
      DEXPLAN_DETAIL_MEMBER(::dexplan::OptimizationProblem, max_step),
      DEXPLAN_DETAIL_MEMBER(::dexplan::OptimizationProblem, penetration_limit),
      DEXPLAN_DETAIL_MEMBER(::dexplan::OptimizationProblem, contact_gap_limit)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::OptimizationResult", DEXPLAN_DETAIL_SHAPE(::dexplan::OptimizationResult),
      DEXPLAN_DETAIL_MEMBER(::dexplan::OptimizationResult, success),
      DEXPLAN_DETAIL_MEMBER(::dexplan::OptimizationResult, message),
      DEXPLAN_DETAIL_MEMBER(::dexplan::OptimizationResult, steps),
      DEXPLAN_DETAIL_MEMBER(::dexplan::OptimizationResult, joints),
      DEXPLAN_DETAIL_MEMBER(::dexplan::OptimizationResult, times),
      DEXPLAN_DETAIL_MEMBER(::dexplan::OptimizationResult, relocation_times),
      DEXPLAN_DETAIL_MEMBER(::dexplan::OptimizationResult, reference_timing)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::StepTiming", DEXPLAN_DETAIL_SHAPE(::dexplan::StepTiming),
      DEXPLAN_DETAIL_MEMBER(::dexplan::StepTiming, times),
      DEXPLAN_DETAIL_MEMBER(::dexplan::StepTiming, relocation)),
  DEXPLAN_DETAIL_LAYOUT("dexplan::Optimizer", DEXPLAN_DETAIL_SHAPE(::dexplan::Optimizer)),
};
inline constexpr std::uint32_t kBoundaryLayoutCount =
    static_cast<std::uint32_t>(sizeof(kBoundaryLayouts) / sizeof(kBoundaryLayouts[0]));

DEXPLAN_SDK_NAMESPACE_END

#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif
