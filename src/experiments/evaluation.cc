#include "bayes_imitation/experiments/evaluation.h"

#include <atomic>
#include <algorithm>
#include <cmath>
#include <limits>
#include <exception>
#include <memory>
#include <mutex>
#include <random>
#include <stdexcept>
#include <thread>

#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/runtime/session.h"
#include "bayes_imitation/core/learning/welford.h"
#include "bayes_imitation/core/localisation/pose_math.h"
#include "bayes_imitation/experiments/clearance.h"
#include "bayes_imitation/experiments/route.h"
#include "bayes_imitation/experiments/seeds.h"
#include "bayes_imitation/hal/policy_loop.h"
#include "bayes_imitation/sim/simulator.h"

namespace bayes_imitation {
namespace experiments {
namespace {

// The first obstacle's bounding box (Passage).
struct Box {
  bool valid = false;
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
};

Box FirstObstacleBox(const sim::WorldSpec& world) {
  Box box;
  if (world.obstacles.empty() || world.obstacles.front().vertices.empty()) return box;
  box.valid = true;
  box.x0 = box.y0 = std::numeric_limits<double>::infinity();
  box.x1 = box.y1 = -std::numeric_limits<double>::infinity();
  for (const auto& v : world.obstacles.front().vertices) {
    box.x0 = std::min(box.x0, v.x_mm);
    box.x1 = std::max(box.x1, v.x_mm);
    box.y0 = std::min(box.y0, v.y_mm);
    box.y1 = std::max(box.y1, v.y_mm);
  }
  return box;
}

// Whether arc length s (unwrapped) lies at least margin from every corner of
// a loop route.
bool OnStraight(const Route& route, const std::vector<double>& corners, double s_mm, double margin_mm) {
  const double lap = route.Length();
  const double s = s_mm - std::floor(s_mm / lap) * lap;
  // The loop's start point is a corner only if it sits at a bend; ours sits
  // on a straight, so the interior waypoints are the corners.
  for (double c : corners) {
    double d = std::abs(s - c);
    d = std::min(d, lap - d);
    if (d < margin_mm) return false;
  }
  return true;
}

// The kidnap's own random stream ("kidnap" in ASCII), apart from the trial's
// laser, start and policy streams, so adding a kidnap changes nothing else.
constexpr uint64_t kKidnapStream = 0x6b69646e6170ULL;

// A free pose on the route: a route point at a uniformly drawn arc length,
// heading along the route within +-heading_deg.
Pose2D KidnapPose(const sim::Simulator& sim, const Route& route, double heading_deg, std::mt19937_64* rng) {
  std::uniform_real_distribution<double> arc(0.0, route.Length());
  std::uniform_real_distribution<double> turn(-heading_deg, heading_deg);
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const double s = arc(*rng);
    const sim::PointMm p = route.PointAt(s), d = route.DirectionAt(s);
    const Pose2D pose{p.x_mm, p.y_mm, std::atan2(d.y_mm, d.x_mm) * 180.0 / M_PI + turn(*rng)};
    if (sim.PoseIsFree(pose)) return pose;
  }
  throw std::runtime_error(sim.spec().file + ": no free kidnap pose on the route in 1000 draws");
}

TrialResult RunTrial(const sim::WorldSpec& world, const Model& model,
                     const std::shared_ptr<const FeatureModelInterface>& features, const Route& route,
                     const ClearanceMap& clearance, const std::vector<GoalView>& goal_views,
                     const std::vector<int>& world_goal_cells,
                     const EvaluationOptions& options, int k) {
  sim::SimOptions sim_options;
  sim_options.seed = MixSeed(options.seed, 3 * k);
  sim_options.noise_stddev_mm = options.laser_noise_mm;
  sim_options.dropout_probability = options.laser_dropout;
  sim_options.odometry = options.odometry;
  sim::Simulator sim(world, sim_options);
  if (options.varied_starts) {
    if (world.start_regions.empty()) throw std::invalid_argument(world.file + ": no start region for varied starts");
    std::mt19937_64 rng(MixSeed(options.seed, 3 * k + 1));
    const std::optional<Pose2D> pose = sim.SampleStartPose(world.start_regions.front(), &rng);
    if (!pose) throw std::runtime_error(world.file + ": no free start pose in region " + world.start_regions.front().name);
    sim.PlaceRobot(*pose);
    sim.StartOdometryAt(*pose);
  }
  PolicyOptions policy_options;
  policy_options.max_trans_mm_s = world.robot.max_trans_mm_s;
  policy_options.max_rot_deg_s = world.robot.max_rot_deg_s;
  policy_options.fallback = options.fallback;
  policy_options.backoff_min_samples = options.backoff_min_samples;
  policy_options.near_cells = options.near_cells;
  policy_options.seed = MixSeed(options.seed, 3 * k + 2);
  // The operator's baseline drives through the same session, without a policy.
  Session session(options.operator_drives ? nullptr : std::make_unique<Policy>(features, model.table, policy_options),
                  SessionOptions());
  PolicyLoop loop(&session, &sim, &sim);
  OperatorOptions op_options = options.op;
  op_options.seed = MixSeed(options.seed, 3 * k + 2);
  ScriptedOperator op(route, world.goal, &clearance, op_options);

  TrialResult result;
  result.trial = k;
  result.start = sim.TruePose();
  result.cell_visits.assign(features->CellCount(), 0);
  auto tracker = std::make_unique<RouteTracker>(route, result.start);
  const double start_s = tracker->s_mm();
  if (options.operator_drives) op.TakeOver(0.0, result.start, {0.0, 0.0}, start_s);
  ClassifierOptions classifier_options = options.classifier;
  classifier_options.loop = route.loop();
  TrialClassifier classifier(world.goal, classifier_options);
  const std::vector<double> corners = route.CornerArcLengths();
  double first_corner_s = std::numeric_limits<double>::infinity();
  for (double c : corners) {
    while (c <= start_s) c += route.Length();
    first_corner_s = std::min(first_corner_s, c);
  }
  const Box box = FirstObstacleBox(world);
  bool above = false, below = false;
  Welford wall;
  bool lifted = false, kidnapped = false;
  std::mt19937_64 kidnap_rng(MixSeed(options.seed ^ kKidnapStream, k));
  LocalisationCounter localisation(options.localisation);
  double moved_s = 0.0;  // the route arc length where a lift or kidnap put it down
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
        if (options.operator_drives) op.TakeOver(t, result.start, {sim.GetVel(), sim.GetRotVel()}, start_s);
        result.moved_at_s = t;
        result.moved_to = result.start;
        moved_s = tracker->s_mm();
        localisation.Moved(t);
      }
      if (options.kidnap_s && !kidnapped && t >= *options.kidnap_s) {
        kidnapped = true;
        const Pose2D to = KidnapPose(sim, route, options.kidnap_heading_deg, &kidnap_rng);
        sim.PlaceRobot(to);  // the odometry is not told
        tracker = std::make_unique<RouteTracker>(route, to);
        classifier.ResetProgress();
        if (options.operator_drives) op.TakeOver(t, to, {sim.GetVel(), sim.GetRotVel()}, tracker->s_mm());
        result.moved_at_s = t;
        result.moved_to = to;
        moved_s = tracker->s_mm();
        localisation.Moved(t);
      }
      // A placement took a new scan there (Simulator::PlaceRobot): this step
      // handles it, not the next time round.
      handled = sim.scan_count();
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
      if (keep) {
        result.trajectory.push_back(pose);
        result.steps.emplace_back();
      }
      // After the first corner: a varied start's way onto the route is no zigzag.
      if (route.loop() && tracker->best_s_mm() >= first_corner_s + options.corner_margin_mm &&
          OnStraight(route, corners, tracker->s_mm(), options.corner_margin_mm)) {
        wall.Add(clearance.DistanceToArenaWallMm({pose.x_mm, pose.y_mm}));
      }
      if (box.valid && pose.x_mm >= box.x0 && pose.x_mm <= box.x1) {
        above = above || pose.y_mm > box.y1;
        below = below || pose.y_mm < box.y0;
      }
      const std::optional<Scan> scan = sim.LatestScan();
      StepContext context;  // the diagnostics' cell: odometry and run time, no previous action
      context.odometry = sim.GetPose();
      context.run_time_s = t;
      const std::optional<int> cell = scan ? features->Cell(*scan, context) : std::nullopt;
      if (!result.first_off_route && tracker->lateral_mm() > options.off_route_mm) {
        result.first_off_route = pose;
        result.first_off_route_cell = cell;
      }
      result.end_cell = cell;
      result.route_progress = (tracker->best_s_mm() - start_s) / route.Length();
      if (result.moved_at_s) result.progress_after_move = (tracker->best_s_mm() - moved_s) / route.Length();
      if (classifier.Update(sample) != TrialOutcome::kRunning) break;
      if (options.operator_drives) {
        const sim::Twist2D command = op.Command(t, pose);
        loop.Step(Velocities{command.trans_mm_s, command.rot_deg_s});
        ++result.decisions;
        if (cell) ++result.cell_visits[*cell];
      } else if (const std::optional<StepResult> step = loop.Step()) {
        const std::optional<PlaceEstimate> place = session.policy()->Place();
        localisation.Add(t, place ? place->world : std::nullopt, pose);
        const PolicyDecision& decision = *step->decision;
        if (keep) result.steps.back() = {true, decision};
        ++result.decisions;
        if (decision.scan_cell) ++result.cell_visits[*decision.scan_cell];
        if (decision.source != PolicyDecision::Source::kCell) ++result.fallback_decisions;
      }
    }
    sim.Step();
  }
  result.place_steps = localisation.steps();
  result.localised_steps = localisation.within();
  result.recovery_s = localisation.recovery_s();
  result.outcome = classifier.outcome();
  result.detail = classifier.detail();
  result.time_s = sim.time_s();
  result.end = sim.TruePose();
  result.travelled_mm = sim.travelled_mm();
  result.first_obstacle = above && below ? Passage::kBoth : above ? Passage::kAbove : below ? Passage::kBelow : Passage::kNone;
  // Start-origin odometry reads the goal in this run's own frame (no lift or
  // kidnap, error-free), so its cells are this run's; world odometry shares them.
  const std::vector<int> goal_cells = options.odometry.origin == sim::OdometryOrigin::kStart
                                          ? GoalCells(goal_views, *features, result.start)
                                          : world_goal_cells;
  result.end_cell_is_goal_cell =
      result.end_cell && std::binary_search(goal_cells.begin(), goal_cells.end(), *result.end_cell);
  if (route.loop()) {
    const double driven_s = tracker->best_s_mm() - start_s;
    result.laps = static_cast<int>(std::floor(driven_s / route.Length()));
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
  const std::shared_ptr<const FeatureModelInterface>& features = model.shared_features();
  if (options.trials < 0) throw std::invalid_argument("trials must not be negative");
  const Route route = RouteForWorld(world);
  const ClearanceMap clearance(world);
  const std::vector<GoalView> goal_views = route.loop() ? std::vector<GoalView>() : GoalViews(world);
  const std::vector<int> world_goal_cells = GoalCells(goal_views, *features, Pose2D{});
  std::vector<TrialResult> results(options.trials);
  std::atomic<int> next{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  const auto worker = [&]() {
    for (int k = next++; k < options.trials; k = next++) {
      try {
        results[k] = RunTrial(world, model, features, route, clearance, goal_views, world_goal_cells, options, k);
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

std::string ToString(Passage passage) {
  switch (passage) {
    case Passage::kNone: return "none";
    case Passage::kBelow: return "below";
    case Passage::kAbove: return "above";
    case Passage::kBoth: return "both";
  }
  return "?";
}

std::vector<GoalView> GoalViews(const sim::WorldSpec& world) {
  sim::SimOptions options;
  options.noise_stddev_mm = 0.0;
  options.dropout_probability = 0.0;
  std::vector<GoalView> views;
  for (int dx = -100; dx <= 100; dx += 50) {
    for (int dy = -100; dy <= 100; dy += 50) {
      for (int dt = -10; dt <= 10; dt += 5) {
        const Pose2D pose{world.goal.pose.x_mm + dx, world.goal.pose.y_mm + dy, world.goal.pose.theta_deg + dt};
        sim::Simulator sim(world, options);
        if (!sim.PlaceRobot(pose)) continue;
        const int64_t before = sim.scan_count();
        while (sim.scan_count() == before) sim.Step();
        views.push_back({pose, *sim.LatestScan()});
      }
    }
  }
  return views;
}

std::vector<int> GoalCells(const std::vector<GoalView>& views, const FeatureModelInterface& features,
                           const Pose2D& odometry_origin) {
  std::vector<int> cells;
  for (const GoalView& view : views) {
    StepContext context;  // a model that needs odometry bins the goal's pose as the odometry reads it
    context.odometry = localisation::Between(odometry_origin, view.pose);
    const std::optional<int> cell = features.Cell(view.scan, context);
    if (cell) cells.push_back(*cell);
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return cells;
}

std::vector<int> GoalCells(const sim::WorldSpec& world, const FeatureModelInterface& features) {
  return GoalCells(GoalViews(world), features, Pose2D{});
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
  int64_t place_steps = 0, localised_steps = 0;
  Welford recovery;
  for (const TrialResult& r : results) {
    place_steps += r.place_steps;
    localised_steps += r.localised_steps;
    if (!r.moved_at_s) continue;
    ++s.moved;
    if (r.recovery_s) recovery.Add(*r.recovery_s);
    if (r.recovery_s && *r.recovery_s <= 3.0) ++s.recovered_3s;
  }
  if (place_steps > 0) s.localised_share = static_cast<double>(localised_steps) / static_cast<double>(place_steps);
  if (recovery.n() > 0) s.mean_recovery_s = recovery.mean();
  return s;
}

}  // namespace experiments
}  // namespace bayes_imitation
