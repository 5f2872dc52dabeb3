#include "bayes_imitation/experiments/evaluation.h"

#include <string>

#include <gtest/gtest.h>

#include "bayes_imitation/experiments/teaching.h"

namespace bayes_imitation {
namespace experiments {
namespace {

const std::string kSource = BAYES_IMITATION_SOURCE_DIR;

Model Teach(const sim::WorldSpec& world, uint64_t seed) {
  TeachingOptions options;
  options.budgets_min = {0.5, 1.5};
  options.seed = seed;
  const std::vector<TeachingSnapshot> snapshots = RunTeaching(world, options);
  EXPECT_EQ(snapshots.size(), 2u);
  // Teaching minutes are operator-driven scans at 10 Hz.
  EXPECT_EQ(snapshots.back().stats.operator_samples, 900);
  EXPECT_NEAR(snapshots.back().stats.operator_s, 90.0, 1e-9);
  EXPECT_GE(snapshots.back().stats.demonstrations, 1);
  return snapshots.back().model;
}

TEST(EvaluationTest, SameSeedSameTableWhateverTheThreads) {
  const sim::WorldSpec world = sim::LoadWorld(kSource + "/worlds/scenario1.yaml");
  const Model a = Teach(world, 3), b = Teach(world, 3);
  for (int cell = 0; cell < a.table.CellCount(); ++cell) {
    ASSERT_EQ(a.table.At(cell).translation_mm_s.n(), b.table.At(cell).translation_mm_s.n());
    ASSERT_EQ(a.table.At(cell).translation_mm_s.mean(), b.table.At(cell).translation_mm_s.mean());
    ASSERT_EQ(a.table.At(cell).rotation_deg_s.m2(), b.table.At(cell).rotation_deg_s.m2());
  }
  EvaluationOptions options;
  options.trials = 6;
  options.varied_starts = true;
  options.seed = 9;
  options.classifier.time_limit_s = 40;
  options.threads = 1;
  const std::vector<TrialResult> one = RunEvaluation(world, a, options);
  options.threads = 2;
  const std::vector<TrialResult> two = RunEvaluation(world, a, options);
  ASSERT_EQ(one.size(), 6u);
  ASSERT_EQ(two.size(), 6u);
  for (size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].outcome, two[i].outcome);
    EXPECT_EQ(one[i].end.x_mm, two[i].end.x_mm);
    EXPECT_EQ(one[i].end.y_mm, two[i].end.y_mm);
    EXPECT_EQ(one[i].start.theta_deg, two[i].start.theta_deg);
    EXPECT_NE(one[i].outcome, TrialOutcome::kRunning);
  }
  // Varied starts really vary, from the world's start region.
  EXPECT_NE(one[0].start.x_mm, one[1].start.x_mm);
  for (const TrialResult& r : one) {
    EXPECT_GE(r.start.x_mm, 300.0);
    EXPECT_LE(r.start.x_mm, 700.0);
    EXPECT_GE(r.start.theta_deg, -135.0);
    EXPECT_LE(r.start.theta_deg, -45.0);
  }
  const EvaluationSummary s = Summarize(one);
  EXPECT_EQ(s.trials, 6);
  EXPECT_EQ(s.goal_reached + s.stopped_away + s.lost + s.bumped + s.completed, 6);
}

TEST(EvaluationTest, AnotherTeachingSeedTeachesAnotherTable) {
  const sim::WorldSpec world = sim::LoadWorld(kSource + "/worlds/scenario1.yaml");
  const Model a = Teach(world, 1), b = Teach(world, 2);
  bool differ = false;
  for (int cell = 0; cell < a.table.CellCount(); ++cell) {
    differ = differ || a.table.At(cell).translation_mm_s.mean() != b.table.At(cell).translation_mm_s.mean();
  }
  EXPECT_TRUE(differ);
}

TEST(EvaluationTest, WallFollowingCountsLapsAndCorners) {
  const sim::WorldSpec world = sim::LoadWorld(kSource + "/worlds/scenario3.yaml");
  TeachingOptions teaching;
  teaching.budgets_min = {3};
  const Model model = RunTeaching(world, teaching).back().model;
  EvaluationOptions options;
  options.trials = 2;
  options.classifier.time_limit_s = 30;
  const std::vector<TrialResult> results = RunEvaluation(world, model, options);
  for (const TrialResult& r : results) {
    // 30 s cannot be a whole lap (about 10.8 m at most 1 m/s... the model
    // copies 300 mm/s): corners passed match the route progress made.
    EXPECT_EQ(r.laps, 0);
    EXPECT_LE(r.corners, 4);
    EXPECT_GT(r.wall_distance_mean_mm, 0.0);
    if (r.outcome == TrialOutcome::kCompleted) {
      // From q0 (3000, 450) westwards the first corner is at 2550 mm.
      EXPECT_EQ(r.corners, r.route_progress * 10800.0 >= 2550.0 ? (r.route_progress * 10800.0 >= 3750.0 ? 2 : 1) : 0);
    }
  }
}

}  // namespace
}  // namespace experiments
}  // namespace bayes_imitation
