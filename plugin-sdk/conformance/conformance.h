#pragma once
/// @file
/// The conformance tiers of dexplan-plugin-check. Each tier registers GoogleTest tests for one plugin of a loaded
/// library; later SDK versions add per-kind contract tiers here.

#include <memory>
#include <string>

#include "dexplan/sdk/plugin_library.h"

namespace dexplan::conformance {

/// Handshake and identity: the manifest passed the host's checks, the id is valid, the object identifies itself.
void RegisterLoadTier(const std::shared_ptr<const PluginLibrary>& library, const PluginInfo& plugin);

/// Create and destroy 100 times, configure with defaults, reject unknown keys and bad values, reject calls before
/// Configure, and let only dexplan error types escape.
void RegisterLifecycleTier(const std::shared_ptr<const PluginLibrary>& library, const PluginInfo& plugin);

}  // namespace dexplan::conformance
