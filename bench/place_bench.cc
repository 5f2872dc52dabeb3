// place_bench: learning's cost per taught step with and without the map's
// registration, a scan match and the pose graph's optimisation; and one
// decision per scan of the models issue 17 added - place,
// config_place and trail (particle filter + policy), config_side (side_weighted's
// cell x config's pose bin + policy, with place's filter beside the odometry
// for its re-anchoring after a kidnap, and without it) - target <= 50 us on one core, beside
// the config model's decision (its baseline: a look-up of the odometry's
// pose bin) on the same scans and odometry in the same run. The map is built here from
// scans ray-cast in a 4 m x 2 m box with a pillar, driven along a loop.
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>

#include "bayes_imitation/core/features/config_feature_model.h"
#include "bayes_imitation/core/features/config_place_feature_model.h"
#include "bayes_imitation/core/features/config_side_feature_model.h"
#include "bayes_imitation/core/features/place_feature_model.h"
#include "bayes_imitation/core/features/trail_feature_model.h"
#include "bayes_imitation/core/inference/policy.h"
#include "bayes_imitation/core/learning/learner.h"
#include "bayes_imitation/core/localisation/place_mapper.h"
#include "bayes_imitation/core/localisation/pose_graph.h"
#include "bayes_imitation/core/localisation/pose_math.h"
#include "bayes_imitation/core/localisation/scan_matcher.h"

