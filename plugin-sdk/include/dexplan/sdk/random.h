#pragma once
/// @file
/// The one random number generator of dexplan. It is seeded once per run and passed explicitly to everything that
/// draws random numbers, so the same seed gives the same plan, byte for byte, on every machine: the engine
/// (xoshiro256**) and every distribution below are defined here, not by the standard library.

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "dexplan/sdk/export.h"
#include "dexplan/sdk/version.h"

DEXPLAN_SDK_NAMESPACE_BEGIN

class DEXPLAN_SDK_API Rng {
 public:
  explicit Rng(std::uint64_t seed = 0);

  /// 64 uniformly random bits.
  std::uint64_t NextU64();
  /// Uniform in [0, 1), 53 bits of resolution.
  double Uniform01();
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform01(); }
  /// Uniform integer in [0, n); n must be positive. Unbiased (rejection sampling).
  std::uint64_t UniformInt(std::uint64_t n);
  /// True with probability p.
  bool Bernoulli(double p) { return Uniform01() < p; }
  /// Standard normal (Box-Muller, no cached second value).
  double Normal();
  /// A rotation uniformly distributed on SO(3) (Shoemake's method).
  Eigen::Quaterniond UniformRotation();
  /// An index drawn with probability proportional to `weights` (non-negative, not all zero).
  std::size_t Discrete(const std::vector<double>& weights);
  /// Shuffles `items` in place (Fisher-Yates).
  template <class T>
  void Shuffle(std::vector<T>& items) {
    for (std::size_t i = items.size(); i > 1; --i) {
      std::swap(items[i - 1], items[UniformInt(i)]);
    }
  }
  /// A new generator whose stream is determined by this one's state; advances this generator.
  Rng Split();

  // UniformRandomBitGenerator, so the engine can drive standard algorithms where determinism is not required.
  using result_type = std::uint64_t;
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }
  result_type operator()() { return NextU64(); }

 private:
  std::uint64_t s_[4];
};

DEXPLAN_SDK_NAMESPACE_END
