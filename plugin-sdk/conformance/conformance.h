#pragma once
/// @file
/// The conformance tiers of dexplan-plugin-check. Each tier registers GoogleTest tests for one plugin of a loaded
/// library: the load and lifecycle tiers for every plugin, a contract tier per kind (mechanics, robot, task and
/// optimizer), and the threads tier for every plugin.

#include <memory>
#include <string>

#include "dexplan/sdk/plugin_library.h"

namespace dexplan::conformance {

/// Handshake and identity: the manifest passed the host's checks, the id is valid, the object identifies itself.
void RegisterLoadTier(const std::shared_ptr<const PluginLibrary>& library, const PluginInfo& plugin);

/// Create and destroy 100 times, configure with defaults, reject unknown keys and bad values, reject calls before
/// Configure, and let only dexplan error types escape.
void RegisterLifecycleTier(const std::shared_ptr<const PluginLibrary>& library, const PluginInfo& plugin);

/// Mechanics plugins only (does nothing for other kinds): the canonical cases of mechanics_cases.h with their
/// required verdicts (feasible for every model; infeasible for every model that checks forces), structurally sound
/// results on every case (force vector sizes, forces inside their friction cones, zero on separating contacts, static
/// balance at rest), the same results on repeat and from a second object, contract errors for bad inputs (a mode of
/// the wrong size, a non-unit normal, a non-finite twist), and only dexplan errors on unusual but valid queries.
void RegisterMechanicsTier(const std::shared_ptr<const PluginLibrary>& library, const PluginInfo& plugin);

/// Robot plugins only (does nothing for other kinds), configured with their defaults and probed with a fixed cloud
/// of candidate contacts (a few thousand points in cubes of half-size 0.05 to 50 around the origin with random unit
/// normals, and each projected onto the planes x = 0, y = 0 and z = 0), at the identity object pose and at a turned
/// and shifted one (the same world points in the object frame): some candidate is reachable; every finger's
/// reachable candidates pass IsReachable and InverseKinematics, whose joints ForwardKinematics maps back onto the
/// contact; the candidates it does not reach, and points 1e7 away, are rejected by both; the same inputs give the
/// same results (also the contact sampler with generators of the same seed and the relocation planner, and after
/// them); bad sizes, fingers and normals are contract errors; the joint export gives one finite row per step; point
/// contacts are finite, unit and at least one per active finger; one joint name and one positive velocity limit per
/// joint.
void RegisterRobotTier(const std::shared_ptr<const PluginLibrary>& library, const PluginInfo& plugin);

/// Task plugins only (does nothing for other kinds), configured like the others: on fixed sample paths (a single
/// pose; a push and a pivot as Level 1 sees it; the same with finger placements and relocations; a loop back to the
/// start; a long in-hand turn with 4 fingers; a path far from the origin), the Level-1 and Level-2 features are
/// named once each and finite, and the rewards of them finite and in [0, 1]; ModeProbabilities and
/// ChildProbabilities (up to 1000 entries) are non-negative and sum to 1 within 1e-9; RelocationTimestepWeights
/// are non-negative, not all zero, one per candidate timestep; contact-candidate weights are finite and
/// non-negative; value estimates are finite and lambda in [0, 1]; and every answer is the same on repeat.
void RegisterTaskTier(const std::shared_ptr<const PluginLibrary>& library, const PluginInfo& plugin);

/// Optimizer plugins only (does nothing for other kinds), with a world, a robot and quasi-static mechanics of the
/// checker's own, on small problems (a unit box pushed along a table by one point finger, with and without a
/// relocation; the box lifted between two fingers): a successful result keeps the number of steps, the start, the
/// goal and the relocation poses, does not penetrate the table beyond the penetration limit, keeps the recorded
/// environment contacts on it, jumps no further than max_step, and has finite forces; a failure says why; the same
/// input gives the same output and is not modified; and on a 1500-step push it returns within 10 % of its
/// deadline (0.3 s, and at once for a deadline that has passed).
void RegisterOptimizerTier(const std::shared_ptr<const PluginLibrary>& library, const PluginInfo& plugin);

/// Every kind (Threads/<id>.ConcurrentInstancesAgree): the SDK's concurrency contract (plugin.h), that separate
/// instances may be used from several threads at once. 4 instances, each configured on its own, answer the probes of
/// their kind's tier (threads_probes.h: the robot tier's determinism contacts, reachable points, contact sampler
/// with fixed seeds and relocation planner in empty worlds; the mechanics cases; the task calls on the sample
/// paths; the optimizer's small problems) from 4 threads at once, 3 times, and every answer must be, bit for bit,
/// what one of them answered alone before. A mismatch names the probe, the instance, the round and both answers. In
/// a ThreadSanitizer build a data race ends the check at its report.
void RegisterThreadsTier(const std::shared_ptr<const PluginLibrary>& library, const PluginInfo& plugin);

}  // namespace dexplan::conformance
