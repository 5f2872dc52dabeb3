// place_bench: one decision per scan of the models issue 17 added - place,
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
#include "bayes_imitation/core/localisation/pose_math.h"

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

}  // namespace
}  // namespace bayes_imitation

BENCHMARK_MAIN();
