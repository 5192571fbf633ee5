// Contact-mode enumeration speed (issue target: under 50 us for 4 contacts).
#include <benchmark/benchmark.h>

#include "dexplan/modes/contact_modes.h"

namespace {

std::vector<dexplan::ContactPoint> BoxOnPlane() {
  std::vector<dexplan::ContactPoint> c;
  for (double x : {-0.5, 0.5}) {
    for (double y : {-0.5, 0.5}) c.emplace_back(dexplan::Vector3(x, y, -0.5), dexplan::Vector3::UnitZ());
  }
  return c;
}

void BM_EnumerateCsModes_BoxOnPlane(benchmark::State& state) {
  const auto contacts = BoxOnPlane();
  for (auto _ : state) benchmark::DoNotOptimize(dexplan::EnumerateCsModes(contacts));
}
BENCHMARK(BM_EnumerateCsModes_BoxOnPlane);

void BM_EnumerateCsModes_BoxInCorner(benchmark::State& state) {
  auto contacts = BoxOnPlane();
  for (double y : {-0.5, 0.5}) {
    for (double z : {-0.5, 0.5}) contacts.emplace_back(dexplan::Vector3(-0.5, y, z), dexplan::Vector3::UnitX());
  }
  for (auto _ : state) benchmark::DoNotOptimize(dexplan::EnumerateCsModes(contacts));
}
BENCHMARK(BM_EnumerateCsModes_BoxInCorner);

void BM_ModeOfVelocity(benchmark::State& state) {
  const auto contacts = BoxOnPlane();
  dexplan::Twist t;
  t << 1, 0, 0.2, 0, 0.3, 0;
  for (auto _ : state) benchmark::DoNotOptimize(dexplan::ModeOfVelocity(contacts, t));
}
BENCHMARK(BM_ModeOfVelocity);

}  // namespace

BENCHMARK_MAIN();
