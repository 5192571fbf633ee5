// Times the mechanics checks on the planner's typical query: a box on a table (4 environment contacts) with 3
// patch fingers (9 robot point contacts). Run: build/bin/dexplan_mechanics_bench
#include <benchmark/benchmark.h>

#include "scenes.h"

namespace {

void Run(benchmark::State& state, const std::string& id, const scenes::Scene& scene, bool expected,
         const dexplan::Config& config = dexplan::Config()) {
  auto mechanics = scenes::Load(id, config);
  if (mechanics->CheckStep(scene.query, scene.object).feasible != expected) {
    state.SkipWithError("unexpected verdict");
    return;
  }
  for (auto _ : state) {
    dexplan::MechanicsResult r = mechanics->CheckStep(scene.query, scene.object);
    benchmark::DoNotOptimize(r);
  }
}

dexplan::Config NnlsForces() {
  dexplan::Config c = dexplan::Config::Map();
  c.Set("minimum_norm_forces", dexplan::Config::Bool(false));
  return c;
}

// Feasible at once (quasi-static balance); the default reports minimum-norm forces.
void BM_Quasistatic(benchmark::State& state) { Run(state, "quasistatic", scenes::BoxOnTableWithThreePatchFingers(), true); }
void BM_QuasistaticNnlsForces(benchmark::State& state) {
  Run(state, "quasistatic", scenes::BoxOnTableWithThreePatchFingers(), true, NnlsForces());
}
// Infeasible: the same box asked to slide along +x with nothing pushing it.
void BM_QuasistaticInfeasible(benchmark::State& state) {
  scenes::Scene s = scenes::BoxOnTableWithThreePatchFingers();
  s.query.robot_contacts.clear();
  s.query.environment_mode = dexplan::ContactMode::AllContacting(4);
  s.query.object_twist << 1, 0, 0, 0, 0, 0;
  Run(state, "quasistatic", s, false);
}
// Quasi-dynamic, first stage enough: the same static box.
void BM_QuasidynamicStatic(benchmark::State& state) {
  Run(state, "quasidynamic", scenes::BoxOnTableWithThreePatchFingers(), true);
}
// Quasi-dynamic through the second stage (the LSEI over [v; lambda]): the box dragged along +x by 3 patch fingers
// on its top face whose friction (0.2) is below the table's (0.3), the corners contacting in a CS-only mode. No
// quasi-static balance exists, and dynamically the box would decelerate, so the step is rejected after the QP.
void BM_QuasidynamicSecondStage(benchmark::State& state) {
  scenes::Scene s = scenes::BoxOnTable();
  s.query.environment_mode = dexplan::ContactMode::AllContacting(4);
  for (const double x : {-0.25, 0.0, 0.25}) {
    scenes::Append(s.query.robot_contacts, scenes::Patch(dexplan::Vector3(x, 0, 0.5), -dexplan::Vector3::UnitZ()));
  }
  s.query.object_twist << 1, 0, 0, 0, 0, 0;
  s.object.robot_friction = 0.2;
  Run(state, "quasidynamic", s, false);
}

BENCHMARK(BM_Quasistatic);
BENCHMARK(BM_QuasistaticNnlsForces);
BENCHMARK(BM_QuasistaticInfeasible);
BENCHMARK(BM_QuasidynamicStatic);
BENCHMARK(BM_QuasidynamicSecondStage);

}  // namespace

BENCHMARK_MAIN();