namespace bayes_imitation {
namespace {

using localisation::Between;
using localisation::Compose;
using localisation::DegToRad;

struct Segment {
  double x0, y0, x1, y1;
};
const Segment kWalls[] = {{0, 0, 4000, 0},          {4000, 0, 4000, 2000},     {4000, 2000, 0, 2000},
                          {0, 2000, 0, 0},          {2600, 1200, 3000, 1200},  {3000, 1200, 3000, 1600},
                          {3000, 1600, 2600, 1600}, {2600, 1600, 2600, 1200}};

Scan CastScan(const Pose2D& robot) {
  Scan scan;
  const double c = std::cos(DegToRad(robot.theta_deg)), s = std::sin(DegToRad(robot.theta_deg));
  const double ox = robot.x_mm + c * PlaceFeatureModel::kLaserXMm, oy = robot.y_mm + s * PlaceFeatureModel::kLaserXMm;
  for (int b = 0; b < kScanBeams; ++b) {
    const double a = DegToRad(robot.theta_deg + BeamAngleDeg(b));
    const double dx = std::cos(a), dy = std::sin(a);
    double best = kMaxRangeMm;
    for (const Segment& w : kWalls) {
      const double ex = w.x1 - w.x0, ey = w.y1 - w.y0, den = dx * ey - dy * ex;
      if (std::fabs(den) < 1e-12) continue;
      const double t = ((w.x0 - ox) * ey - (w.y0 - oy) * ex) / den;
      const double u = ((w.x0 - ox) * dy - (w.y0 - oy) * dx) / den;
      if (t > 0 && u >= 0 && u <= 1) best = std::min(best, t);
    }
    scan.ranges_mm[static_cast<size_t>(b)] = std::round(best);
  }
  return scan;
}

// A loop round the box at 300 mm/s, 10 scans/s: (scan, odometry) per step,
// the odometry zero at the start.
struct Step {
  Scan scan;
  StepContext context;
};
std::vector<Step> Loop() {
  std::vector<Pose2D> path;
  for (double x = 500; x < 3500; x += 30) path.push_back({x, 500, 0});
  for (double a = 0; a < 90; a += 6) path.push_back({3500, 500, a});
  for (double y = 500; y < 1500; y += 30) path.push_back({3500, y, 90});
  for (double a = 90; a < 180; a += 6) path.push_back({3500, 1500, a});
  for (double x = 3500; x > 500; x -= 30) path.push_back({x, 1500, 180});
  std::vector<Step> steps;
  for (size_t k = 0; k < path.size(); ++k) {
    Step s;
    s.scan = CastScan(path[k]);
    s.context.odometry = Between(path.front(), path[k]);
    s.context.run_time_s = 0.1 * static_cast<double>(k);
    s.context.previous = Velocities{300.0, 0.0};
    steps.push_back(s);
  }
  return steps;
}

// `run_scans`: a new run (a new policy, its filter spread over the taught
// starts again) every that many scans; 0: at the end of the loop.
void Decide(benchmark::State& state, const std::shared_ptr<const FeatureModelInterface>& features,
            const CellTable& table, const std::vector<Step>& steps, size_t run_scans = 0) {
  PolicyOptions options;
  options.seed = 1;
  auto policy = std::make_unique<Policy>(features, table, options);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(policy->Decide(steps[i].scan, steps[i].context));
    if (++i == steps.size() || i == run_scans) {  // a new run: a new policy, as the runtime makes one per run
      state.PauseTiming();
      policy = std::make_unique<Policy>(features, table, options);
      i = 0;
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_PlaceDecision(benchmark::State& state) {
  static const std::vector<Step> steps = Loop();
  Learner learner(std::make_shared<const PlaceFeatureModel>());
  for (const Step& s : steps) learner.Add(s.scan, s.context, 300.0, 0.0);
  Decide(state, learner.features(), learner.table(), steps);
}
BENCHMARK(BM_PlaceDecision)->Unit(benchmark::kMicrosecond);

void BM_ConfigPlaceDecision(benchmark::State& state) {
  static const std::vector<Step> steps = Loop();
  Learner learner(std::make_shared<const ConfigPlaceFeatureModel>());
  for (const Step& s : steps) learner.Add(s.scan, s.context, 300.0, 0.0);
  Decide(state, learner.features(), learner.table(), steps);
}
BENCHMARK(BM_ConfigPlaceDecision)->Unit(benchmark::kMicrosecond);

// The first second of every run only (a new run every 10 scans): the filter's
// cloud is still spread over the taught starts, so KLD sampling keeps all
// 200 particles - the decision's cost while the robot is not localised yet
// (also after a kidnap or a lift).
void BM_ConfigPlaceDecisionRunStart(benchmark::State& state) {
  static const std::vector<Step> steps = Loop();
  Learner learner(std::make_shared<const ConfigPlaceFeatureModel>());
  for (const Step& s : steps) learner.Add(s.scan, s.context, 300.0, 0.0);
  Decide(state, learner.features(), learner.table(), steps, 10);
}
BENCHMARK(BM_ConfigPlaceDecisionRunStart)->Unit(benchmark::kMicrosecond);

void BM_ConfigSideDecision(benchmark::State& state) {
  static const std::vector<Step> steps = Loop();
  Learner learner(std::make_shared<const ConfigSideFeatureModel>());
  for (const Step& s : steps) learner.Add(s.scan, s.context, 300.0, 0.0);
  Decide(state, learner.features(), learner.table(), steps);
}
BENCHMARK(BM_ConfigSideDecision)->Unit(benchmark::kMicrosecond);

// config_side's decision before it tracked the place (an older model file
// without a map: the wall-aligned odometry alone), its baseline in the same run.
void BM_ConfigSideDecisionOdometryOnly(benchmark::State& state) {
  static const std::vector<Step> steps = Loop();
  Learner learner(std::make_shared<const ConfigSideFeatureModel>());
  for (const Step& s : steps) learner.Add(s.scan, s.context, 300.0, 0.0);
  Decide(state, std::make_shared<const ConfigSideFeatureModel>(), learner.table(), steps);
}
BENCHMARK(BM_ConfigSideDecisionOdometryOnly)->Unit(benchmark::kMicrosecond);

// config_side in the first second of every run (as config_place's run
// start above): the filter spread over the taught starts, all 200 particles.
void BM_ConfigSideDecisionRunStart(benchmark::State& state) {
  static const std::vector<Step> steps = Loop();
  Learner learner(std::make_shared<const ConfigSideFeatureModel>());
  for (const Step& s : steps) learner.Add(s.scan, s.context, 300.0, 0.0);
  Decide(state, learner.features(), learner.table(), steps, 10);
}
BENCHMARK(BM_ConfigSideDecisionRunStart)->Unit(benchmark::kMicrosecond);

// config_side over runs of 100 scans kidnapped at scan 50 (the scans from
// 1 m back along the loop, the odometry not told): the surprise, both
// filters while it lasts and the re-anchor, averaged over the run.
void BM_ConfigSideDecisionKidnapped(benchmark::State& state) {
  static const std::vector<Step> loop = Loop();
  static const std::vector<Step> steps = [] {
    std::vector<Step> s(loop.begin(), loop.begin() + 100);
    for (size_t k = 50; k < s.size(); ++k) s[k].scan = loop[k - 33].scan;  // 33 steps of 30 mm: 1 m back
    return s;
  }();
  Learner learner(std::make_shared<const ConfigSideFeatureModel>());
  for (const Step& s : loop) learner.Add(s.scan, s.context, 300.0, 0.0);
  Decide(state, learner.features(), learner.table(), steps);
}
BENCHMARK(BM_ConfigSideDecisionKidnapped)->Unit(benchmark::kMicrosecond);

void BM_TrailDecision(benchmark::State& state) {
  static const std::vector<Step> steps = Loop();
  Learner learner(std::make_shared<const TrailFeatureModel>());
  for (const Step& s : steps) learner.Add(s.scan, s.context, 300.0, 0.0);
  Decide(state, learner.features(), learner.table(), steps);
}
BENCHMARK(BM_TrailDecision)->Unit(benchmark::kMicrosecond);

// What a run's start costs trail beyond the others: the policy resolves the
// nearest seen cell of every unseen cell once (its FallbackCost order).
void BM_TrailPolicyStart(benchmark::State& state) {
  static const std::vector<Step> steps = Loop();
  Learner learner(std::make_shared<const TrailFeatureModel>());
  for (const Step& s : steps) learner.Add(s.scan, s.context, 300.0, 0.0);
  PolicyOptions options;
  options.seed = 1;
  for (auto _ : state) benchmark::DoNotOptimize(std::make_unique<Policy>(learner.features(), learner.table(), options));
}
BENCHMARK(BM_TrailPolicyStart)->Unit(benchmark::kMicrosecond);

void BM_ConfigDecision(benchmark::State& state) {
  static const std::vector<Step> steps = Loop();
  Learner learner(std::make_shared<const ConfigFeatureModel>());
  for (const Step& s : steps) learner.Add(s.scan, s.context, 300.0, 0.0);
  Decide(state, learner.features(), learner.table(), steps);
}
BENCHMARK(BM_ConfigDecision)->Unit(benchmark::kMicrosecond);

// Learning's cost per taught step: the mapper observing laps of the loop,
// each lap a new run (its clock starts again), registered (keyframes, scan
// matches, the pose graph) or not, in the same run. A new mapper every
// `kLaps` laps so the graph stays the size of a few minutes' teaching.
void MapperSteps(benchmark::State& state, bool register_runs) {
  static const std::vector<Step> steps = Loop();
  constexpr int kLaps = 10;
  auto mapper = std::make_unique<localisation::PlaceMapper>(localisation::PlaceMap(), PlaceFeatureModel::kLaserXMm, 1,
                                                            register_runs);
  size_t i = 0;
  int lap = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(mapper->Observe(steps[i].scan, steps[i].context));
    if (++i == steps.size()) {
      i = 0;
      if (++lap == kLaps) {
        state.PauseTiming();
        mapper = std::make_unique<localisation::PlaceMapper>(localisation::PlaceMap(), PlaceFeatureModel::kLaserXMm, 1,
                                                             register_runs);
        lap = 0;
        state.ResumeTiming();
      }
    }
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_MapperStepRegistered(benchmark::State& state) { MapperSteps(state, true); }
BENCHMARK(BM_MapperStepRegistered)->Unit(benchmark::kMicrosecond);
void BM_MapperStepUnregistered(benchmark::State& state) { MapperSteps(state, false); }
BENCHMARK(BM_MapperStepUnregistered)->Unit(benchmark::kMicrosecond);

// One verified scan match of two scans 400 mm apart on the loop, with the
// ambiguity restarts (a loop closure) and without (a run's next keyframe).
void ScanMatch(benchmark::State& state, bool check_ambiguity) {
  const Pose2D a{1000, 500, 0}, b{1400, 500, 5};
  const localisation::ScanMatcher matcher(localisation::ScanEndPoints(CastScan(a), PlaceFeatureModel::kLaserXMm));
  const std::vector<Eigen::Vector2d> source = localisation::ScanEndPoints(CastScan(b), PlaceFeatureModel::kLaserXMm);
  const Pose2D guess = Compose(Between(a, b), Pose2D{30, -20, 2});
  for (auto _ : state) benchmark::DoNotOptimize(matcher.Match(source, guess, check_ambiguity));
}
void BM_ScanMatchLoopClosure(benchmark::State& state) { ScanMatch(state, true); }
BENCHMARK(BM_ScanMatchLoopClosure)->Unit(benchmark::kMicrosecond);
void BM_ScanMatchNextKeyframe(benchmark::State& state) { ScanMatch(state, false); }
BENCHMARK(BM_ScanMatchNextKeyframe)->Unit(benchmark::kMicrosecond);

// The pose graph of 10 laps of the loop (a few minutes' teaching),
// optimised from where the mapper left it.
void BM_PoseGraphOptimise(benchmark::State& state) {
  static const std::vector<Step> steps = Loop();
  localisation::PlaceMapper mapper(localisation::PlaceMap(), PlaceFeatureModel::kLaserXMm, 1, true);
  for (int lap = 0; lap < 10; ++lap) {
    for (const Step& s : steps) mapper.Observe(s.scan, s.context);
  }
  for (auto _ : state) {
    localisation::PoseGraph graph = mapper.graph();
    benchmark::DoNotOptimize(graph.Optimise(0));
  }
  state.counters["keyframes"] = static_cast<double>(mapper.graph().poses().size());
  state.counters["constraints"] = static_cast<double>(mapper.graph().constraints().size());
}
BENCHMARK(BM_PoseGraphOptimise)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace bayes_imitation

BENCHMARK_MAIN();
