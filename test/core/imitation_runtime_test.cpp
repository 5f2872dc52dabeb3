// The robot side without ROS (core/runtime/ImitationRuntime): learn mode
// records the operator's drive and learns the log on exit as `learn` does;
// run mode drives from a model and reports an explanation only when it
// changes. Expected values by hand from the records given.
#include "bayes_imitation/core/runtime/imitation_runtime.h"

#include <string>

#include <gtest/gtest.h>

#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/core/io/model_file.h"
#include "core_test_util.h"

namespace bayes_imitation {
namespace {

using testing_util::FarScan;
using testing_util::TempDir;

ImitationRuntimeOptions Options(ImitationMode mode, const TempDir& dir) {
  ImitationRuntimeOptions o;
  o.mode = mode;
  o.log_path = dir.File(mode == ImitationMode::kLearn ? "learn.log" : "corrections.log");
  o.model_path = dir.File("model.yaml");
  o.feature_model = "paper";
  o.learn_on_exit = true;
  VelocityLimits limits;  // no ramps: a command is the policy's sample itself
  limits.trans_accel_mm_s2 = limits.trans_decel_mm_s2 = 0.0;
  limits.rot_accel_deg_s2 = limits.rot_decel_deg_s2 = 0.0;
  o.session.limits = limits;
  o.session.record = mode == ImitationMode::kLearn ? RecordSteps::kAll : RecordSteps::kOperator;
  return o;
}

TEST(ImitationRuntimeTest, LearnModeRecordsAndLearnsTheLogOnExit) {
  TempDir dir;
  const ImitationRuntimeOptions options = Options(ImitationMode::kLearn, dir);
  {
    ImitationRuntime runtime(options);
    EXPECT_EQ(runtime.description(), "Recording to " + options.log_path);
    EXPECT_EQ(runtime.explainer(), nullptr);
    const Scan scan = FarScan({{80, 250}});  // the paper's cell 75
    for (int i = 0; i < 10; ++i) {
      // Measured velocities alternate 100 and 300 mm/s: mean 200.
      const ImitationStep step = runtime.Step(scan, 0.1 * i, 0.1 * i, Pose2D{}, Velocities{i % 2 ? 300.0 : 100.0, 0.0});
      EXPECT_FALSE(step.recording_zero_velocities);
      EXPECT_FALSE(step.explanation);
    }
    EXPECT_EQ(runtime.records(), 10);
    EXPECT_EQ(runtime.table().At(75).translation_mm_s.n(), 10);  // the live table
    EXPECT_EQ(runtime.LearnOnExit(), options.model_path + " from 10 records (0 without cell), 1 cells seen");
  }
  const Model model = LoadModel(options.model_path);
  EXPECT_TRUE(model.has_provenance);
  EXPECT_EQ(model.table.At(75).translation_mm_s.n(), 10);
  EXPECT_DOUBLE_EQ(model.table.At(75).translation_mm_s.mean(), 200.0);
}

TEST(ImitationRuntimeTest, LearnModeWithoutOdometryRecordsZeroAndSaysSo) {
  TempDir dir;
  ImitationRuntime runtime(Options(ImitationMode::kLearn, dir));
  const ImitationStep step = runtime.Step(FarScan(), 0.0, 0.0, std::nullopt, std::nullopt);
  EXPECT_TRUE(step.recording_zero_velocities);
  EXPECT_EQ(runtime.table().At(*CreateFeatureModel("paper")->Cell(FarScan())).translation_mm_s.mean(), 0.0);
}

// A velocity `learn` would refuse (beyond any robot: 20 m/s) never reaches
// the log, so the log stays learnable.
TEST(ImitationRuntimeTest, LearnModeKeepsAbsurdVelocitiesOutOfTheLog) {
  TempDir dir;
  ImitationRuntime runtime(Options(ImitationMode::kLearn, dir));
  EXPECT_FALSE(runtime.Step(FarScan(), 0.0, 0.0, Pose2D{}, Velocities{100.0, 0.0}).not_recorded);
  EXPECT_TRUE(runtime.Step(FarScan(), 0.1, 0.1, Pose2D{}, Velocities{20000.0, 0.0}).not_recorded);
  EXPECT_EQ(runtime.records(), 1);
  EXPECT_NE(runtime.LearnOnExit(), "");  // the log learns
}

TEST(ImitationRuntimeTest, RunModeDrivesAndExplainsOnlyChanges) {
  TempDir dir;
  {
    Model taught = Model::Named("paper");
    taught.table.Add(75, 300.0, 10.0);
    taught.table.Add(75, 300.0, 10.0);
    SaveModel(dir.File("model.yaml"), taught);
  }
  ImitationRuntimeOptions options = Options(ImitationMode::kRun, dir);
  options.learn_on_exit = false;
  ImitationRuntime runtime(options);
  EXPECT_NE(runtime.description().find("1 of 180 cells seen"), std::string::npos) << runtime.description();
  ASSERT_NE(runtime.explainer(), nullptr);
  const Scan scan = FarScan({{80, 250}});
  const ImitationStep first = runtime.Step(scan, 0.0, 0.0, std::nullopt, std::nullopt);
  EXPECT_EQ(first.step.driver, Driver::kRobot);
  ASSERT_TRUE(first.step.command);
  EXPECT_DOUBLE_EQ(first.step.command->trans_mm_s, 300.0);  // no spread: the mean
  EXPECT_TRUE(first.explanation);
  const ImitationStep second = runtime.Step(scan, 0.1, 0.1, std::nullopt, std::nullopt);
  EXPECT_FALSE(second.explanation) << "the same cell and teacher: nothing new to say";
  bool takes_over = false;
  runtime.OnOperatorCommand({0.0, 0.0}, 0.15, &takes_over);
  EXPECT_TRUE(takes_over);
  EXPECT_EQ(runtime.LearnOnExit(), "");  // run mode learns nothing on exit
}

}  // namespace
}  // namespace bayes_imitation
