#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/hal/policy_loop.h"

#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "bayes_imitation/core/learning/cell_table.h"
#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/inference/policy.h"
#include "bayes_imitation/sim/simulator.h"

namespace bayes_imitation {
namespace {

const std::string kSource = BAYES_IMITATION_SOURCE_DIR;

// A table where every cell saw (300 mm/s, 10 deg/s) twice: zero variance, so
// every decision is exactly that.
Policy ConstantPolicy() {
  std::shared_ptr<const FeatureModelInterface> model = CreateFeatureModel("paper");
  CellTable table(model->CellCount());
  for (int cell = 0; cell < model->CellCount(); ++cell) {
    table.Add(cell, 300, 10);
    table.Add(cell, 300, 10);
  }
  return Policy(model, table, PolicyOptions());
}

TEST(PolicyLoopTest, DecidesOncePerNewScanAndDrivesTheSimulatedBase) {
  sim::Simulator sim(sim::LoadWorld(kSource + "/worlds/box.yaml"), sim::SimOptions());
  Policy policy = ConstantPolicy();
  PolicyLoop loop(&policy, &sim, &sim);
  int decisions = 0;
  for (int i = 0; i < 200; ++i) {  // 2 s at 100 Hz: scans at 0, 0.1, ..., 2.0 minus the last
    const auto decision = loop.Step();
    if (decision) {
      ++decisions;
      EXPECT_EQ(decision->trans_mm_s, 300);
      EXPECT_EQ(decision->rot_deg_s, 10);
      EXPECT_EQ(decision->source, PolicyDecision::Source::kCell);
    }
    EXPECT_FALSE(loop.Step().has_value());  // same scan: no second decision
    sim.Step();
  }
  EXPECT_EQ(decisions, 20);
  EXPECT_NEAR(loop.last_scan()->time_s, 1.9, 1e-9);
  // 300 mm/s is reached after 1 s at 300 mm/s^2, 10 deg/s after 0.1 s.
  EXPECT_NEAR(sim.GetVel(), 300, 1e-3);
  EXPECT_NEAR(sim.GetRotVel(), 10, 1e-3);
}

}  // namespace
}  // namespace bayes_imitation
