#pragma once
// The urdf_hand robot's per-thread caches of inverse kinematics results, with exact keys: they change no result,
// and being per thread they need no lock.
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>

#include <dexplan/sdk/types.h>

#include "kinematics.h"

namespace urdf_hand {

// Each thread's most recent unseeded inverse kinematics results, so that the IsReachable, InCollision and
// InverseKinematics calls the search makes on one set of contacts (and ReachableSurfacePoints on one pose) solve
// each finger once. Keys are exact (the configured instance, the finger, the target's bits) and Solve is
// deterministic, so the cache changes no result; it is per thread, so it needs no lock.
struct IkCache {
  struct Entry {
    std::uint64_t owner = 0;  // 0: empty
    int finger = -1;
    Eigen::Vector3d target = Eigen::Vector3d::Zero();
    std::optional<VectorX> joints;
  };
  static constexpr std::size_t kSlots = 2048;
  std::array<Entry, kSlots> slots;
};

// Per thread: the joints chosen for a finger's contact at an object pose, clear of the object where some
// solution is (UrdfHand::ClearJoints); keys are exact.
struct ClearCache {
  struct Entry {
    std::uint64_t owner = 0;  // 0: empty
    const void* world = nullptr;
    int finger = -1;
    Eigen::Vector3d target = Eigen::Vector3d::Zero();
    dexplan::Pose object_pose;
    std::optional<VectorX> joints;
    bool clear = false;  // the joints' links (but the tip) are clear of the object and the environment
  };
  static constexpr std::size_t kSlots = 2048;
  std::array<Entry, kSlots> slots;
};

inline std::uint64_t HashDoubles(std::uint64_t h, const double* values, int n) {
  for (int k = 0; k < n; ++k) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &values[k], sizeof(bits));
    h = (h ^ bits) * 0x100000001b3ull;
    h ^= h >> 29;
  }
  return h;
}

inline std::uint64_t NextInstanceId() {
  static std::atomic<std::uint64_t> next{1};
  return next.fetch_add(1);
}

}  // namespace urdf_hand
