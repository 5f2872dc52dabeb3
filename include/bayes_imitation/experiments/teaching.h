#ifndef BAYES_IMITATION_EXPERIMENTS_TEACHING_H_
#define BAYES_IMITATION_EXPERIMENTS_TEACHING_H_

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/core/inference/policy.h"
#include "bayes_imitation/experiments/scripted_operator.h"
#include "bayes_imitation/experiments/trial_monitor.h"
#include "bayes_imitation/sim/odometry_options.h"
#include "bayes_imitation/sim/world.h"

namespace bayes_imitation {
namespace experiments {

// The paper's teaching protocol, as a scripted operator runs it.
struct TeachingOptions {
  // Teaching minutes (simulated time of operator-driven data) at which the
  // model is saved; teaching stops at the last one. Ascending.
  std::vector<double> budgets_min = {5, 20, 40, 60, 80};
  uint64_t seed = 0;
  OperatorOptions op;
  LostOptions lost;
  std::optional<double> laser_noise_mm;       // default: the robot file
  std::optional<double> laser_dropout;        // default: the robot file
  sim::OdometryOptions odometry;              // default: perfect, world frame
  int initial_demonstrations = 1;  // full operator runs from q0 before the first autonomous one
  bool takeover = true;            // false: only full demonstrations (ablation)
  // Share of the autonomous runs that start from the world's (first) start
  // region instead of q0, drawn with the teaching seed's own stream (apart
  // from the evaluation's), so the operator's takeovers teach those starts.
  // 0: every run from q0 (the paper's protocol). Demonstrations stay at q0.
  double varied_start_share = 0.0;
  double episode_limit_s = 300.0;  // one episode never runs longer
  int laps_per_demonstration = 1;  // loop worlds: a demonstration ends back at q0
  std::string feature_model = kDefaultFeatureModel;
  FallbackMode fallback = FallbackMode::kNearest;
  int backoff_min_samples = PolicyOptions().backoff_min_samples;  // docs/models.md
  bool near_cells = PolicyOptions().near_cells;                    // docs/models.md, "Near cells"
  std::string log_path;  // if set: every operator-driven record as an ARIA-style log
};

// Counts of one teaching session up to a snapshot.
struct TeachingStats {
  int demonstrations = 0;          // full operator runs
  int autonomous_runs = 0;
  int autonomous_successes = 0;    // reached the goal (or lapped) with no takeover
  int varied_start_runs = 0;       // autonomous runs started from the start region
  std::map<LostReason, int> takeovers;
  int64_t operator_samples = 0;    // scans recorded while the operator drove
  double operator_s = 0.0;         // teaching time: simulated time the operator drove
  double autonomous_s = 0.0;       // simulated time the model drove
  int64_t skipped_no_cell = 0;
};

// The model at one teaching budget.
struct TeachingSnapshot {
  double budget_min = 0.0;
  Model model;  // of the session's feature model
  TeachingStats stats;
};

// Runs the protocol in `world` (route from RouteForWorld): demonstrations from
// q0, then autonomous runs of the relearned model where the operator takes
// over when the robot is lost and drives to the goal; only operator-driven
// scans are learned. Deterministic for a seed. `progress` (optional) gets one
// line per episode.
std::vector<TeachingSnapshot> RunTeaching(const sim::WorldSpec& world, const TeachingOptions& options,
                                          const std::function<void(const std::string&)>& progress = {});

}  // namespace experiments
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_EXPERIMENTS_TEACHING_H_
