// The place model's localisation against hand computation (docs/models.md,
// "place"): one filter step (motion of one particle, one likelihood-field
// weight, resampling counts), the map's text, the place cell, and the map
// built from scans of a box world ray-cast here.
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bayes_imitation/core/features/config_place_feature_model.h"
#include "bayes_imitation/core/features/paper_feature_model.h"
#include "bayes_imitation/core/features/place_feature_model.h"
#include "bayes_imitation/core/features/trail_feature_model.h"
#include "bayes_imitation/core/learning/cell_table.h"
#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/core/learning/learner.h"
#include "bayes_imitation/core/learning/model.h"
#include "bayes_imitation/core/learning/session_learner.h"
#include "bayes_imitation/core/localisation/likelihood_field.h"
#include "bayes_imitation/core/localisation/particle_filter.h"
#include "bayes_imitation/core/localisation/place_map.h"
#include "bayes_imitation/core/localisation/place_mapper.h"
#include "bayes_imitation/core/localisation/pose_math.h"
#include "ray_cast_walls.h"

namespace bayes_imitation {
namespace localisation {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

GridGeometry SmallGrid() {
  GridGeometry g;
  g.resolution_mm = 50.0;
  g.origin_x_mm = 0.0;
  g.origin_y_mm = 0.0;
  g.width = 40;
  g.height = 20;
  return g;
}

Scan EmptyScan() {
  Scan scan;
  scan.ranges_mm.fill(kNaN);
  return scan;
}

TEST(LocalisationTest, MotionUpdateOfOneParticle) {
  // At (1000, 2000) facing north (90 deg), the odometry says 100 mm forward
  // and 10 deg left; noise (10, -5) mm and 1 deg in the particle's frame:
  // x = 1000 + cos 90 * 110 - sin 90 * (-5) = 1005, y = 2000 + sin 90 * 110 + cos 90 * (-5) = 2110,
  // theta = 90 + 10 + 1 = 101.
  const Pose2D p = ParticleFilter::Move({1000.0, 2000.0, 90.0}, {100.0, 0.0, 10.0}, 10.0, -5.0, 1.0);
  EXPECT_NEAR(p.x_mm, 1005.0, 1e-9);
  EXPECT_NEAR(p.y_mm, 2110.0, 1e-9);
  EXPECT_NEAR(p.theta_deg, 101.0, 1e-9);
  // The increment between two odometry readings, seen from the first, moves
  // a particle the same way whatever the odometry's origin.
  const Pose2D a{500.0, -300.0, 30.0}, b{586.6025, -250.0, 40.0};  // 100 mm along 30 deg, 10 deg left
  const Pose2D inc = Between(a, b);
  EXPECT_NEAR(inc.x_mm, 100.0, 1e-3);
  EXPECT_NEAR(inc.y_mm, 0.0, 1e-3);
  EXPECT_NEAR(inc.theta_deg, 10.0, 1e-9);
}

TEST(LocalisationTest, LikelihoodFieldByHand) {
  LikelihoodField field(SmallGrid(), LikelihoodField::Options());
  EXPECT_TRUE(field.AddHit(1110.0, 120.0));   // cell (22, 2), centre (1125, 125)
  EXPECT_FALSE(field.AddHit(1140.0, 140.0));  // the same cell
  EXPECT_FALSE(field.AddHit(-1.0, 0.0));      // outside
  EXPECT_DOUBLE_EQ(field.DistanceMm(1125.0, 125.0), 0.0);
  EXPECT_DOUBLE_EQ(field.DistanceMm(1225.0, 125.0), 100.0);                 // two cells east
  EXPECT_NEAR(field.DistanceMm(1175.0, 175.0), 50.0 * std::sqrt(2.0), 1e-4);  // one diagonal
  EXPECT_DOUBLE_EQ(field.DistanceMm(25.0, 25.0), 500.0);                    // truncated
  // log p(d) = log(exp(-d^2 / (2 * 60^2)) + 0.05): d = 0: log 1.05 = 0.048790;
  // d = 100: log(exp(-1.388889) + 0.05) = log(0.299355) = -1.206134; far: log 0.05 = -2.995732.
  EXPECT_NEAR(field.LogLikelihood(1125.0, 125.0), 0.0487902, 1e-6);
  EXPECT_NEAR(field.LogLikelihood(1225.0, 125.0), -1.2061344, 1e-6);
  EXPECT_NEAR(field.LogLikelihood(25.0, 25.0), -2.9957323, 1e-6);
  EXPECT_NEAR(field.LogLikelihood(-500.0, 25.0), -2.9957323, 1e-6);  // off the grid
}

TEST(LocalisationTest, OneBeamWeightByHand) {
  LikelihoodField field(SmallGrid(), LikelihoodField::Options());
  field.AddHit(1125.0, 125.0);
  FilterOptions options;
  options.laser_x_mm = 100.0;
  ParticleFilter filter(&field, options, 1);
  // Beam 80 points straight ahead (the filter's beams are 80 +- 6 k); from (0, 125, 0) with the laser 100 mm
  // forward, a 1000 mm reading ends at (1100, 125): the hit's cell, d = 0.
  Scan scan = EmptyScan();
  scan.ranges_mm[80] = 1000.0;
  EXPECT_NEAR(filter.ScanLogWeight({0.0, 125.0, 0.0}, scan), 0.0487902 / 4.0, 1e-6);  // / T = 4
  // 100 mm further it ends two cells east: d = 100.
  scan.ranges_mm[80] = 1100.0;
  EXPECT_NEAR(filter.ScanLogWeight({0.0, 125.0, 0.0}, scan), -1.2061344 / 4.0, 1e-6);
  // Readings that are no echo (max range), errors or NaN score nothing.
  scan.ranges_mm[80] = kMaxRangeMm;
  scan.ranges_mm[86] = 5.0;
  EXPECT_DOUBLE_EQ(filter.ScanLogWeight({0.0, 125.0, 0.0}, scan), 0.0);
}

TEST(LocalisationTest, LowVarianceResamplingCounts) {
  // Weights 0.1 0.2 0.3 0.4 (cumulative 0.1 0.3 0.6 1.0); pointers at
  // 0.12, 0.37, 0.62, 0.87 pick 1, 2, 3, 3.
  EXPECT_EQ(ParticleFilter::LowVarianceSelect({0.1, 0.2, 0.3, 0.4}, 0.12), (std::vector<int>{1, 2, 3, 3}));
  // r = 0.02: 0.02, 0.27, 0.52, 0.77 pick 0, 1, 2, 3: each count within one of N w.
  EXPECT_EQ(ParticleFilter::LowVarianceSelect({0.1, 0.2, 0.3, 0.4}, 0.02), (std::vector<int>{0, 1, 2, 3}));
  // A particle of weight 1 takes every pointer.
  EXPECT_EQ(ParticleFilter::LowVarianceSelect({0.0, 1.0, 0.0}, 0.2), (std::vector<int>{1, 1, 1}));
}

TEST(LocalisationTest, SensorUpdatePrefersTheParticleThatExplainsTheScan) {
  LikelihoodField field(SmallGrid(), LikelihoodField::Options());
  for (double y = 25.0; y < 1000.0; y += 50.0) field.AddHit(1125.0, y);  // a wall at x = 1100..1150
  FilterOptions options;
  options.particles = 2;
  options.recovery = false;
  ParticleFilter filter(&field, options, 1);
  filter.Reset({{0.0, 500.0, 0.0}, {400.0, 500.0, 0.0}}, false);
  Scan scan = EmptyScan();
  for (int b = 2; b < kScanBeams; b += 6) {
    const double a = DegToRad(BeamAngleDeg(b));
    if (std::fabs(a) < 0.3) scan.ranges_mm[static_cast<size_t>(b)] = 1125.0 / std::cos(a);  // the wall from x = 0
  }
  filter.Correct(scan, {});
  // The first ends every beam on the wall (log p = log 1.05), the second
  // 400 mm past it (log p = log 0.05): over the 5 beams within 17 deg
  // (68, 74, 80, 86, 92) its weight is exp(5 (log 0.05 - log 1.05) / 4) =
  // 0.022 of the first's, so the estimate is the first.
  const FilterEstimate e = filter.Estimate();
  EXPECT_NEAR(e.pose.x_mm, 0.0, 1.0);
  EXPECT_NEAR(e.pose.y_mm, 500.0, 1.0);
}

TEST(LocalisationTest, KldParticleCountByHand) {
  // k = 5 bins, epsilon 0.05, z 2.326: b = 2 / (9 * 4) = 0.0555556, sqrt(b) z = 0.2357023 * 2.326 = 0.5482435,
  // x = 1 - b + sqrt(b) z = 1.4926879, x^3 = 3.3258850, n = 4 / (2 * 0.05) * x^3 = 133.04 -> 134.
  EXPECT_EQ(ParticleFilter::KldParticles(5, 0.05, 2.326), 134);
  // amcl's defaults (pf_err 0.01, pf_z 0.99): x = 1 - 0.0555556 + 0.2357023 * 0.99 = 1.1777897,
  // x^3 = 1.6338147, n = 4 / 0.02 * x^3 = 326.76 -> 327.
  EXPECT_EQ(ParticleFilter::KldParticles(5, 0.01, 0.99), 327);
  // k = 2: b = 2 / 9, x = 1 - 0.2222222 + 0.4714045 * 2.326 = 1.8742834, x^3 = 6.5840447, n = 10 * x^3 -> 66.
  EXPECT_EQ(ParticleFilter::KldParticles(2, 0.05, 2.326), 66);
  EXPECT_EQ(ParticleFilter::KldParticles(1, 0.05, 2.326), 0);  // one bin: the caller's minimum
  // Bins of 500 mm x 500 mm x 10 deg: (100, 100, 5) and (400, 100, 5) share bin (0, 0, 18); (600, 100, 5) is
  // (1, 0, 18), (100, 100, -5) is (0, 0, 17), (-100, 100, 5) is (-1, 0, 18): 4 bins.
  LikelihoodField field(SmallGrid(), LikelihoodField::Options());
  ParticleFilter filter(&field, FilterOptions(), 1);
  EXPECT_EQ(filter.KldBins({{100, 100, 5}, {400, 100, 5}, {600, 100, 5}, {100, 100, -5}, {-100, 100, 5}}), 4);
  // Three pointers at 0.1 + k / 3 over weights 0.5 0.5: 0.1, 0.433 -> 0; 0.767 -> 1.
  EXPECT_EQ(ParticleFilter::LowVarianceSelect({0.5, 0.5}, 0.1, 3), (std::vector<int>{0, 0, 1}));
}

// A wall at x = 1100..1150 and the scan of it from (0, 500, 0): the beams within 17 deg.
struct WallAhead {
  LikelihoodField field{SmallGrid(), LikelihoodField::Options()};
  Scan scan = EmptyScan();
  WallAhead() {
    for (double y = 25.0; y < 1000.0; y += 50.0) field.AddHit(1125.0, y);
    for (int b = 2; b < kScanBeams; b += 6) {
      const double a = DegToRad(BeamAngleDeg(b));
      if (std::fabs(a) < 0.3) scan.ranges_mm[static_cast<size_t>(b)] = 1125.0 / std::cos(a);
    }
  }
};

TEST(LocalisationTest, KldSamplingShrinksAConvergedCloud) {
  WallAhead world;
  FilterOptions options;
  options.particles = 200;
  options.min_particles = 20;
  options.recovery = false;
  ParticleFilter filter(&world.field, options, 1);
  // 50 particles at A = (0, 500, 0), which ends the 5 beams on the wall, and 150 at B = (600, 500, 0), whose
  // beams end 600 mm past it (d truncated to 500): B's weight is (0.05 / 1.05)^(5 / 4) = 0.0222 of A's, so
  // n_eff = (50 + 150 * 0.0222)^2 / (50 + 150 * 0.0222^2) = 56.8 < 100 and the cloud is resampled. About
  // 188 of the 200 candidates are A, 12 are B: two bins ((0, 1, 18) and (1, 1, 18)), so KLD keeps 66.
  const Pose2D a{0.0, 500.0, 0.0}, b{600.0, 500.0, 0.0};
  // A first, then B (not interleaved: the low-variance pointers, 0.005 apart, would then fall in step with
  // the period A B B B, of weight 0.02, and pick B all or never).
  std::vector<Pose2D> ab(50, a);
  ab.insert(ab.end(), 150, b);
  filter.Reset(ab, false);
  filter.Correct(world.scan, {});
  EXPECT_EQ(filter.particles().size(), 66u);
  EXPECT_NEAR(filter.Estimate().pose.x_mm, 0.0, 1.0);
  // B' = (400, 500, 0) lies in A's bin (0, 1, 18): one bin, so the cloud shrinks to the minimum, 20.
  std::vector<Pose2D> ab2(50, a);
  ab2.insert(ab2.end(), 150, Pose2D{400.0, 500.0, 0.0});
  filter.Reset(ab2, false);
  EXPECT_EQ(filter.particles().size(), 200u);  // a reset restores the full count
  filter.Correct(world.scan, {});
  EXPECT_EQ(filter.particles().size(), 20u);
  // Without a minimum the count stays fixed.
  options.min_particles = 0;
  ParticleFilter fixed(&world.field, options, 1);
  fixed.Reset(ab, false);
  fixed.Correct(world.scan, {});
  EXPECT_EQ(fixed.particles().size(), 200u);
}

// The filter keeps each particle's heading cos and sin from the sensor update
// for the next motion update: that must move every particle as Move() does,
// also after the resampling has reordered the cloud.
TEST(LocalisationTest, MotionAfterASensorUpdateMovesEachParticleByItsOwnHeading) {
  WallAhead world;
  FilterOptions options;
  options.recovery = false;
  options.min_xy_mm = options.trans_noise = options.min_deg = options.rot_noise = 0.0;
  options.drift_noise_deg_per_mm = 0.0;  // no motion noise: the motion is the increment
  const Pose2D forward_left{100.0, 0.0, 10.0};
  // Two particles are never resampled (n_eff >= 1 = N / 2). A = (0, 500, 0) moves to
  // (100, 500, 10); B = (1000, 800, 90) to (1000 - sin 90 * 0, 800 + sin 90 * 100, 100) = (1000, 900, 100).
  options.particles = 2;
  ParticleFilter two(&world.field, options, 1);
  two.Reset({{0.0, 500.0, 0.0}, {1000.0, 800.0, 90.0}}, false);
  two.Correct(world.scan, {});
  two.Predict(forward_left);
  ASSERT_EQ(two.particles().size(), 2u);
  EXPECT_NEAR(two.particles()[0].pose.x_mm, 100.0, 1e-9);
  EXPECT_NEAR(two.particles()[0].pose.y_mm, 500.0, 1e-9);
  EXPECT_NEAR(two.particles()[0].pose.theta_deg, 10.0, 1e-9);
  EXPECT_NEAR(two.particles()[1].pose.x_mm, 1000.0, 1e-9);
  EXPECT_NEAR(two.particles()[1].pose.y_mm, 900.0, 1e-9);
  EXPECT_NEAR(two.particles()[1].pose.theta_deg, 100.0, 1e-9);
  // Three: A explains the wall, B and B' = (1000, 800, 90) do not (each 0.0222 of A's weight: see
  // KldSamplingShrinksAConvergedCloud), n_eff = 1.09 < 1.5, so the cloud is resampled and every
  // pointer picks A: all three then move to (100, 500, 10), not by B's heading to (0, 600, 100).
  options.particles = 3;
  ParticleFilter three(&world.field, options, 1);
  three.Reset({{1000.0, 800.0, 90.0}, {0.0, 500.0, 0.0}, {1000.0, 800.0, 90.0}}, false);
  three.Correct(world.scan, {});
  three.Predict(forward_left);
  ASSERT_EQ(three.particles().size(), 3u);
  for (const Particle& p : three.particles()) {
    EXPECT_NEAR(p.pose.x_mm, 100.0, 1e-9);
    EXPECT_NEAR(p.pose.y_mm, 500.0, 1e-9);
    EXPECT_NEAR(p.pose.theta_deg, 10.0, 1e-9);
  }
  EXPECT_NEAR(three.Estimate().pose.x_mm, 100.0, 1e-9);
}

TEST(LocalisationTest, PlaceCellByHand) {
  PlaceMap map;
  map.nodes = {{0.0, 0.0, 0.0}, {1000.0, 0.0, 90.0}};
  // (900, 50, 100): node 1 at |dxy| 111.8 + 10 * 10 = 211.8 (node 0: 901.4 + 1000);
  // heading 10 deg from node 1's: bin 2; paper cell 7: 640 * 7 + 5 * 1 + 2 = 4487.
  EXPECT_EQ(map.NearestNode({900.0, 50.0, 100.0}), 1);
  EXPECT_EQ(PlaceFeatureModel::PlaceCell(map, {900.0, 50.0, 100.0}, 7), 4487);
  EXPECT_EQ(PlaceFeatureModel::HeadingBin(0.0), 2);
  EXPECT_EQ(PlaceFeatureModel::HeadingBin(19.9), 2);
  EXPECT_EQ(PlaceFeatureModel::HeadingBin(20.0), 3);  // halves away from zero
  EXPECT_EQ(PlaceFeatureModel::HeadingBin(-20.0), 1);
  EXPECT_EQ(PlaceFeatureModel::HeadingBin(61.0), 4);
  EXPECT_EQ(PlaceFeatureModel::HeadingBin(-100.0), 0);
  EXPECT_EQ(PlaceFeatureModel::HeadingBin(350.0), 2);  // -10
  EXPECT_FALSE(PlaceFeatureModel::PlaceCell(PlaceMap(), {0.0, 0.0, 0.0}, 7));
  // Nodes: a pose 300 mm from node 0 with its heading adds none; 60 deg off adds one.
  EXPECT_FALSE(map.MaybeAddNode({300.0, 0.0, 10.0}));
  EXPECT_TRUE(map.MaybeAddNode({300.0, 0.0, 70.0}));
  EXPECT_EQ(map.nodes.size(), 3u);
}

TEST(LocalisationTest, MapTextRoundTripAndErrors) {
  PlaceMap map;
  map.field = LikelihoodField(SmallGrid(), LikelihoodField::Options());
  map.field.AddHit(1125.0, 125.0);
  map.field.AddHit(25.0, 975.0);
  map.nodes = {{10.5, -20.25, 90.0}};
  map.starts = {{0.0, 0.0, -90.0}};
  map.anchor = Pose2D{400.0, 1700.0, -90.0};
  const PlaceMap back = PlaceMap::FromText(map.ToText());
  EXPECT_EQ(back.ToText(), map.ToText());
  EXPECT_EQ(back.field.occupied_cells(), map.field.occupied_cells());
  EXPECT_DOUBLE_EQ(back.field.DistanceMm(1225.0, 125.0), 100.0);  // the field is rebuilt from the hits
  ASSERT_TRUE(back.anchor);
  EXPECT_DOUBLE_EQ(back.anchor->y_mm, 1700.0);
  // Bad text names its line.
  std::string text = map.ToText();
  const std::string bad = text.replace(text.find("nodes 1"), 7, "nodes 999");
  try {
    PlaceMap::FromText(bad);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("line 6: nodes count must be 0..128"), std::string::npos) << e.what();
  }
  EXPECT_THROW(PlaceMap::FromText("place_map 2\n"), std::invalid_argument);
  EXPECT_THROW(PlaceMap::FromText(""), std::invalid_argument);
}

// A 4 m x 2 m box with a 400 mm pillar off its centre (so it has no 180-degree
// twin), ray-cast by hand: the distance to the first wall along each beam.
const std::vector<testing_util::WallSegment>& BoxWorld() {
  static const std::vector<testing_util::WallSegment> walls = {
      {0, 0, 4000, 0}, {4000, 0, 4000, 2000}, {4000, 2000, 0, 2000}, {0, 2000, 0, 0},
      {2600, 1200, 3000, 1200}, {3000, 1200, 3000, 1600}, {3000, 1600, 2600, 1600}, {2600, 1600, 2600, 1200}};
  return walls;
}
Scan CastScan(const Pose2D& robot, double laser_x_mm) {
  return testing_util::RayCastScan(EmptyScan(), BoxWorld(), robot, laser_x_mm);
}

TEST(LocalisationTest, MapOfABoxWorldAndASecondRunWhoseOdometryStartsElsewhere) {
  PlaceMapper mapper(PlaceMap(), 100.0);
  // Run 1: along y = 500 from x = 500 to 3500, then a turn on the spot; its
  // odometry starts at zero, so the taught frame is its start pose.
  const Pose2D start1{500.0, 500.0, 0.0};
  double t = 0.0;
  std::vector<Pose2D> path;
  for (double x = 500.0; x <= 3500.0; x += 30.0) path.push_back({x, 500.0, 0.0});
  for (double a = 0.0; a <= 90.0; a += 5.0) path.push_back({3500.0, 500.0, a});
  for (const Pose2D& truth : path) {
    StepContext context;
    context.odometry = Between(start1, truth);
    context.run_time_s = t;
    t += 0.1;
    const std::optional<Pose2D> place = mapper.Observe(CastScan(truth, 100.0), context);
    ASSERT_TRUE(place);
    mapper.ObserveTruth(truth);
  }
  // Every wall point the laser saw is in the map: the field is ~0 on the
  // south wall, the east wall and the pillar's south face, 500 at the box's free centre-west.
  const PlaceMap& map = mapper.map();
  ASSERT_TRUE(map.anchor);
  const auto field_at = [&](double wx, double wy) {  // world -> taught frame
    const Pose2D p = Compose(Inverse(*map.anchor), Pose2D{wx, wy, 0.0});
    return map.field.DistanceMm(p.x_mm, p.y_mm);
  };
  EXPECT_LT(field_at(2000.0, 0.0), 60.0);
  EXPECT_LT(field_at(4000.0, 1000.0), 60.0);
  EXPECT_LT(field_at(2800.0, 1200.0), 60.0);
  EXPECT_GE(field_at(1500.0, 1000.0), 400.0);
  EXPECT_NEAR(map.anchor->x_mm, 500.0, 1e-6);  // the taught frame is run 1's start

  // Run 2 starts 200 mm north of run 1's start, turned 20 deg, with its own
  // odometry at zero: it is localised from the taught starts, then placed
  // in the taught frame within 50 mm and 3 deg.
  const Pose2D start2{500.0, 700.0, 20.0};
  int placed = 0;
  for (int k = 0; k < 60; ++k) {
    const Pose2D truth = Compose(start2, Pose2D{15.0 * k, 0.0, 0.0});
    StepContext context;
    context.odometry = Between(start2, truth);
    context.run_time_s = 0.1 * k;
    const std::optional<Pose2D> place = mapper.Observe(CastScan(truth, 100.0), context);
    if (!place) continue;
    ++placed;
    const Pose2D world = Compose(*map.anchor, *place);
    EXPECT_NEAR(world.x_mm, truth.x_mm, 50.0) << k;
    EXPECT_NEAR(world.y_mm, truth.y_mm, 50.0) << k;
    EXPECT_NEAR(NormalizeDeg(world.theta_deg - truth.theta_deg), 0.0, 3.0) << k;
  }
  EXPECT_GE(placed, 25);  // placed from the 20th step at the earliest (10 steps, then held 10)
}

// A taught run that the mapper cannot place at once (a second run whose
// odometry starts at zero elsewhere) keeps its first steps: once the run is
// placed they are learned late, keyed by the place carried back along the
// odometry. Checked against an independent key: each step's cell from its
// true pose in the taught frame (run 1's odometry starts at its start pose).
TEST(LocalisationTest, AStepLearnedBeforeItsRunWasPlacedGetsItsCellLate) {
  SessionLearner learner(Model::Named("place"), "test", SessionTotals::kRecordOrder);
  // Run 2 starts 200 mm north, 15 deg off run 1 (inside its nodes' heading bin -20..20).
  const Pose2D start1{500.0, 500.0, 0.0}, start2{500.0, 700.0, 15.0};
  std::vector<std::pair<Pose2D, Scan>> run2;  // truth, scan
  int64_t id = 0;
  double t = 0.0;
  const auto teach = [&](const Pose2D& truth, const Pose2D& odometry, double run_time_s) {
    ScanLogRecord record;
    record.scan_id = ++id;
    record.time_s = t;
    t += 0.1;
    record.run_time_s = run_time_s;
    record.trans_mm_s = 300.0;
    record.robot_global = odometry;
    record.scan = CastScan(truth, 100.0);
    StepContext context;
    context.odometry = odometry;
    context.run_time_s = run_time_s;
    learner.Add(record, context);
    return record.scan;
  };
  for (int k = 0; k <= 100; ++k) {
    const Pose2D truth{500.0 + 30.0 * k, 500.0, 0.0};
    teach(truth, Between(start1, truth), 0.1 * k);
  }
  const CellTable run1 = learner.table();
  t += 5.0;  // a gap: a new segment and a new run
  for (int k = 0; k < 60; ++k) {
    const Pose2D truth = Compose(start2, Pose2D{15.0 * k, 0.0, 0.0});
    run2.push_back({truth, teach(truth, Between(start2, truth), 0.1 * k)});
  }
  const Model model = learner.Snapshot();
  ASSERT_EQ(model.inputs.size(), 1u);
  // Every step of run 2 has a clean scan: none is left without a cell.
  EXPECT_EQ(model.inputs[0].skipped_no_cell, 0);
  EXPECT_EQ(model.inputs[0].skipped_not_localised, 0);
  int64_t samples = 0;
  for (int c = 0; c < model.table.CellCount(); ++c) samples += model.table.At(c).translation_mm_s.n();
  EXPECT_EQ(samples, 161);
  // What run 2 added, against its scans and true headings: per paper cell
  // as many samples as its scans have (each waiting step learned with its
  // own scan), all in the relative heading bin -20..20 (its 15 deg against
  // run 1's nodes at 0 deg, 0 against its own).
  const PaperFeatureModel paper;
  std::map<int, int64_t> expected, added;
  for (const auto& [truth, scan] : run2) ++expected[*paper.Cell(scan)];
  for (int c = 0; c < model.table.CellCount(); ++c) {
    const int64_t n = model.table.At(c).translation_mm_s.n() - run1.At(c).translation_mm_s.n();
    if (n == 0) continue;
    added[c / PlaceFeatureModel::kPlaceBins] += n;
    EXPECT_EQ(c % PlaceFeatureModel::kHeadings, 2) << "cell " << c;
  }
  EXPECT_EQ(added, expected);
}

TEST(LocalisationTest, NodeNearByHand) {
  PlaceMap map;
  map.nodes = {{0.0, 0.0, 0.0}};
  // Within 400 mm and 60 deg of (0, 0, 0): (300, 0, 50) yes; (300, 0, 70) turned too far; (450, 0, 0) too far;
  // (200, 200, -59) at 282.8 mm and 59 deg yes.
  EXPECT_TRUE(map.HasNodeNear({300.0, 0.0, 50.0}));
  EXPECT_FALSE(map.HasNodeNear({300.0, 0.0, 70.0}));
  EXPECT_FALSE(map.HasNodeNear({450.0, 0.0, 0.0}));
  EXPECT_TRUE(map.HasNodeNear({200.0, 200.0, -59.0}));
  EXPECT_FALSE(PlaceMap().HasNodeNear({0.0, 0.0, 0.0}));
  // Against the taught way: no node near with a close heading but one within 400 mm more than 120 deg off.
  // (300, 0, 150): 150 deg off node 0: yes; (300, 0, 100): 100 deg off, a new heading, not against it;
  // (300, 0, 50): near node 0's heading: no; (450, 0, 180): no node within 400 mm: no.
  EXPECT_TRUE(map.AgainstTaughtWay({300.0, 0.0, 150.0}));
  EXPECT_FALSE(map.AgainstTaughtWay({300.0, 0.0, 100.0}));
  EXPECT_FALSE(map.AgainstTaughtWay({300.0, 0.0, 50.0}));
  EXPECT_FALSE(map.AgainstTaughtWay({450.0, 0.0, 180.0}));
}

// Run 1 of the box world: along y = 500 from x = 500 to 3500 facing east,
// then a turn on the spot to face west (so the map has the west wall), its
// odometry zero at its start.
void TeachRunEast(PlaceMapper* mapper) {
  const Pose2D start{500.0, 500.0, 0.0};
  std::vector<Pose2D> path;
  for (double x = 500.0; x <= 3500.0; x += 30.0) path.push_back({x, 500.0, 0.0});
  for (double a = 5.0; a <= 180.0; a += 5.0) path.push_back({3500.0, 500.0, a});
  double t = 0.0;
  for (const Pose2D& truth : path) {
    StepContext context;
    context.odometry = Between(start, truth);
    context.run_time_s = t;
    t += 0.1;
    ASSERT_TRUE(mapper->Observe(CastScan(truth, 100.0), context));
    mapper->ObserveTruth(truth);
  }
}

// The steps of an operator's takeover 20 s into another run (a gap in the
// run clock), the odometry continuing run 1's (a real robot's, which drove
// alone in between): how many are placed, each within 50 mm of the truth.
int TakeoverPlaced(PlaceMapper* mapper, const Pose2D& from, double step_mm) {
  const Pose2D run1_start{500.0, 500.0, 0.0};
  int placed = 0;
  for (int k = 0; k < 60; ++k) {
    const Pose2D truth = Compose(from, Pose2D{step_mm * k, 0.0, 0.0});
    StepContext context;
    context.odometry = Between(run1_start, truth);
    context.run_time_s = 20.0 + 0.1 * k;
    const std::optional<Pose2D> place = mapper->Observe(CastScan(truth, 100.0), context);
    if (!place) continue;
    ++placed;
    const Pose2D world = Compose(*mapper->map().anchor, *place);
    EXPECT_NEAR(world.x_mm, truth.x_mm, 50.0) << k;
    EXPECT_NEAR(world.y_mm, truth.y_mm, 50.0) << k;
  }
  return placed;
}

TEST(LocalisationTest, ATakeoverAgainstTheTaughtWayAddsNothingToTheMap) {
  // Taught: east along y = 500 (nodes every 420 mm heading 0), then turned
  // to face west at (3500, 500) (the turn's nodes sit there). A takeover
  // is seeded where the odometry puts it (its first scan agrees there),
  // placed after 10 + 10 steps, and then either grows the map (it drives a
  // taught pose the taught way: east from (1500, 500)) or only keys its
  // steps: driving west from (3000, 500) it converges after 20 steps of
  // 15 mm, at x <= 2715, more than 400 mm from every node not heading east,
  // so the nodes near it head 180 deg away from it and it adds none (in a
  // point-symmetric world such a place may be the 180-degree twin of the
  // true one, which the scans cannot rule out).
  PlaceMapper east(PlaceMap(), 100.0);
  TeachRunEast(&east);
  for (const Pose2D& n : east.map().nodes) {
    if (std::fabs(n.theta_deg) > 1.0) {
      ASSERT_GT(Compose(*east.map().anchor, n).x_mm, 3400.0);
    }
  }
  EXPECT_GE(TakeoverPlaced(&east, {1500.0, 500.0, 0.0}, 15.0), 25);
  EXPECT_TRUE(east.growing());
  PlaceMapper west(PlaceMap(), 100.0);
  TeachRunEast(&west);
  const size_t nodes = west.map().nodes.size();
  EXPECT_GE(TakeoverPlaced(&west, {3000.0, 500.0, 180.0}, 15.0), 25);
  EXPECT_FALSE(west.growing());
  EXPECT_EQ(west.map().nodes.size(), nodes);
}

TEST(LocalisationTest, ConfigPlaceBinsThePlaceInTheTaughtFrameNotTheOdometry) {
  // Taught: along y = 1000 from x = 500 to 3500 facing east, the odometry
  // reading (x - 500, 0, 0), so the taught place is (x - 500, 0, 0):
  // xb = floor((x - 500 + 6500) / 1000), yb = floor(6500 / 1000) = 6, hb = 0.
  const ConfigPlaceFeatureModel empty;
  const std::unique_ptr<FeatureLearnerInterface> learner = empty.NewFeatureLearner();
  const PaperFeatureModel paper;
  const auto expected_bin = [](double x) { return 52 * static_cast<int>(std::floor((x + 6000.0) / 1000.0)) + 24; };
  const auto near_edge = [](double x) { return std::fabs(std::remainder(x - 1000.0, 1000.0)) < 60.0; };
  double t = 0.0;
  for (double x = 500.0; x <= 3500.0; x += 30.0) {
    const Pose2D truth{x, 1000.0, 0.0};
    StepContext context;
    context.odometry = Pose2D{x - 500.0, 0.0, 0.0};
    context.run_time_s = t;
    t += 0.1;
    const Scan scan = CastScan(truth, PlaceFeatureModel::kLaserXMm);
    const std::optional<int> cell = learner->Cell(scan, context);
    const std::optional<int> p = paper.Cell(scan);
    ASSERT_EQ(cell.has_value(), p.has_value()) << x;
    if (!cell || near_edge(x)) continue;
    EXPECT_EQ(*cell, 677 * *p + expected_bin(x)) << x;  // the first run makes the map: always placed
  }
  // Run: the same path, its odometry 1 m off to the left (as if switched on
  // elsewhere): binning the raw odometry would say yb = 7; the filter's place says 6.
  const std::shared_ptr<const FeatureModelInterface> learned = learner->Learned();
  ASSERT_FALSE(learned->LearnedText().empty());
  const CellTable table(learned->CellCount());
  const std::unique_ptr<CellTrackerInterface> tracker = learned->NewTracker(table, 5);
  int checked = 0, placed = 0;
  t = 0.0;
  for (double x = 500.0; x <= 3500.0; x += 30.0) {
    const Pose2D truth{x, 1000.0, 0.0};
    StepContext context;
    context.odometry = Pose2D{x - 500.0, 1000.0, 0.0};
    context.run_time_s = t;
    t += 0.1;
    const Scan scan = CastScan(truth, PlaceFeatureModel::kLaserXMm);
    const std::optional<int> cell = tracker->Update(scan, context);
    const std::optional<int> p = paper.Cell(scan);
    ASSERT_EQ(cell.has_value(), p.has_value()) << x;
    ASSERT_TRUE(tracker->Place());
    if (!cell || near_edge(x) || x < 1500.0) continue;  // after a metre the start prior has converged
    ++checked;
    const int pose = *cell % 677;
    // Either the right bin or, while the belief is wide, "not known": never a wrong bin.
    if (pose != 676) {
      EXPECT_EQ(pose, expected_bin(x)) << x;
      ++placed;
    }
  }
  EXPECT_GT(checked, 40);
  EXPECT_GE(placed, checked * 9 / 10);
}

TEST(LocalisationTest, TheLearnedMapRidesInTheModelFile) {
  auto features = std::make_shared<const PlaceFeatureModel>();
  Learner learner(features);
  PlaceMapper check(PlaceMap(), PlaceFeatureModel::kLaserXMm);
  const Pose2D start{500.0, 500.0, 0.0};
  for (int k = 0; k < 50; ++k) {
    const Pose2D truth{500.0 + 30.0 * k, 500.0, 0.0};
    StepContext context;
    context.odometry = Between(start, truth);
    context.run_time_s = 0.1 * k;
    learner.Add(CastScan(truth, PlaceFeatureModel::kLaserXMm), context, 300.0, 0.0);
    learner.ObserveTruth(truth);
  }
  EXPECT_GT(learner.added(), 40);
  Model model(learner.features());
  model.table = learner.table();
  ASSERT_FALSE(model.features().LearnedText().empty());
  const std::string path = ::testing::TempDir() + "/place_model.yaml";
  SaveModel(path, model);
  const Model back = LoadModel(path);
  EXPECT_EQ(back.feature_model_name(), "place");
  EXPECT_EQ(back.features().LearnedText(), model.features().LearnedText());
  for (int c = 0; c < model.table.CellCount(); ++c) {
    ASSERT_EQ(back.table.At(c).translation_mm_s.n(), model.table.At(c).translation_mm_s.n());
  }
  // The one learning path (SessionLearner, used by learn and teach) builds the same map from the same steps.
  SessionLearner session(Model(features), "box");
  for (int k = 0; k < 50; ++k) {
    const Pose2D truth{500.0 + 30.0 * k, 500.0, 0.0};
    ScanLogRecord record;
    record.scan_id = k + 1;
    record.time_s = 0.1 * k;
    record.trans_mm_s = 300.0;
    record.scan = CastScan(truth, PlaceFeatureModel::kLaserXMm);
    StepContext context;
    context.odometry = Between(start, truth);
    context.run_time_s = 0.1 * k;
    session.Add(record, context);
  }
  const Model learned = std::move(session).Finish();
  EXPECT_NE(learned.features().LearnedText().find("nodes "), std::string::npos);
  EXPECT_EQ(PlaceMap::FromText(learned.features().LearnedText()).field.occupied_cells(),
            PlaceMap::FromText(model.features().LearnedText()).field.occupied_cells());
  // An unlearned place model (and any other model) has no learned section.
  EXPECT_TRUE(PlaceFeatureModel().LearnedText().empty());
}

TEST(LocalisationTest, TrailCarriesThePlaceByTheOdometryWhileTheMapperRelocalises) {
  // One run along y = 500 (the odometry exact, zero at its start). After
  // x = 2000 the robot drives alone for 5 s (not taught: a gap in the run
  // clock, which continues) and the operator takes over at x = 2600: the
  // mapper localises the takeover anew and places none of its first steps;
  // trail's learner keys them with the last place carried by the odometry
  // increment, here exactly the true place's cell.
  const TrailFeatureModel empty;
  const std::unique_ptr<FeatureLearnerInterface> learner = empty.NewFeatureLearner();
  PlaceMapper mapper(PlaceMap(), PlaceFeatureModel::kLaserXMm);  // the same steps, the mapper alone
  const Pose2D start{500.0, 500.0, 0.0};
  const auto step = [&](double x, double t, bool* mapped) {
    const Pose2D truth{x, 500.0, 0.0};
    StepContext context;
    context.odometry = Between(start, truth);
    context.run_time_s = t;
    const Scan scan = CastScan(truth, PlaceFeatureModel::kLaserXMm);
    *mapped = mapper.Observe(scan, context).has_value();
    const std::optional<int> cell = learner->Cell(scan, context);
    learner->ObserveTruth(truth);
    return std::make_pair(cell, scan);
  };
  bool mapped = false;
  double t = 0.0;
  for (double x = 500.0; x <= 2000.0; x += 30.0, t += 0.1) ASSERT_TRUE(step(x, t, &mapped).first) << x;
  t += 5.0;
  int unmapped = 0, carried = 0;
  for (double x = 2600.0; x <= 2900.0; x += 30.0, t += 0.1) {
    const auto [cell, scan] = step(x, t, &mapped);
    if (mapped) continue;
    ++unmapped;
    if (!cell) continue;
    ++carried;
    const std::shared_ptr<const FeatureModelInterface> learned = learner->Learned();
    const PlaceMap& map = dynamic_cast<const TrailFeatureModel&>(*learned).map();
    EXPECT_EQ(*cell, TrailFeatureModel::PlaceCell(map, Between(start, Pose2D{x, 500.0, 0.0}), scan)) << x;
  }
  EXPECT_GE(unmapped, 3);
  EXPECT_EQ(carried, unmapped);
}

TEST(LocalisationTest, TrailKeysARunsFirstStepsByATightEstimateThatExplainsTheScan) {
  // Run 1 along y = 500 makes the map (its steps are always placed); run 2
  // starts 200 mm north, turned 20 deg, its odometry at zero and its clock
  // restarted. The mapper places none of run 2's first 19 steps
  // (it localises the new run from its priors); trail's learner keys the
  // steps with the mapper filter's estimate when it is tight and
  // explains the scan (likelihood > 0.8). For most of them the tight
  // estimate is 1.4 m off along the box (its far wall is beyond the laser's
  // 4 m at first) and the scan test rejects it: the steps it keys (3 here)
  // lie within 500 mm of the true place's node, the bearing bin within one
  // of the true place's at that node, the near class the scan's.
  const TrailFeatureModel empty;
  const std::unique_ptr<FeatureLearnerInterface> learner = empty.NewFeatureLearner();
  PlaceMapper mapper(PlaceMap(), PlaceFeatureModel::kLaserXMm);  // the same steps, the mapper alone
  const Pose2D start1{500.0, 500.0, 0.0};
  double t = 0.0;
  for (double x = 500.0; x <= 3500.0; x += 30.0) {
    const Pose2D truth{x, 500.0, 0.0};
    StepContext context;
    context.odometry = Between(start1, truth);
    context.run_time_s = t;
    t += 0.1;
    const Scan scan = CastScan(truth, PlaceFeatureModel::kLaserXMm);
    ASSERT_TRUE(learner->Cell(scan, context)) << x;
    learner->ObserveTruth(truth);
    mapper.Observe(scan, context);
  }
  const Pose2D start2{500.0, 700.0, 20.0};
  int early_mapper = 0, early_trail = 0;
  for (int k = 0; k < 19; ++k) {
    const Pose2D truth = Compose(start2, Pose2D{15.0 * k, 0.0, 0.0});
    StepContext context;
    context.odometry = Between(start2, truth);
    context.run_time_s = 0.1 * k;
    const Scan scan = CastScan(truth, PlaceFeatureModel::kLaserXMm);
    early_mapper += mapper.Observe(scan, context).has_value();
    const std::optional<int> cell = learner->Cell(scan, context);
    if (!cell) continue;
    ++early_trail;
    // The true place in the taught frame: run 1's start is its origin.
    const Pose2D place = Between(start1, truth);
    const std::shared_ptr<const FeatureModelInterface> learned = learner->Learned();
    const PlaceMap& map = dynamic_cast<const TrailFeatureModel&>(*learned).map();
    const TrailFeatureModel::TrailBins got = TrailFeatureModel::BinsOfCell(*cell);
    ASSERT_LT(got.node, static_cast<int>(map.nodes.size()));
    const Pose2D& node = map.nodes[static_cast<size_t>(got.node)];
    EXPECT_LE(std::hypot(node.x_mm - place.x_mm, node.y_mm - place.y_mm), 500.0) << k;
    const std::optional<TrailFeatureModel::TrailBins> at_node = TrailFeatureModel::BinsOf(
        map, place, *TrailFeatureModel::NearClass(scan));
    ASSERT_TRUE(at_node);
    // The true place's bearing to the trail ahead of the cell's node.
    const double a = DegToRad(node.theta_deg);
    const Pose2D ahead = Between(place, Pose2D{node.x_mm + TrailFeatureModel::kAheadMm * std::cos(a),
                                               node.y_mm + TrailFeatureModel::kAheadMm * std::sin(a), 0.0});
    const int bearing = TrailFeatureModel::BearingBin(std::atan2(ahead.y_mm, ahead.x_mm) * 180.0 / M_PI);
    EXPECT_LE(std::abs(got.bearing - bearing), 1) << k;
    EXPECT_EQ(got.near, at_node->near) << k;
  }
  EXPECT_EQ(early_mapper, 0);
  EXPECT_GE(early_trail, 2);
}

}  // namespace
}  // namespace localisation
}  // namespace bayes_imitation
