#include "bayes_imitation/experiments/evaluation.h"

#include <atomic>
#include <cmath>
#include <exception>
#include <memory>
#include <mutex>
#include <random>
#include <stdexcept>
#include <thread>

#include "bayes_imitation/core/feature_model.h"
#include "bayes_imitation/core/welford.h"
#include "bayes_imitation/experiments/clearance.h"
#include "bayes_imitation/experiments/route.h"
#include "bayes_imitation/experiments/seeds.h"
#include "bayes_imitation/hal/policy_loop.h"
#include "bayes_imitation/sim/simulator.h"

namespace bayes_imitation {
namespace experiments {
namespace {

TrialResult RunTrial(const sim::WorldSpec& world, const Model& model,
                     const std::shared_ptr<const FeatureModelInterface>& features, const Route& route,
                     const ClearanceMap& clearance, const EvaluationOptions& options, int k) {
  sim::SimOptions sim_options;
  sim_options.seed = MixSeed(options.seed, 3 * k);
  sim_options.noise_stddev_mm = options.laser_noise_mm;
  sim_options.dropout_probability = options.laser_dropout;
  sim::Simulator sim(world, sim_options);
  if (options.varied_starts) {
    if (world.start_regions.empty()) throw std::invalid_argument(world.file + ": no start region for varied starts");
    std::mt19937_64 rng(MixSeed(options.seed, 3 * k + 1));
    const std::optional<Pose2D> pose = sim.SampleStartPose(world.start_regions.front(), &rng);
    if (!pose) throw std::runtime_error(world.file + ": no free start pose in region " + world.start_regions.front().name);
    sim.PlaceRobot(*pose);
    sim.MoveOdometryTo(*pose);
  }
  PolicyOptions policy_options;
  policy_options.max_trans_mm_s = world.robot.max_trans_mm_s;
  policy_options.max_rot_deg_s = world.robot.max_rot_deg_s;
  policy_options.fallback = options.fallback;
  policy_options.seed = MixSeed(options.seed, 3 * k + 2);
  Policy policy(features, model.table, policy_options);
  PolicyLoop loop(&policy, &sim, &sim);

  TrialResult result;
  result.trial = k;
  result.start = sim.TruePose();
  auto tracker = std::make_unique<RouteTracker>(route, result.start);
  const double start_s = tracker->s_mm();
  ClassifierOptions classifier_options = options.classifier;
  classifier_options.loop = route.loop();
  TrialClassifier classifier(world.goal, classifier_options);
  Welford wall;
  bool lifted = false;
  const bool keep = k < options.keep_trajectories;
  int64_t handled = 0;
  for (;;) {
    if (sim.scan_count() > handled) {
      handled = sim.scan_count();
      const double t = sim.time_s();
      if (options.lift_and_replace_s && !lifted && t >= *options.lift_and_replace_s) {
        lifted = true;
        sim.PlaceRobot(result.start);
        tracker = std::make_unique<RouteTracker>(route, result.start);
        classifier.ResetProgress();
      }
      const Pose2D pose = sim.TruePose();
      tracker->Update(pose);
      TrialSample sample;
      sample.time_s = t;
      sample.pose = pose;
      sample.trans_mm_s = sim.GetVel();
      sample.rot_deg_s = sim.GetRotVel();
      sample.bumped = !sim.bumps().empty();
      sample.travelled_mm = sim.travelled_mm();
      sample.route_s_mm = tracker->best_s_mm();
      if (keep) result.trajectory.push_back(pose);
      if (route.loop()) wall.Add(clearance.DistanceToArenaWallMm({pose.x_mm, pose.y_mm}));
      if (!result.first_off_route && tracker->lateral_mm() > options.off_route_mm) {
        result.first_off_route = pose;
        if (sim.LatestScan()) {
          const std::optional<int> cell = features->Cell(*sim.LatestScan());
          if (cell) result.first_off_route_cell = *cell;
        }
      }
      result.route_progress = (tracker->best_s_mm() - start_s) / route.Length();
      if (classifier.Update(sample) != TrialOutcome::kRunning) break;
      const std::optional<PolicyDecision> decision = loop.Step();
      if (decision) {
        ++result.decisions;
        if (decision->source != PolicyDecision::Source::kCell) ++result.fallback_decisions;
      }
    }
    sim.Step();
  }
  result.outcome = classifier.outcome();
  result.detail = classifier.detail();
  result.time_s = sim.time_s();
  result.end = sim.TruePose();
  result.travelled_mm = sim.travelled_mm();
  if (route.loop()) {
    const double driven_s = tracker->best_s_mm() - start_s;
    result.laps = static_cast<int>(std::floor(driven_s / route.Length()));
    const std::vector<double> corners = route.CornerArcLengths();
    // Corners passed: corner arc lengths (all laps) in (start_s, best_s].
    int passed = 0;
    for (double c : corners) {
      // First occurrence of this corner after the start.
      double at = c;
      while (at <= start_s) at += route.Length();
      for (; at <= tracker->best_s_mm(); at += route.Length()) ++passed;
    }
    result.corners = passed;
    result.wall_distance_mean_mm = wall.mean();
    result.wall_distance_sd_mm = std::sqrt(wall.Variance());
  }
  return result;
}

}  // namespace

std::vector<TrialResult> RunEvaluation(const sim::WorldSpec& world, const Model& model,
                                       const EvaluationOptions& options) {
  std::shared_ptr<const FeatureModelInterface> features = CreateFeatureModel(model.feature_model);
  if (!features) throw std::invalid_argument("unknown feature model '" + model.feature_model + "'");
  if (options.trials < 0) throw std::invalid_argument("trials must not be negative");
  const Route route = RouteForWorld(world);
  const ClearanceMap clearance(world);
  std::vector<TrialResult> results(options.trials);
  std::atomic<int> next{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  const auto worker = [&]() {
    for (int k = next++; k < options.trials; k = next++) {
      try {
        results[k] = RunTrial(world, model, features, route, clearance, options, k);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> threads;
  for (int i = 1; i < std::max(1, options.threads); ++i) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  return results;
}

EvaluationSummary Summarize(const std::vector<TrialResult>& results) {
  EvaluationSummary s;
  Welford laps, corners, wall_mean, wall_sd, progress;
  for (const TrialResult& r : results) {
    ++s.trials;
    switch (r.outcome) {
      case TrialOutcome::kGoalReached: ++s.goal_reached; break;
      case TrialOutcome::kStoppedAway: ++s.stopped_away; break;
      case TrialOutcome::kLost: ++s.lost; break;
      case TrialOutcome::kBumped: ++s.bumped; break;
      case TrialOutcome::kCompleted: ++s.completed; break;
      case TrialOutcome::kRunning: break;
    }
    laps.Add(r.laps);
    corners.Add(r.corners);
    if (r.laps >= 1) ++s.lapped;
    wall_mean.Add(r.wall_distance_mean_mm);
    wall_sd.Add(r.wall_distance_sd_mm);
    progress.Add(r.route_progress);
  }
  s.mean_laps = laps.mean();
  s.mean_corners = corners.mean();
  s.wall_distance_mean_mm = wall_mean.mean();
  s.wall_distance_sd_mm = wall_sd.mean();
  s.mean_progress = progress.mean();
  return s;
}

}  // namespace experiments
}  // namespace bayes_imitation
