// Closed-loop tests of the place model's localisation in the simulator, with
// the odometry corrupted here as a real robot's is (zero at the run's start,
// 2 % scale error, 1 deg/m heading drift): the map built from demonstrations
// and the run-time filter must follow the truth.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bayes_imitation/core/features/step_context.h"
#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/core/localisation/place_localiser.h"
#include "bayes_imitation/core/localisation/place_mapper.h"
#include "bayes_imitation/core/localisation/pose_math.h"
#include "bayes_imitation/core/features/place_feature_model.h"
#include "bayes_imitation/experiments/clearance.h"
#include "bayes_imitation/experiments/route.h"
#include "bayes_imitation/experiments/scripted_operator.h"
#include "bayes_imitation/experiments/trial_monitor.h"
#include "bayes_imitation/sim/simulator.h"
#include "bayes_imitation/sim/world.h"

namespace bayes_imitation {
namespace experiments {
namespace {

using localisation::Between;
using localisation::Compose;
using localisation::NormalizeDeg;

const std::string kSource = BAYES_IMITATION_SOURCE_DIR;

// Odometry as RosAria's: zero at the run's start, the true increments with
// a scale error and a heading drift per metre.
class CorruptedOdometry {
 public:
  CorruptedOdometry(const Pose2D& start, double scale, double drift_deg_per_m)
      : last_true_(start), scale_(scale), drift_(drift_deg_per_m) {}
  Pose2D Update(const Pose2D& true_pose) {
    const Pose2D inc = Between(last_true_, true_pose);
    last_true_ = true_pose;
    const double l = std::hypot(inc.x_mm, inc.y_mm);
    odometry_ = Compose(odometry_, Pose2D{inc.x_mm * scale_, inc.y_mm * scale_, inc.theta_deg + drift_ * l / 1000.0});
    return odometry_;
  }
  // Tells nothing of a kidnap: the next increment starts from here.
  void Teleported(const Pose2D& true_pose) { last_true_ = true_pose; }

