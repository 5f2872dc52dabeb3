#ifndef BAYES_IMITATION_EXPERIMENTS_EVALUATION_H_
#define BAYES_IMITATION_EXPERIMENTS_EVALUATION_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/core/inference/policy.h"
#include "bayes_imitation/experiments/localisation_check.h"
#include "bayes_imitation/experiments/scripted_operator.h"
#include "bayes_imitation/experiments/trial_monitor.h"
#include "bayes_imitation/sim/odometry_options.h"
#include "bayes_imitation/sim/world.h"

namespace bayes_imitation {
namespace experiments {

// How trials of a learned model are run and judged.
struct EvaluationOptions {
  int trials = 100;
  bool varied_starts = false;  // false: every trial from q0
  uint64_t seed = 0;
  int threads = 2;
  std::optional<double> laser_noise_mm;  // default: the robot file
  std::optional<double> laser_dropout;
  sim::OdometryOptions odometry;  // default: perfect, world frame
  FallbackMode fallback = FallbackMode::kNearest;
  int backoff_min_samples = PolicyOptions().backoff_min_samples;  // docs/models.md
  bool near_cells = PolicyOptions().near_cells;                    // docs/models.md, "Near cells"
  ClassifierOptions classifier;  // classifier.loop is set from the world's route
  double off_route_mm = 450.0;   // diagnostics: where a trajectory first left the route
  int keep_trajectories = 0;     // keep the poses of the first N trials (plots)
  // Robustness: lift the robot at this time and put it back at the start.
  std::optional<double> lift_and_replace_s;
  // Kidnap: at this time put the robot down at a random pose on the route
  // (a route point at a uniformly drawn arc length, heading along the route
  // within +-kidnap_heading_deg, free of walls; seeded per trial), the
  // odometry not told.
  std::optional<double> kidnap_s;
  double kidnap_heading_deg = 20.0;
  // A localising model's estimate counts as right within these (issue 17).
  LocalisationBounds localisation;
  // Baseline: the scripted operator drives every trial instead of the model
  // (same starts, judging and diagnostics; the model only names the cells).
  bool operator_drives = false;
  OperatorOptions op;  // its seed is replaced per trial
  // Wall following: the wall distance is sampled only on the straights, this
  // far (route arc length) from every corner, so corners do not count as
  // zigzag, and only once past the first corner (a start's approach neither).
  double corner_margin_mm = 600.0;
};

// Which way a trajectory went round the world's first obstacle (scenario 2:
// the lower or the upper corridor): with its centre inside the obstacle's x
// extent, below or above its bounding box.
enum class Passage { kNone, kBelow, kAbove, kBoth };
// "none", "below", "above", "both".
std::string ToString(Passage passage);

// The policy's decision at one kept pose (trajectory[i]): what it drew and
// from where, so a stop can be traced to the cell that said stop.
struct StepTrace {
  bool decided = false;  // false: the trial ended on this scan, or the operator drove
  PolicyDecision decision;
};

// One trial's result (ground truth, for the CSV).
struct TrialResult {
  int trial = 0;
  Pose2D start;
  TrialOutcome outcome = TrialOutcome::kRunning;
  std::string detail;
  double time_s = 0.0;
  Pose2D end;
  double travelled_mm = 0.0;
  double route_progress = 0.0;  // best arc length / route length (laps for a loop)
  // Wall following: on the straights (see corner_margin_mm).
  int laps = 0;
  int corners = 0;
  double wall_distance_mean_mm = 0.0;
  double wall_distance_sd_mm = 0.0;
  Passage first_obstacle = Passage::kNone;
  // Where it ended: the cell of its last scan, and whether it is one of the
  // goal's cells (GoalCells; a stop away from the goal in a goal cell is the
  // paper's "goal configuration found along the path").
  std::optional<int> end_cell;
  bool end_cell_is_goal_cell = false;
  // Decisions per scan cell over the trial (size: the model's cell count).
  std::vector<int> cell_visits;
  // Diagnostics: first sample farther than off_route_mm from the route.
  std::optional<Pose2D> first_off_route;
  std::optional<int> first_off_route_cell;
  int64_t decisions = 0;
  int64_t fallback_decisions = 0;  // scan's cell unseen: nearest cell or stop
  std::vector<Pose2D> trajectory;  // only for the first keep_trajectories trials
  std::vector<StepTrace> steps;    // beside trajectory, one per pose
  // Lift or kidnap: where the robot was put down and when (nullopt: never).
  std::optional<double> moved_at_s;
  std::optional<Pose2D> moved_to;
  // Route progress from where it was put down to the best arc length reached
  // after it (route lengths; laps for a loop).
  double progress_after_move = 0.0;
  // Localisation, for models whose tracker has a place with a world pose:
  // decisions with an estimate, those within the bounds of the true pose,
  // and after a lift or kidnap the seconds until it was back within them.
  int64_t place_steps = 0;
  int64_t localised_steps = 0;
  std::optional<double> recovery_s;
};

// Runs `options.trials` independent trials (trial k seeded from seed and k,
// so the table is the same whatever the thread count).
std::vector<TrialResult> RunEvaluation(const sim::WorldSpec& world, const Model& model,
                                       const EvaluationOptions& options);

// Aggregate of a set of trials.
struct EvaluationSummary {
  int trials = 0;
  int goal_reached = 0, stopped_away = 0, lost = 0, bumped = 0, completed = 0;
  double mean_laps = 0.0, mean_corners = 0.0;
  int lapped = 0;  // trials with at least one lap
  double wall_distance_mean_mm = 0.0, wall_distance_sd_mm = 0.0;  // over trials' means / sds
  double mean_progress = 0.0;
  // Localisation over all trials' decisions with a place estimate (nullopt:
  // the model does not localise); trials moved, and of those back within
  // the bounds within 3 s, and their mean recovery time.
  std::optional<double> localised_share;
  int moved = 0, recovered_3s = 0;
  std::optional<double> mean_recovery_s;
};
EvaluationSummary Summarize(const std::vector<TrialResult>& results);

// The goal's cells: those of the noise-free scans at the poses within 100 mm
// (50 mm grid) and 10 deg (5 deg steps) of the world's goal pose - where a
// robot that stops "at the goal" stops. Ascending, without repeats.
std::vector<int> GoalCells(const sim::WorldSpec& world, const FeatureModelInterface& features);

// The noise-free scans of those poses, taken once per evaluation.
struct GoalView {
  Pose2D pose;  // world frame
  Scan scan;
};
std::vector<GoalView> GoalViews(const sim::WorldSpec& world);
// Their cells with the odometry read in the frame whose origin is
// `odometry_origin` (Pose2D{}: the world's; a run's start pose for
// start-origin odometry).
std::vector<int> GoalCells(const std::vector<GoalView>& views, const FeatureModelInterface& features,
                           const Pose2D& odometry_origin);

}  // namespace experiments
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_EXPERIMENTS_EVALUATION_H_
