#pragma once
/// @file
/// The conformance tiers of dexplan-plugin-check. Each tier registers GoogleTest tests for one plugin of a loaded
/// library: the load and lifecycle tiers for every plugin, and a contract tier per kind (so far: mechanics).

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

}  // namespace dexplan::conformance