 private:
  Pose2D last_true_;
  Pose2D odometry_;
  double scale_, drift_;
};

struct Errors {
  int steps = 0, placed = 0, within = 0;
  void Add(const Pose2D& truth, const std::optional<Pose2D>& world) {
    ++steps;
    if (!world) return;
    ++placed;
    const double e = std::hypot(world->x_mm - truth.x_mm, world->y_mm - truth.y_mm);
    const double h = std::fabs(NormalizeDeg(world->theta_deg - truth.theta_deg));
    if (e <= 150.0 && h <= 10.0) ++within;
  }
  double share() const { return placed ? static_cast<double>(within) / placed : 0.0; }
};

// One operator drive along the world's route from `start`; `step` gets
// (scan, context with the corrupted odometry, true pose) for every scan.
template <typename StepFn>
void Drive(const sim::WorldSpec& world, const Pose2D& start, uint64_t seed, StepFn step,
           double kidnap_at_s = -1.0, Pose2D kidnap_to = Pose2D()) {
  sim::SimOptions options;
  options.seed = seed;
  sim::Simulator sim(world, options);
  ASSERT_TRUE(sim.PlaceRobot(start));
  const Route route = RouteForWorld(world);
  const ClearanceMap clearance(world);
  OperatorOptions op_options;
  op_options.seed = seed + 7;
  ScriptedOperator op(route, world.goal, &clearance, op_options);
  auto tracker = std::make_unique<RouteTracker>(route, start);
  op.TakeOver(0.0, start, {0.0, 0.0}, tracker->s_mm());
  CorruptedOdometry odometry(start, 1.02, 1.0);
  int64_t handled = 0;
  double run_start = -1.0;
  bool kidnapped = false;
  while (sim.time_s() < 120.0 && !op.Done()) {
    sim.Step();
    if (sim.scan_count() == handled) continue;
    handled = sim.scan_count();
    if (!kidnapped && kidnap_at_s >= 0 && sim.time_s() >= kidnap_at_s) {
      kidnapped = true;
      if (sim.PlaceRobot(kidnap_to)) {
        odometry.Teleported(kidnap_to);
        tracker = std::make_unique<RouteTracker>(route, kidnap_to);
        op.TakeOver(sim.time_s(), kidnap_to, {0.0, 0.0});
      }
      continue;
    }
    const Pose2D truth = sim.TruePose();
    tracker->Update(truth);
    if (run_start < 0) run_start = sim.time_s();
    StepContext context;
    context.odometry = odometry.Update(truth);
    context.run_time_s = sim.time_s() - run_start;
    step(*sim.LatestScan(), context, truth, sim.time_s());
    const sim::Twist2D command = op.Command(sim.time_s(), truth);
    sim.SetVel(command.trans_mm_s);
    sim.SetRotVel(command.rot_deg_s);
  }
}

Pose2D VariedStart(const sim::WorldSpec& world, uint64_t seed) {
  sim::Simulator sim(world, sim::SimOptions());
  std::mt19937_64 rng(seed);
  return *sim.SampleStartPose(world.start_regions.front(), &rng);
}

// Builds a map from `runs` demonstrations (the first from q0, the others from
// varied starts); returns the map and the mapping errors.
localisation::PlaceMap BuildMap(const sim::WorldSpec& world, int runs, Errors* errors,
                                std::vector<localisation::PlaceMapper::KeyframeView>* keyframes = nullptr,
                                bool register_runs = true, double kidnap_last_run_at_s = -1.0) {
  localisation::PlaceMapper mapper(localisation::PlaceMap(), PlaceFeatureModel::kLaserXMm, 1, register_runs);
  for (int run = 0; run < runs; ++run) {
    const Pose2D start = run == 0 ? world.start_poses.front().second : VariedStart(world, 100 + run);
    const double kidnap_at = run == runs - 1 ? kidnap_last_run_at_s : -1.0;
    const Pose2D kidnap_to{2550.0, 300.0, 0.0};  // on the route under the first obstacle, heading along it
    Drive(world, start, 10 + run, [&](const Scan& scan, const StepContext& context, const Pose2D& truth, double) {
      const std::optional<Pose2D> place = mapper.Observe(scan, context);
      mapper.ObserveTruth(truth);
      std::optional<Pose2D> world_pose;
      if (place && mapper.map().anchor) world_pose = Compose(*mapper.map().anchor, *place);
      errors->Add(truth, world_pose);
      if (std::getenv("PLACE_DEBUG") && (errors->steps % 10 == 0 || !world_pose)) {
        std::printf("run %d t %.1f truth %.0f %.0f %.1f est %s %.0f %.0f %.1f lik %.2f\n", run, context.run_time_s,
                    truth.x_mm, truth.y_mm, truth.theta_deg, world_pose ? "" : "none", world_pose ? world_pose->x_mm : 0,
                    world_pose ? world_pose->y_mm : 0, world_pose ? world_pose->theta_deg : 0, mapper.filter().last_likelihood());
      }
    }, kidnap_at, kidnap_to);
  }
  if (keyframes) *keyframes = mapper.Keyframes();
  if (register_runs) {
    int odometry = 0, loops = 0;
    for (const auto& c : mapper.graph().constraints()) {
      if (!c.robust) ++odometry;
      else if (c.to != c.from + 1) ++loops;
    }
    std::printf("graph: %zu keyframes, %d odometry constraints, %d matches within runs, %d between\n",
                mapper.graph().poses().size(), odometry,
                static_cast<int>(mapper.graph().constraints().size()) - odometry - loops, loops);
  }
  return mapper.OptimisedMap();
}

// The keyframes' errors against the truth (world = anchor o pose): median
// mm, the share within 150 mm and 10 degrees, the share wrong (beyond 300 mm
// or 30 degrees: a twin, a corridor's repeat), of the filter's placements
// or of the optimised graph.
struct KeyframeErrors {
  double median_mm = 0.0, within = 0.0, wrong = 0.0;
  int count = 0;
};
KeyframeErrors ErrorsOf(const std::vector<localisation::PlaceMapper::KeyframeView>& keyframes, const Pose2D& anchor,
                        bool optimised) {
  std::vector<double> mm;
  KeyframeErrors e;
  for (const auto& k : keyframes) {
    if (!k.truth) continue;
    const Pose2D w = Compose(anchor, optimised ? k.optimised : k.placed);
    const double d = std::hypot(w.x_mm - k.truth->x_mm, w.y_mm - k.truth->y_mm);
    const double h = std::fabs(NormalizeDeg(w.theta_deg - k.truth->theta_deg));
    mm.push_back(d);
    if (d <= 150.0 && h <= 10.0) e.within += 1.0;
    if (d > 300.0 || h > 30.0) e.wrong += 1.0;
  }
  e.count = static_cast<int>(mm.size());
  if (mm.empty()) return e;
  std::sort(mm.begin(), mm.end());
  e.median_mm = mm[mm.size() / 2];
  e.within /= e.count;
  e.wrong /= e.count;
  return e;
}

// The learned map against the world: each occupied cell's centre, put in
// the world by the map's anchor, and its distance to the nearest wall or
// obstacle edge of the world file (an independent check: the world's
// geometry, not the mapper's poses).
struct CellTruth {
  int cells = 0;
  double within_50 = 0.0, within_100 = 0.0, ghost = 0.0;  // ghost: beyond 200 mm
  double median_mm = 0.0;
};
double SegmentDistance(double px, double py, const sim::PointMm& a, const sim::PointMm& b) {
  const double dx = b.x_mm - a.x_mm, dy = b.y_mm - a.y_mm;
  const double l2 = dx * dx + dy * dy;
  const double t = l2 > 0 ? std::clamp(((px - a.x_mm) * dx + (py - a.y_mm) * dy) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(px - a.x_mm - t * dx, py - a.y_mm - t * dy);
}
CellTruth MapCellTruth(const sim::WorldSpec& world, const localisation::PlaceMap& map) {
  std::vector<sim::Obstacle> all = world.obstacles;
  for (const sim::Obstacle& o : sim::ArenaWalls(world)) all.push_back(o);
  const localisation::GridGeometry& g = map.field.geometry();
  std::vector<double> d;
  for (const int32_t cell : map.field.occupied_cells()) {
    const Pose2D local{g.origin_x_mm + (cell % g.width + 0.5) * g.resolution_mm,
                       g.origin_y_mm + (cell / g.width + 0.5) * g.resolution_mm, 0.0};
    const Pose2D w = Compose(*map.anchor, local);
    double best = 1e9;
    for (const sim::Obstacle& o : all) {
      for (size_t i = 0; i < o.vertices.size(); ++i) {
        best = std::min(best, SegmentDistance(w.x_mm, w.y_mm, o.vertices[i], o.vertices[(i + 1) % o.vertices.size()]));
      }
    }
    d.push_back(best);
  }
  CellTruth t;
  t.cells = static_cast<int>(d.size());
  if (d.empty()) return t;
  for (const double x : d) {
    t.within_50 += x <= 50.0;
    t.within_100 += x <= 100.0;
    t.ghost += x > 200.0;
  }
  t.within_50 /= t.cells;
  t.within_100 /= t.cells;
  t.ghost /= t.cells;
  std::sort(d.begin(), d.end());
  t.median_mm = d[d.size() / 2];
  return t;
}

// Diagnostic: MAP_TRUTH="WORLD_YAML MODEL_YAML..." prints each model's map
// against the world (campaign models before and after a change).
TEST(PlaceLocalisationTest, LearnedMapsAgainstTheWorldOnRequest) {
  const char* spec = std::getenv("MAP_TRUTH");
  if (!spec) GTEST_SKIP() << "set MAP_TRUTH=\"WORLD_YAML MODEL_YAML...\"";
  std::istringstream in(spec);
  std::string world_path, model_path;
  in >> world_path;
  const sim::WorldSpec world = sim::LoadWorld(world_path);
  while (in >> model_path) {
    const Model model = LoadModel(model_path);
    const localisation::PlaceMap map = localisation::PlaceMap::FromText(model.features().LearnedText());
    ASSERT_TRUE(map.anchor) << model_path;
    const CellTruth t = MapCellTruth(world, map);
    std::printf("%s: %d cells, median %.0f mm from a wall, %.1f %% within 50 mm, %.1f %% within 100 mm, %.1f %% beyond 200 mm\n",
                model_path.c_str(), t.cells, t.median_mm, 100.0 * t.within_50, 100.0 * t.within_100, 100.0 * t.ghost);
  }
}

// A taught run carried 1-2 m in its middle, the odometry not told (as a
// takeover placed wrong, or a lift): its odometry goes on across the gap but
// no longer agrees with where the run is, so the graph must not tie its
// stretch after the re-localisation to the one before by it. The optimised
// keyframes stay as near the truth as the filter placed them.
TEST(PlaceLocalisationTest, ARunCarriedInItsMiddleDragsNoKeyframe) {
  const sim::WorldSpec world = sim::LoadWorld(kSource + "/worlds/scenario1.yaml");
  Errors steps;
  std::vector<localisation::PlaceMapper::KeyframeView> keyframes;
  const localisation::PlaceMap map = BuildMap(world, 3, &steps, &keyframes, true, 12.0);
  ASSERT_TRUE(map.anchor);
  const KeyframeErrors placed = ErrorsOf(keyframes, *map.anchor, false);
  const KeyframeErrors optimised = ErrorsOf(keyframes, *map.anchor, true);
  std::printf("carried run: %d keyframes; placed %.1f %% within 150 mm / 10 deg, %.1f %% wrong; optimised %.1f %%, %.1f %%\n",
              placed.count, 100.0 * placed.within, 100.0 * placed.wrong, 100.0 * optimised.within, 100.0 * optimised.wrong);
  EXPECT_GE(optimised.within, 0.95);
  EXPECT_LE(optimised.wrong, placed.wrong);
}

// The registration's effect on the map itself, in both point-symmetric
// scenarios: the optimised keyframes lie nearer the truth than the filter
// placed them, and no nearer without registration (the same drives).
TEST(PlaceLocalisationTest, RegisteringTheRunsBringsTheMapNearerTheTruth) {
  const int runs = std::getenv("PLACE_MAP_RUNS") ? std::atoi(std::getenv("PLACE_MAP_RUNS")) : 4;
  for (const char* name : {"scenario1", "scenario2"}) {
    const sim::WorldSpec world = sim::LoadWorld(kSource + "/worlds/" + name + ".yaml");
    KeyframeErrors e[3];
    localisation::PlaceMap maps[2];
    for (const bool on : {false, true}) {
      Errors steps;
      std::vector<localisation::PlaceMapper::KeyframeView> keyframes;
      const localisation::PlaceMap map = BuildMap(world, runs, &steps, &keyframes, on);
      ASSERT_TRUE(map.anchor);
      maps[on ? 1 : 0] = map;
      if (!on) e[0] = ErrorsOf(keyframes, *map.anchor, false);
      if (on) e[1] = ErrorsOf(keyframes, *map.anchor, false), e[2] = ErrorsOf(keyframes, *map.anchor, true);
    }
    const char* what[3] = {"unregistered", "registered, as placed", "registered, optimised"};
    for (int i = 0; i < 3; ++i) {
      std::printf("%s %d runs, %s: %d keyframes, median %.0f mm, %.1f %% within 150 mm / 10 deg, %.1f %% wrong\n",
                  name, runs, what[i], e[i].count, e[i].median_mm, 100.0 * e[i].within, 100.0 * e[i].wrong);
    }
    EXPECT_LT(e[2].median_mm, e[0].median_mm) << name;
    EXPECT_GE(e[2].within, e[0].within) << name;
    // And the map's cells against the world's walls: no ghost walls.
    EXPECT_EQ(MapCellTruth(world, maps[1]).ghost, 0.0) << name;
    for (int i = 0; i < 2; ++i) {
      const CellTruth t = MapCellTruth(world, maps[i]);
      std::printf("%s %s map: %d cells, median %.0f mm from a wall, %.1f %% within 50 mm, %.1f %% beyond 200 mm\n", name,
                  i ? "registered" : "unregistered", t.cells, t.median_mm, 100.0 * t.within_50, 100.0 * t.ghost);
    }
  }
}

TEST(PlaceLocalisationTest, MapFromDemonstrationsWithCorruptedOdometryFollowsTheTruth) {
  const sim::WorldSpec world = sim::LoadWorld(kSource + "/worlds/scenario1.yaml");
  Errors errors;
  const localisation::PlaceMap map = BuildMap(world, 3, &errors);
  std::printf("mapping: %d steps, %d placed, %.1f %% of them within 150 mm and 10 deg; %zu nodes, %zu cells\n",
              errors.steps, errors.placed, 100.0 * errors.share(), map.nodes.size(), map.field.occupied_cells().size());
  EXPECT_GE(errors.placed, 0.9 * errors.steps);
  EXPECT_GE(errors.share(), 0.95);
}

TEST(PlaceLocalisationTest, RunTimeFilterFollowsTheTruthAndRecoversFromAKidnap) {
  const sim::WorldSpec world = sim::LoadWorld(kSource + "/worlds/scenario1.yaml");
  Errors mapping;
  auto map = std::make_shared<const localisation::PlaceMap>(BuildMap(world, 3, &mapping));
  localisation::FilterOptions options;
  options.laser_x_mm = PlaceFeatureModel::kLaserXMm;
  double kidnap_share = 0.0;
  for (int trial = 0; trial < 3; ++trial) {
    localisation::PlaceLocaliser localiser(map, options, trial);
    Errors after_start, after_kidnap;
    const double kidnap_at = 12.0;
    const Pose2D kidnap_to{2550.0, 300.0, 0.0};  // on the route under the first obstacle, heading along it
    Drive(
        world, VariedStart(world, 500 + trial), 50 + trial,
        [&](const Scan& scan, const StepContext& context, const Pose2D& truth, double t) {
          const auto e = localiser.Update(scan, context.odometry);
          std::optional<Pose2D> w;
          if (e) w = Compose(*map->anchor, e->pose);
          if (t >= 3.0 && t < kidnap_at) after_start.Add(truth, w);
          if (t >= kidnap_at + 3.0) after_kidnap.Add(truth, w);
          if (std::getenv("PLACE_DEBUG") && e && static_cast<int>(t * 10) % 5 == 0) {
            std::printf("trial %d t %.1f truth %.0f %.0f %.1f est %.0f %.0f %.1f sd %.0f %.1f lik %.2f slow %.2f fast %.2f\n",
                        trial, t, truth.x_mm, truth.y_mm, truth.theta_deg, w->x_mm, w->y_mm, w->theta_deg,
                        e->spread_mm, e->spread_deg, localiser.filter().last_likelihood(), localiser.filter().w_slow(),
                        localiser.filter().w_fast());
          }
        },
        kidnap_at, kidnap_to);
    std::printf("trial %d: %.1f %% within 150 mm / 10 deg from 3 s; %.1f %% from 3 s after the kidnap\n", trial,
                100.0 * after_start.share(), 100.0 * after_kidnap.share());
    EXPECT_GE(after_start.share(), 0.95);
    // Recovery takes 1-7 s (issue 17's target: 3 s), so some trials lose
    // a few seconds more than the 3 s left out here.
    EXPECT_GE(after_kidnap.share(), 0.75);
    kidnap_share += after_kidnap.share() / 3.0;
  }
  EXPECT_GE(kidnap_share, 0.90);
}

}  // namespace
}  // namespace experiments
}  // namespace bayes_imitation
