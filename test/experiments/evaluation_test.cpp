#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/experiments/evaluation.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "bayes_imitation/core/learning/cell_table.h"
#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/learning/learn_from_source.h"
#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/core/learning/provenance.h"
#include "bayes_imitation/core/io/scan_log.h"
#include "bayes_imitation/core/features/paper_feature_model.h"

#include "bayes_imitation/experiments/clearance.h"
#include "bayes_imitation/experiments/route.h"
#include "bayes_imitation/experiments/teaching.h"

#include <cmath>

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

// Scenario 1's qf (4700, 450) faces the south wall: the laser, 100 mm ahead
// of the centre, reads 350 mm straight ahead (beam 80, cone 3; beam 79 reads
// 350.05 in cone 2): D = lround(3.5) = 4, A = 5 * 3 + 2 = 17, cell 107.
// Within 100 mm the laser is 250..450 mm from the wall: D 3..5 only.
TEST(EvaluationTest, GoalCellsOfScenario1ByHand) {
  const sim::WorldSpec world = sim::LoadWorld(kSource + "/worlds/scenario1.yaml");
  const std::vector<int> cells = GoalCells(world, PaperFeatureModel());
  EXPECT_TRUE(std::binary_search(cells.begin(), cells.end(), 107));
  for (int cell : cells) {
    EXPECT_GE(cell / 30 + 1, 3) << cell;
    EXPECT_LE(cell / 30 + 1, 5) << cell;
  }
}

// With odometry that starts at zero where each run starts (as RosAria's), a
// pose-keyed model's goal cells are read in that run's frame: the operator
// stopping at scenario 1's goal from varied starts (where the
// goal's world pose falls in other pose bins than the goal seen from the
// start) stops in one of them.
TEST(EvaluationTest, GoalCellsFollowStartOriginOdometry) {
  const sim::WorldSpec world = sim::LoadWorld(kSource + "/worlds/scenario1.yaml");
  Model model = Model::Named("config");  // names the cells only
  model.table = CellTable(model.features().CellCount());
  EvaluationOptions options;
  options.trials = 4;
  options.operator_drives = true;
  options.varied_starts = true;
  options.seed = 7;
  options.odometry.origin = sim::OdometryOrigin::kStart;
  for (const TrialResult& r : RunEvaluation(world, model, options)) {
    SCOPED_TRACE(r.trial);
    ASSERT_EQ(r.outcome, TrialOutcome::kGoalReached) << r.detail;
    EXPECT_TRUE(r.end_cell_is_goal_cell) << (r.end_cell ? *r.end_cell : -1);
  }
}

// The teacher, judged by the evaluation itself: from q0 and from varied
// starts it reaches every goal and stops in the goal pose's cell, goes below
// the first obstacle (the lower corridor of scenario 2), and laps scenario 3
// at its route's 450 mm from the wall without zigzag.
TEST(EvaluationTest, OperatorAloneReachesEveryGoalAndLapsStraight) {
  for (const std::string name : {"scenario1", "scenario2", "scenario3"}) {
    SCOPED_TRACE(name);
    const sim::WorldSpec world = sim::LoadWorld(kSource + "/worlds/" + name + ".yaml");
    Model model = Model::Named("paper");  // names the cells only
    model.table = CellTable(180);
    EvaluationOptions options;
    options.trials = 6;
    options.operator_drives = true;
    options.seed = 4;
    for (bool varied : {false, true}) {
      SCOPED_TRACE(varied);
      options.varied_starts = varied;
      for (const TrialResult& r : RunEvaluation(world, model, options)) {
        SCOPED_TRACE(r.trial);
        EXPECT_EQ(r.fallback_decisions, 0);
        if (name == "scenario3") {
          EXPECT_EQ(r.outcome, TrialOutcome::kCompleted) << r.detail;
          EXPECT_GE(r.laps, 2);
          EXPECT_NEAR(r.wall_distance_mean_mm, 450.0, 30.0);
          EXPECT_LT(r.wall_distance_sd_mm, 30.0);
          EXPECT_EQ(r.first_obstacle, Passage::kNone);  // no obstacle
        } else {
          EXPECT_EQ(r.outcome, TrialOutcome::kGoalReached) << r.detail;
          EXPECT_TRUE(r.end_cell_is_goal_cell) << (r.end_cell ? *r.end_cell : -1);
          EXPECT_EQ(r.first_obstacle, Passage::kBelow);
          EXPECT_FALSE(r.first_off_route.has_value());
        }
      }
    }
  }
}

