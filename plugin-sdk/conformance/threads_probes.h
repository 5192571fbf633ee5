#pragma once
/// @file
/// The probes of dexplan-plugin-check's threads tier (threads_tier.cc): the questions each kind's tier asks, each
/// as a function of a plugin instance whose answer is text with every bit of every number, so that what instances
/// answer while they run at once can be compared with what one instance answered alone. Each kind's probes are
/// built in its tier's source file, from that tier's own cases.

#include <functional>
#include <string>
#include <vector>

#include "dexplan/sdk/mechanics.h"
#include "dexplan/sdk/optimizer.h"
#include "dexplan/sdk/robot.h"
#include "dexplan/sdk/task.h"
#include "robot_probes.h"

namespace dexplan::conformance {

/// One question to a plugin instance of interface T. `ask` runs on several threads at once (each with its own
/// instance): it only reads what it shares with the others (the inputs it captured, a WorldView). A dexplan error
/// it throws is an answer too (threads_tier.cc words it).
template <class T>
struct Probe {
  std::string name;  ///< the call and its inputs, for messages
  std::function<std::string(const T&)> ask;
};

/// The mechanics tier's canonical and unusual cases (mechanics_cases.h), each asked of CheckStep or
/// CheckRelocation; the canonical ones also without forces (MechanicsQuery::need_forces false).
std::vector<Probe<Mechanics>> MechanicsProbes();

/// The robot tier's determinism contacts (IsReachable, InverseKinematics and ForwardKinematics of its joints,
/// InverseKinematics and InCollision in an empty world, PointContacts), ReachableSurfacePoints of some fingers, the
/// contact sampler with generators of fixed seeds and the relocation planner, each in an empty world one per pass
/// that every thread queries. The probes refer to `data`, which must outlive them.
std::vector<Probe<Robot>> RobotProbes(const TierData& data, const Reach& reach);

/// The task tier's calls: the features and rewards of its sample paths at both levels, the action probabilities,
/// the weights and the value estimates.
std::vector<Probe<Task>> TaskProbes();

/// The optimizer tier's small problems, each with a robot and mechanics of its own and one world all share, and a
/// deadline they are not meant to reach (an answer cut short by it would depend on timing).
std::vector<Probe<Optimizer>> OptimizerProbes();

}  // namespace dexplan::conformance
