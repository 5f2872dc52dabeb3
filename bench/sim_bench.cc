// Costs of the simulator: one 161-beam scan, one physics step, and the
// headless real-time factor on scenario 1 with the laser at 10 Hz.
#include <memory>
#include <string>

#include <benchmark/benchmark.h>

#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/core/learning/cell_table.h"
#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/inference/policy.h"
#include "bayes_imitation/core/runtime/session.h"
#include "bayes_imitation/hal/policy_loop.h"
#include "bayes_imitation/sim/simulator.h"

namespace bayes_imitation {
namespace sim {
namespace {

WorldSpec Scenario1() {
  static const WorldSpec world = LoadWorld(std::string(BAYES_IMITATION_SOURCE_DIR) + "/worlds/scenario1.yaml");
  return world;
}

// One scan from q0 in scenario 1 (walls and both obstacles in view).
void BM_Scan161Beams(benchmark::State& state) {
  Simulator sim(Scenario1(), SimOptions());
  SimLaser laser(sim.spec().robot.laser, sim.laser().mount(), 1);
  for (auto _ : state) {
    Scan scan = laser.Sense(sim.world(), sim.robot_body(), 0.0);
    benchmark::DoNotOptimize(scan);
  }
  state.counters["beams_per_s"] = benchmark::Counter(161.0 * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Scan161Beams);

// One fixed 10 ms physics step (diff drive, Box2D, odometry), no laser, the
// robot turning on the spot so the broad phase and contacts are exercised.
void BM_PhysicsStep(benchmark::State& state) {
  SimOptions options;
  options.laser_enabled = false;
  Simulator sim(Scenario1(), options);
  sim.SetVel(0);
  sim.SetRotVel(60);
  for (auto _ : state) sim.Step();
  benchmark::DoNotOptimize(sim.TruePose());
}
BENCHMARK(BM_PhysicsStep);

// Drives a varied pattern; range(0) = 1 adds the policy loop (constant table).
void BM_HeadlessScenario1(benchmark::State& state) {
  const bool with_policy = state.range(0) == 1;
  std::shared_ptr<const FeatureModelInterface> model = CreateFeatureModel("paper");
  CellTable table(model->CellCount());
  for (int cell = 0; cell < model->CellCount(); ++cell) {
    table.Add(cell, 200, 30);
    table.Add(cell, 300, -30);
  }
  const double sim_seconds = 60.0;
  for (auto _ : state) {
    Simulator sim(Scenario1(), SimOptions());
    Session session(std::make_unique<Policy>(model, table, PolicyOptions()), SessionOptions());
    PolicyLoop loop(&session, &sim, &sim);
    const int64_t steps = static_cast<int64_t>(sim_seconds / sim.time_step_s());
    for (int64_t i = 0; i < steps; ++i) {
      if (with_policy) {
        loop.Step();
      } else if (i % 100 == 0) {
        sim.SetVel(i % 200 == 0 ? 300 : 0);
        sim.SetRotVel(i % 200 == 0 ? 0 : 45);
      }
      sim.Step();
    }
    benchmark::DoNotOptimize(sim.TruePose());
  }
  // Simulated seconds per second of CPU time on one core.
  state.counters["real_time_factor"] =
      benchmark::Counter(sim_seconds * state.iterations(), benchmark::Counter::kIsRate);
}
// CPU time, so the factor is per core even when other processes share the machine.
BENCHMARK(BM_HeadlessScenario1)->Arg(0)->Arg(1)->ArgNames({"policy"})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sim
}  // namespace bayes_imitation

BENCHMARK_MAIN();