// The operator's demonstrations are ordinary ARIA-style logs: learning the
// log with the core's reader (what `learn` does with a human session) gives
// the table teach learned, up to the log's whole-mm XY pairs: a reading
// comes back up to 1 mm longer, which moves a scan whose two nearest cones
// tie (a flat wall) or whose nearest reading sits at a Distance boundary.
TEST(EvaluationTest, TeachingLogLearnsTheSameTable) {
  const sim::WorldSpec world = sim::LoadWorld(kSource + "/worlds/scenario1.yaml");
  TeachingOptions options;
  options.budgets_min = {1.5};
  options.seed = 5;
  options.feature_model = "paper";
  options.log_path = testing::TempDir() + "/teaching_log_test.log";
  const Model taught = RunTeaching(world, options).back().model;
  Model learned(CreateFeatureModel("paper"));
  ScanLogReader reader(options.log_path);
  const ModelInput input = LearnSession(&reader, &learned);
  std::remove(options.log_path.c_str());
  EXPECT_EQ(input.records, 900);  // 90 s of operator-driven scans at 10 Hz
  int64_t total = 0, moved = 0;
  for (int cell = 0; cell < taught.table.CellCount(); ++cell) {
    const CellStats& a = taught.table.At(cell);
    const CellStats& b = learned.table.At(cell);
    total += a.translation_mm_s.n();
    moved += std::abs(a.translation_mm_s.n() - b.translation_mm_s.n());
    if (a.translation_mm_s.n() >= 50) {
      EXPECT_NEAR(a.translation_mm_s.mean(), b.translation_mm_s.mean(), 10.0) << cell;
    }
  }
  EXPECT_EQ(total, 900);
  EXPECT_LE(moved, 2 * 45);  // each moved scan counts twice; at most 5 % of the scans move
}

// A test model for the evaluation's localisation figures: the paper's cells,
// and a tracker whose place estimate is the odometry (the truth, with a
// perfect odometry in the world frame) plus a known offset: 100 mm and 5 deg
// (within the bounds) on even steps, 12 deg (outside) on odd steps.
class OffsetPlaceTracker : public CellTrackerInterface {
 public:
  explicit OffsetPlaceTracker(const FeatureModelInterface* cells) : cells_(cells) {}
  std::optional<int> Update(const Scan& scan, const StepContext& context) override {
    const bool even = steps_++ % 2 == 0;
    const Pose2D o = *context.odometry;
    place_.world = even ? Pose2D{o.x_mm + 100.0, o.y_mm, o.theta_deg + 5.0} : Pose2D{o.x_mm, o.y_mm, o.theta_deg + 12.0};
    return cells_->Cell(scan);
  }
  std::optional<PlaceEstimate> Place() const override { return steps_ > 0 ? std::optional(place_) : std::nullopt; }

 private:
  const FeatureModelInterface* cells_;
  int64_t steps_ = 0;
  PlaceEstimate place_;
};

class OffsetPlaceModel : public PaperFeatureModel {
 public:
  std::unique_ptr<CellTrackerInterface> NewTracker(const CellTable&) const override {
    return std::make_unique<OffsetPlaceTracker>(this);
  }
};

