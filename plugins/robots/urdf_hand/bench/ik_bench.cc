// Inverse kinematics of one 4-joint finger (the test hand's index finger: yaw and three flexion joints) on random
// reachable targets (forward kinematics of random joints within the limits): damped least squares from the nearest
// sampled seeds, Ceres' bounded solver alone, and both (DLS, then Ceres where it fails). Reports the time per IK
// and the share of targets found ("found", 1 = all).
//   build-a/bin/dexplan_urdf_hand_bench [--benchmark_min_time=2]
#include <benchmark/benchmark.h>

#include <dexplan/sdk/random.h>

#include "kinematics.h"

namespace {

using urdf_hand::IkOptions;
using urdf_hand::Kinematics;
using urdf_hand::VectorX;

const Kinematics& Hand() {
  static const Kinematics hand = [] {
    urdf_hand::FingertipSpec index;
    index.link = "index_tip";
    return Kinematics(urdf_hand::LoadModel(URDF_HAND_FIXTURES "/two_finger.urdf", {}), {index}, {}, {}, 20000);
  }();
  return hand;
}

std::vector<urdf_hand::Vector3> Targets(int n) {
  const auto& finger = Hand().finger(0);
  dexplan::Rng rng(2026);
  std::vector<urdf_hand::Vector3> targets;
  for (int i = 0; i < n; ++i) {
    VectorX q(finger.size());
    for (int k = 0; k < finger.size(); ++k) q[k] = rng.Uniform(finger.lower[k], finger.upper[k]);
    targets.push_back(Hand().Tip(0, q));
  }
  return targets;
}

void RunIk(benchmark::State& state, const IkOptions& options) {
  const auto targets = Targets(10000);
  std::size_t i = 0;
  std::int64_t found = 0, tried = 0;
  for (auto _ : state) {
    const auto q = Hand().Solve(0, targets[i], nullptr, options);
    benchmark::DoNotOptimize(q);
    found += q.has_value() ? 1 : 0;
    ++tried;
    i = (i + 1) % targets.size();
  }
  state.counters["found"] = static_cast<double>(found) / static_cast<double>(std::max<std::int64_t>(1, tried));
}

void BM_IkDls(benchmark::State& state) {
  IkOptions o;
  o.use_ceres = false;
  RunIk(state, o);
}
void BM_IkCeres(benchmark::State& state) {
  IkOptions o;
  o.use_dls = false;
  RunIk(state, o);
}
void BM_IkDlsThenCeres(benchmark::State& state) { RunIk(state, IkOptions{}); }
// Targets a few centimetres off reachable ones in random directions: many are out of reach, some just inside
// the reach grid's cells, the costly case (every seed tried).
void BM_IkNearMisses(benchmark::State& state) {
  auto targets = Targets(10000);
  dexplan::Rng rng(7);
  for (auto& t : targets) t += 0.03 * urdf_hand::Vector3(rng.Normal(), rng.Normal(), rng.Normal()).normalized();
  std::size_t i = 0;
  std::int64_t found = 0, tried = 0, rejected = 0;
  for (auto _ : state) {
    rejected += Hand().finger(0).reach.MayReach(targets[i]) ? 0 : 1;
    const auto q = Hand().Solve(0, targets[i]);
    benchmark::DoNotOptimize(q);
    found += q.has_value() ? 1 : 0;
    ++tried;
    i = (i + 1) % targets.size();
  }
  state.counters["found"] = static_cast<double>(found) / static_cast<double>(std::max<std::int64_t>(1, tried));
  state.counters["grid_rejected"] = static_cast<double>(rejected) / static_cast<double>(std::max<std::int64_t>(1, tried));
}

void BM_ForwardKinematicsAndJacobian(benchmark::State& state) {
  VectorX q = Hand().finger(0).rest;
  urdf_hand::Jacobian j;
  for (auto _ : state) benchmark::DoNotOptimize(Hand().Tip(0, q, &j));
}

BENCHMARK(BM_IkDls)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IkCeres)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IkDlsThenCeres)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IkNearMisses)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ForwardKinematicsAndJacobian)->Unit(benchmark::kNanosecond);

}  // namespace

BENCHMARK_MAIN();
