// VELOCITY-UNDER-MODE speed (issue target: under 5 us per QP).
#include <benchmark/benchmark.h>

#include "dexplan/motion/motion.h"

namespace {

std::vector<dexplan::ContactPoint> BoxOnPlane() {
  std::vector<dexplan::ContactPoint> c;
  for (double x : {-0.5, 0.5}) {
    for (double y : {-0.5, 0.5}) c.emplace_back(dexplan::Vector3(x, y, -0.5), dexplan::Vector3::UnitZ());
  }
  return c;
}

dexplan::ContactMode Mode(const std::string& s, bool sticking) {
  std::vector<dexplan::ContactState> states;
  for (char c : s) states.push_back(c == '0' ? dexplan::ContactState::kContacting : dexplan::ContactState::kSeparating);
  return sticking ? dexplan::ContactMode(states, std::vector<dexplan::SlidingDirection>(s.size())) : dexplan::ContactMode(states);
}

void BM_VelocityUnderMode(benchmark::State& state, const std::string& mode, bool sticking) {
  const auto contacts = BoxOnPlane();
  const dexplan::ContactMode m = Mode(mode, sticking);
  dexplan::Twist desired;
  desired << 0.3, -0.2, 0.5, 0.1, 0.4, -0.2;
  for (auto _ : state) benchmark::DoNotOptimize(dexplan::VelocityUnderMode(contacts, m, desired));
}
BENCHMARK_CAPTURE(BM_VelocityUnderMode, slide_cs_only, std::string("0000"), false);
BENCHMARK_CAPTURE(BM_VelocityUnderMode, edge_pivot_sticking, std::string("0011"), true);
BENCHMARK_CAPTURE(BM_VelocityUnderMode, corner_pivot_cs_only, std::string("0111"), false);
BENCHMARK_CAPTURE(BM_VelocityUnderMode, lift_off, std::string("1111"), false);

}  // namespace

BENCHMARK_MAIN();