TEST(EvaluationTest, LocalisedShareCountsTheStepsWithinTheBounds) {
  const sim::WorldSpec world = sim::LoadWorld(kSource + "/worlds/scenario1.yaml");
  TeachingOptions teaching;
  teaching.budgets_min = {0.5};
  teaching.feature_model = "paper";
  const Model taught = RunTeaching(world, teaching).back().model;
  Model model(std::make_shared<OffsetPlaceModel>());
  model.table = taught.table;
  EvaluationOptions options;
  options.trials = 2;
  options.classifier.time_limit_s = 20;
  options.threads = 1;
  const std::vector<TrialResult> results = RunEvaluation(world, model, options);
  int64_t decisions = 0, within = 0;
  for (const TrialResult& r : results) {
    ASSERT_GT(r.decisions, 10);
    // Every decision has an estimate; steps 0, 2, 4, ... are within.
    EXPECT_EQ(r.place_steps, r.decisions);
    EXPECT_EQ(r.localised_steps, (r.decisions + 1) / 2);
    EXPECT_FALSE(r.recovery_s.has_value());  // never moved
    decisions += r.decisions;
    within += (r.decisions + 1) / 2;
  }
  const EvaluationSummary s = Summarize(results);
  ASSERT_TRUE(s.localised_share.has_value());
  EXPECT_DOUBLE_EQ(*s.localised_share, static_cast<double>(within) / decisions);
  EXPECT_EQ(s.moved, 0);
  // A model without a place: no share at all.
  EXPECT_FALSE(Summarize(RunEvaluation(world, taught, options)).localised_share.has_value());
}

// Kidnapped at 5 s: put down on the route (within 1 mm of it), heading along
// it within 20 deg, free, at the first scan at or after 5 s; the odometry
// not told, so the odometry-based estimate above is not back within bounds.
TEST(EvaluationTest, KidnapPutsTheRobotOnTheRouteHeadingAlongIt) {
  const sim::WorldSpec world = sim::LoadWorld(kSource + "/worlds/scenario1.yaml");
  TeachingOptions teaching;
  teaching.budgets_min = {0.5};
  teaching.feature_model = "paper";
  Model model(std::make_shared<OffsetPlaceModel>());
  model.table = RunTeaching(world, teaching).back().model.table;
  EvaluationOptions options;
  options.trials = 6;
  options.classifier.time_limit_s = 15;
  options.threads = 1;
  options.kidnap_s = 5.0;
  const std::vector<TrialResult> results = RunEvaluation(world, model, options);
  const Route route = RouteForWorld(world);
  const ClearanceMap clearance(world);
  std::vector<double> xs;
  for (const TrialResult& r : results) {
    if (r.time_s < 5.0) continue;  // ended (bumped) before the kidnap
    ASSERT_TRUE(r.moved_at_s.has_value());
    EXPECT_NEAR(*r.moved_at_s, 5.0, 1e-9);
    ASSERT_TRUE(r.moved_to.has_value());
    const RouteProjection on = route.Project({r.moved_to->x_mm, r.moved_to->y_mm});
    EXPECT_LT(on.lateral_mm, 1.0);
    const sim::PointMm d = route.DirectionAt(on.s_mm);
    EXPECT_LE(std::abs(sim::AngleDiffDeg(r.moved_to->theta_deg, std::atan2(d.y_mm, d.x_mm) * 180.0 / M_PI)), 20.0 + 1e-9);
    EXPECT_GT(clearance.FootprintClearanceMm(*r.moved_to), 0.0);
    EXPECT_GE(r.progress_after_move, 0.0);  // the best arc length after the put-down never falls behind it
    xs.push_back(r.moved_to->x_mm);
  }
  ASSERT_GE(xs.size(), 2u);
  EXPECT_NE(xs[0], xs[1]);  // seeded per trial
  // The same seed puts every trial down at the same place again.
  const std::vector<TrialResult> again = RunEvaluation(world, model, options);
  for (size_t k = 0; k < results.size(); ++k) {
    EXPECT_EQ(results[k].moved_to.has_value(), again[k].moved_to.has_value());
    if (results[k].moved_to) {
      EXPECT_EQ(results[k].moved_to->x_mm, again[k].moved_to->x_mm);
    }
  }
}

