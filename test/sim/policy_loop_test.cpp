#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/hal/policy_loop.h"

#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "bayes_imitation/core/learning/cell_table.h"
#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/core/inference/policy.h"
#include "bayes_imitation/core/runtime/session.h"
#include "bayes_imitation/sim/simulator.h"
#include "../common/constant_policy.h"

namespace bayes_imitation {
namespace {

const std::string kSource = BAYES_IMITATION_SOURCE_DIR;

using testing_util::ConstantPolicy;

TEST(PolicyLoopTest, DecidesOncePerNewScanAndDrivesTheSimulatedBase) {
  sim::Simulator sim(sim::LoadWorld(kSource + "/worlds/box.yaml"), sim::SimOptions());
  Session session(ConstantPolicy(), SessionOptions());
  PolicyLoop loop(&session, &sim, &sim);
  int decisions = 0;
  for (int i = 0; i < 200; ++i) {  // 2 s at 100 Hz: scans at 0, 0.1, ..., 2.0 minus the last
    const auto step = loop.Step();
    if (step) {
      ++decisions;
      ASSERT_TRUE(step->decision);
      const PolicyDecision& decision = *step->decision;
      EXPECT_EQ(decision.trans_mm_s, 300);
      EXPECT_EQ(decision.rot_deg_s, 10);
      EXPECT_EQ(decision.source, PolicyDecision::Source::kCell);
      EXPECT_EQ(step->driver, Driver::kRobot);
      // No limits in the HAL loop: the base ramps itself, the command is the decision.
      ASSERT_TRUE(step->command);
      EXPECT_EQ(step->command->trans_mm_s, 300);
      EXPECT_EQ(step->command->rot_deg_s, 10);
      // The run clock is the device's: scans every 0.1 s from t = 0.
      EXPECT_NEAR(step->context.run_time_s, 0.1 * (decisions - 1), 1e-9);
      EXPECT_EQ(step->context.previous.has_value(), decisions > 1);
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

// Keeps every recorded step.
class KeepSteps : public StepRecorderInterface {
 public:
  struct Kept {
    double time_s;
    StepContext context;
    Velocities velocities;
  };
  void Record(const RecordedStep& step) override { kept.push_back({step.time_s, step.context, step.velocities}); }
  std::vector<Kept> kept;
};

TEST(PolicyLoopTest, TheOperatorsCommandsDriveTheBaseAndAreRecordedWithTheActionInForce) {
  sim::Simulator sim(sim::LoadWorld(kSource + "/worlds/box.yaml"), sim::SimOptions());
  KeepSteps recorder;
  SessionOptions options;
  options.arbiter.takeover_quiet_s = 1.05;  // off the 0.1 s scan grid
  Session session(ConstantPolicy(), options, &recorder);
  PolicyLoop loop(&session, &sim, &sim);
  const Velocities first{100.0, 0.0}, second{150.0, 5.0};
  auto step = loop.Step(first);  // scan at t = 0
  ASSERT_TRUE(step);
  EXPECT_EQ(step->driver, Driver::kOperator);
  ASSERT_TRUE(step->decision) << "the policy decides on every scan, whoever drives";
  EXPECT_EQ(step->decision->trans_mm_s, 300);
  ASSERT_TRUE(step->command);
  EXPECT_EQ(step->command->trans_mm_s, 100);
  for (int i = 0; i < 10; ++i) sim.Step();  // 0.1 s: the next scan
  step = loop.Step(second);
  ASSERT_TRUE(step);
  EXPECT_EQ(step->command->trans_mm_s, 150);
  EXPECT_EQ(step->command->rot_deg_s, 5);
  ASSERT_EQ(recorder.kept.size(), 2u);
  EXPECT_FALSE(recorder.kept[0].context.previous) << "a run's first step has no previous action";
  ASSERT_TRUE(recorder.kept[1].context.previous);
  EXPECT_EQ(recorder.kept[1].context.previous->trans_mm_s, 100);  // in force when the scan came
  EXPECT_NEAR(recorder.kept[1].context.run_time_s, 0.1, 1e-9);
  ASSERT_TRUE(recorder.kept[1].context.odometry);
  // Recorded: the velocities the base measured, 0.1 s at p3dx's 300 mm/s^2 towards 100 mm/s.
  EXPECT_NEAR(recorder.kept[1].velocities.trans_mm_s, 30.0, 1.0);
  // The operator stops commanding: after the quiet time the policy drives.
  for (int s = 0; s < 21; ++s) {
    for (int i = 0; i < 10; ++i) sim.Step();
    step = loop.Step();
  }
  EXPECT_EQ(step->driver, Driver::kRobot);
  EXPECT_EQ(step->command->trans_mm_s, 300);
  EXPECT_EQ(recorder.kept.size(), 2u + 10u) << "operator steps only: 0.2 .. 1.1 s";
}

}  // namespace
}  // namespace bayes_imitation

