// config_side's position source after a kidnap (docs/models.md, "config_side",
// "Recovering from a kidnap"): the rules of AnchoredWallOdometry by hand, a
// re-anchor of WallAlignedOdometry by hand, and a surprise found and
// re-anchored in a box world ray-cast here, against the true pose.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "bayes_imitation/core/features/anchored_wall_odometry.h"
#include "bayes_imitation/core/features/config_side_feature_model.h"
#include "bayes_imitation/core/features/place_feature_model.h"
#include "bayes_imitation/core/features/wall_compass.h"
#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/core/learning/cell_table.h"
#include "bayes_imitation/core/learning/model.h"
#include "bayes_imitation/core/localisation/place_mapper.h"
#include "bayes_imitation/core/localisation/pose_math.h"
#include "ray_cast_walls.h"

namespace bayes_imitation {
namespace {

using localisation::Between;
using localisation::Compose;
using localisation::DegToRad;
using localisation::FilterEstimate;
using localisation::NormalizeDeg;
using localisation::PlaceMap;
using A = AnchoredWallOdometry;

TEST(AnchoredWallOdometryTest, RulesByHand) {
  // (0, 0, 170) and (300, 400, -170): 500 mm apart, 20 deg apart across +-180.
  EXPECT_TRUE(A::Within({0, 0, 170}, {300, 400, -170}, 500.0, 20.0));
  EXPECT_FALSE(A::Within({0, 0, 170}, {300, 400, -170}, 499.0, 20.0));
  EXPECT_FALSE(A::Within({0, 0, 170}, {300, 400, -170}, 500.0, 19.0));
  // A tenth of the way from (0, 0, 170) to (100, -50, -170): (10, -5), 170 + 2 = 172.
  const Pose2D b = A::Blend({0, 0, 170}, {100, -50, -170}, 0.1);
  EXPECT_NEAR(b.x_mm, 10.0, 1e-9);
  EXPECT_NEAR(b.y_mm, -5.0, 1e-9);
  EXPECT_NEAR(b.theta_deg, 172.0, 1e-9);
  // The confidence gate: 150 mm, 10 deg, weight 0.5 pass; more does not; NaN never.
  FilterEstimate e;
  e.spread_mm = 150.0;
  e.spread_deg = 10.0;
  e.cluster_weight = 0.5;
  EXPECT_TRUE(A::Confident(e));
  e.spread_mm = 151.0;
  EXPECT_FALSE(A::Confident(e));
  e.spread_mm = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(A::Confident(e));
}

// Readings with no wall in them (all at the range limit): the compass sees
// nothing, so WallAlignedOdometry passes the odometry through.
Scan OpenScan() {
  Scan scan;
  scan.ranges_mm.fill(kMaxRangeMm);
  return scan;
}

TEST(AnchoredWallOdometryTest, ReanchorOfTheWallFrameByHand) {
  WallAlignedOdometry frame;
  StepContext c;
  c.odometry = Pose2D{0, 0, 30};
  c.run_time_s = 0.0;
  frame.Update(OpenScan(), c);
  c.odometry = Pose2D{100, 0, 30};
  c.run_time_s = 2.0;
  ASSERT_NEAR(frame.Update(OpenScan(), c)->x_mm, 100.0, 1e-9);  // passed through
  // Put it at (1000, 500) facing 90: the correction becomes 90 - 30 = 60.
  const Pose2D moved = frame.Reanchor({1000, 500, 90});
  EXPECT_NEAR(moved.x_mm, 1000.0, 1e-9);
  EXPECT_NEAR(frame.correction_deg(), 60.0, 1e-9);
  // The odometry then goes 100 mm along its heading 30: (100 + 86.603, 50).
  // Turned by 60 that is 100 mm along 90: (1000, 600), heading 30 + 60 = 90.
  c.odometry = Pose2D{100 + 100 * std::cos(DegToRad(30)), 100 * std::sin(DegToRad(30)), 30};
  c.run_time_s = 2.1;
  const std::optional<Pose2D> next = frame.Update(OpenScan(), c);
  ASSERT_TRUE(next);
  EXPECT_NEAR(next->x_mm, 1000.0, 1e-6);
  EXPECT_NEAR(next->y_mm, 600.0, 1e-6);
  EXPECT_NEAR(next->theta_deg, 90.0, 1e-9);
}

// A 5 m x 2 m box with a 400 mm pillar near its east end (so neither a
// 180-degree twin nor a look-alike along it), ray-cast by hand.
const std::vector<testing_util::WallSegment>& Box() {
  static const std::vector<testing_util::WallSegment> walls = {
      {0, 0, 5000, 0}, {5000, 0, 5000, 2000}, {5000, 2000, 0, 2000}, {0, 2000, 0, 0},
      {3600, 1200, 4000, 1200}, {4000, 1200, 4000, 1600}, {4000, 1600, 3600, 1600}, {3600, 1600, 3600, 1200}};
  return walls;
}
Scan ScanAt(const Pose2D& robot) {
  return testing_util::RayCastScan(Scan(), Box(), robot, PlaceFeatureModel::kLaserXMm);
}

// The taught map: one run along y = 700 from x = 500 to 4500 facing east,
// its odometry zero at its start (500, 700, 0), so the taught frame is the
// world shifted by (-500, -700).
std::shared_ptr<const PlaceMap> TaughtMap() {
  localisation::PlaceMapper mapper(PlaceMap(), PlaceFeatureModel::kLaserXMm);
  const Pose2D start{500, 700, 0};
  double t = 0.0;
  for (double x = 500.0; x <= 4500.0; x += 30.0, t += 0.1) {
    StepContext c;
    c.odometry = Between(start, {x, 700, 0});
    c.run_time_s = t;
    mapper.Observe(ScanAt({x, 700, 0}), c);
  }
  return std::make_shared<PlaceMap>(mapper.map());
}

// One run from (500, 700, 0) at 30 mm per 0.1 s step, its odometry zero
// there; from step `kidnap_step` on the truth is `moved_mm` further west
// than the odometry says (put down there, the odometry not told).
struct RunResult {
  int reanchors_before = 0, reanchors_after = 0;
  double worst_plain_mm = 0.0;  // before the kidnap: |W - WallAlignedOdometry's|
  Pose2D last_w, last_truth;
  int first_reanchor_step = -1;
};
RunResult Drive(int steps, int kidnap_step, double moved_mm = 1200.0, A::TaughtWay taught_way = nullptr) {
  A frame(TaughtMap(), PlaceFeatureModel::RunFilterOptions(), 7, std::move(taught_way));
  WallAlignedOdometry plain;
  const Pose2D start{500, 700, 0};
  RunResult r;
  for (int k = 0; k < steps; ++k) {
    const Pose2D odometry_truth{500.0 + 30.0 * k, 700, 0};  // where the odometry says
    const Pose2D truth = k >= kidnap_step ? Pose2D{odometry_truth.x_mm - moved_mm, 700, 0} : odometry_truth;
    StepContext c;
    c.odometry = Between(start, odometry_truth);
    c.run_time_s = 0.1 * k;
    const Scan scan = ScanAt(truth);
    const std::optional<Pose2D> w = frame.Update(scan, c);
    const std::optional<Pose2D> p = plain.Update(scan, c);
    EXPECT_TRUE(w && p);
    if (!w || !p) return r;
    if (k < kidnap_step) {
      r.worst_plain_mm = std::max(r.worst_plain_mm, std::hypot(w->x_mm - p->x_mm, w->y_mm - p->y_mm));
      r.reanchors_before = frame.reanchors();
    }
    if (frame.reanchors() > 0 && r.first_reanchor_step < 0) r.first_reanchor_step = k;
    r.reanchors_after = frame.reanchors();
    r.last_w = *w;
    r.last_truth = truth;
  }
  return r;
}

TEST(AnchoredWallOdometryTest, NormalDrivingIsTheWallAlignedOdometry) {
  // 120 steps (x 500 .. 4070) with no kidnap: never a surprise, and the pose
  // is WallAlignedOdometry's to the bit.
  const RunResult r = Drive(120, 1000);
  EXPECT_EQ(r.reanchors_after, 0);
  EXPECT_EQ(r.worst_plain_mm, 0.0);
}

TEST(AnchoredWallOdometryTest, AKidnapIsFoundAndReanchored) {
  // Kidnapped at step 70 (the odometry at x = 2600, the truth at 1400);
  // the filter is anchored from step 40 (30 start scans + 10 confident).
  // After it the pose must follow the truth relative to the run's start,
  // (truth.x - 500, 0, 0), within A::kConfidentMm (150 mm: the re-anchor takes
  // the filter's estimate, confident within that spread) and 5 deg; before it
  // nothing moved.
  const RunResult r = Drive(130, 70);
  EXPECT_EQ(r.reanchors_before, 0);
  EXPECT_EQ(r.worst_plain_mm, 0.0);
  EXPECT_GE(r.reanchors_after, 1);
  EXPECT_GE(r.first_reanchor_step, 70 + A::kSurpriseSteps - 1);
  EXPECT_LE(r.first_reanchor_step, 70 + 30) << "back within 3 s";
  EXPECT_NEAR(r.last_w.x_mm, r.last_truth.x_mm - 500.0, A::kConfidentMm);
  EXPECT_NEAR(r.last_w.y_mm, 0.0, A::kConfidentMm);
  EXPECT_NEAR(NormalizeDeg(r.last_w.theta_deg), 0.0, 5.0);
}

TEST(AnchoredWallOdometryTest, NoReanchorOntoAPoseOffTheTaughtWay) {
  // The same kidnap, but the taught way of the run's frame is x >= 2000 mm
  // only (as if teaching never drove the first 2 m there): the place the
  // laser finds, 30 k - 1200 mm from the start at step k (900 at step 70),
  // lies off it until step 107 (30 k - 1200 >= 2000), so nothing re-anchors
  // before; then it does (by step 129, the last).
  const RunResult r = Drive(130, 70, 1200.0, [](const Pose2D& w) { return w.x_mm >= 2000.0; });
  EXPECT_EQ(r.reanchors_before, 0);
  EXPECT_GE(r.first_reanchor_step, 107);
  EXPECT_NEAR(r.last_w.x_mm, r.last_truth.x_mm - 500.0, A::kConfidentMm);
}

TEST(AnchoredWallOdometryTest, ALiftBackToTheStartIsReanchoredWithoutTheFilter) {
  // Lifted at step 70 (the odometry at x = 2600) and put back at the start
  // (500, 700, 0): the onset is step 70, where the start moved on by the
  // odometry since (nothing yet) explains the scan; five such steps running
  // re-anchor at step 74, to (30 (k - 70), 0, 0) at step k, exactly the
  // truth relative to the start (the odometry has no error here).
  const RunResult r = Drive(130, 70, 2100.0);
  EXPECT_EQ(r.reanchors_before, 0);
  EXPECT_EQ(r.first_reanchor_step, 74);
  EXPECT_NEAR(r.last_w.x_mm, r.last_truth.x_mm - 500.0, 1.0);
  EXPECT_NEAR(r.last_w.y_mm, 0.0, 1.0);
  EXPECT_NEAR(NormalizeDeg(r.last_w.theta_deg), 0.0, 0.5);
}

TEST(AnchoredWallOdometryTest, WithoutAMapOnlyTheOdometryRuns) {
  A frame(std::make_shared<PlaceMap>(), PlaceFeatureModel::RunFilterOptions(), 7);
  StepContext c;
  c.odometry = Pose2D{0, 0, 0};
  ASSERT_TRUE(frame.Update(ScanAt({500, 700, 0}), c));
  EXPECT_FALSE(frame.Place());
  EXPECT_EQ(frame.Describe().find('|'), std::string::npos) << frame.Describe();
}

TEST(AnchoredWallOdometryTest, ConfigSideKeepsItsMapInTheModelText) {
  const ConfigSideFeatureModel plain;
  EXPECT_EQ(plain.LearnedText(), "");  // an older file's model: nothing beside the CPT
  const ConfigSideFeatureModel learned(TaughtMap());
  const std::string text = learned.LearnedText();
  ASSERT_FALSE(text.empty());
  const auto back = learned.WithLearnedText(text);
  EXPECT_EQ(back->LearnedText(), text);
  EXPECT_TRUE(SameFeatureModel(plain, *back));  // the same cells and parameters
  EXPECT_THROW(plain.WithLearnedText("not a map"), std::invalid_argument);
}

TEST(AnchoredWallOdometryTest, ModelFilesWithAndWithoutAMapLoad) {
  // A file without a map (as every config_side file before this change)
  // loads as config_side with no map and runs on the odometry alone; one
  // with a map gives it back unchanged.
  const std::string plain_path = testing::TempDir() + "/config_side_no_map.yaml";
  SaveModel(plain_path, Model(std::make_shared<ConfigSideFeatureModel>()));
  const Model plain = LoadModel(plain_path);
  EXPECT_EQ(plain.feature_model_name(), "config_side");
  EXPECT_EQ(plain.features().LearnedText(), "");
  const auto tracker = plain.features().NewTracker(plain.table, 3);
  StepContext c;
  c.odometry = Pose2D{0, 0, 0};
  tracker->Update(ScanAt({500, 700, 0}), c);
  EXPECT_FALSE(tracker->Place());

  const std::string mapped_path = testing::TempDir() + "/config_side_map.yaml";
  SaveModel(mapped_path, Model(std::make_shared<ConfigSideFeatureModel>(TaughtMap())));
  const Model mapped = LoadModel(mapped_path);
  EXPECT_EQ(mapped.features().LearnedText(), ConfigSideFeatureModel(TaughtMap()).LearnedText());
  const auto located = mapped.features().NewTracker(mapped.table, 3);
  located->Update(ScanAt({500, 700, 0}), c);
  EXPECT_TRUE(located->Place());
}

}  // namespace
}  // namespace bayes_imitation