// teach learns on the path of `learn` (SessionLearner): its models carry
// the provenance of one session whose segments are the operator's stretches
// (each demonstration and each takeover), and unlearning it empties them.
TEST(EvaluationTest, TaughtModelsCarryTheirSessionsProvenance) {
  const sim::WorldSpec world = sim::LoadWorld(kSource + "/worlds/scenario1.yaml");
  TeachingOptions options;
  options.budgets_min = {0.5, 1.5};
  options.seed = 5;
  options.feature_model = "paper";
  const std::vector<TeachingSnapshot> snapshots = RunTeaching(world, options);
  ASSERT_EQ(snapshots.size(), 2u);
  for (const TeachingSnapshot& snapshot : snapshots) {
    SCOPED_TRACE(snapshot.budget_min);
    const Model& model = snapshot.model;
    EXPECT_TRUE(model.has_provenance);
    EXPECT_EQ(CheckProvenance(model), "");
    ASSERT_EQ(model.inputs.size(), 1u);
    const ModelInput& input = model.inputs[0];
    EXPECT_EQ(input.session, 1);
    EXPECT_EQ(model.next_session_id, 2);
    EXPECT_EQ(input.path, "scripted operator (not logged)");
    // 10 Hz of operator-driven scans for the budget.
    EXPECT_EQ(input.records, static_cast<int64_t>(snapshot.budget_min * 600 + 0.5));
    EXPECT_EQ(input.records, snapshot.stats.operator_samples);
    EXPECT_EQ(input.skipped_no_cell, snapshot.stats.skipped_no_cell);
    int stretches = snapshot.stats.demonstrations;
    for (const auto& [reason, count] : snapshot.stats.takeovers) stretches += count;
    EXPECT_EQ(static_cast<int>(input.segments.size()), stretches);
    // The file keeps the record-order totals and the contributions as they are.
    const std::string path = testing::TempDir() + "/taught_provenance_test.yaml";
    SaveModel(path, model);
    const Model reloaded = LoadModel(path);
    std::remove(path.c_str());
    EXPECT_EQ(reloaded.contributions.size(), model.contributions.size());
    for (int cell = 0; cell < model.table.CellCount(); ++cell) {
      EXPECT_EQ(reloaded.table.At(cell).translation_mm_s.mean(), model.table.At(cell).translation_mm_s.mean());
      EXPECT_EQ(reloaded.table.At(cell).rotation_deg_s.m2(), model.table.At(cell).rotation_deg_s.m2());
    }
    Model unlearned = model;
    const Removal removal = RemoveContribution(&unlearned, {1, 0});
    EXPECT_EQ(removal.records, input.records);
    EXPECT_EQ(unlearned.table.SeenCells(), 0);
  }
  // The earlier budget is a prefix of the later one: its segments too, but the last
  // (still open at the snapshot).
  const std::vector<ModelSegment>& early = snapshots[0].model.inputs[0].segments;
  const std::vector<ModelSegment>& late = snapshots[1].model.inputs[0].segments;
  ASSERT_LE(early.size(), late.size());
  for (size_t i = 0; i + 1 < early.size(); ++i) {
    EXPECT_EQ(early[i].records, late[i].records);
    EXPECT_EQ(early[i].last_scan_id, late[i].last_scan_id);
  }
}

// teach --varied-starts: that share of the autonomous runs starts in the
// start region; 0 (the default) teaches exactly what it taught before.
TEST(TeachingTest, VariedStartShareStartsThatShareOfTheAutonomousRuns) {
  const sim::WorldSpec world = sim::LoadWorld(kSource + "/worlds/scenario1.yaml");
  TeachingOptions options;
  options.budgets_min = {1.5};
  options.seed = 4;
  const TeachingSnapshot none = RunTeaching(world, options).back();
  EXPECT_EQ(none.stats.varied_start_runs, 0);
  options.varied_start_share = 1.0;
  const TeachingSnapshot all = RunTeaching(world, options).back();
  ASSERT_GT(all.stats.autonomous_runs, 0);
  EXPECT_EQ(all.stats.varied_start_runs, all.stats.autonomous_runs);
  options.varied_start_share = 0.5;
  const TeachingSnapshot half = RunTeaching(world, options).back();
  EXPECT_LE(half.stats.varied_start_runs, half.stats.autonomous_runs);
  // Starting elsewhere teaches other data.
  bool differs = false;
  for (int c = 0; c < none.model.table.CellCount() && !differs; ++c) {
    differs = none.model.table.At(c).translation_mm_s.n() != all.model.table.At(c).translation_mm_s.n();
  }
  EXPECT_TRUE(differs);
  options.varied_start_share = 1.5;
  EXPECT_THROW(RunTeaching(world, options), std::invalid_argument);
}

}  // namespace
}  // namespace experiments
}  // namespace bayes_imitation
