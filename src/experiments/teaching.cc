#include "bayes_imitation/experiments/teaching.h"

#include <cmath>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>

#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/core/learning/session_learner.h"
#include "bayes_imitation/core/runtime/session.h"
#include "bayes_imitation/core/io/scan_log.h"
#include "bayes_imitation/experiments/clearance.h"
#include "bayes_imitation/experiments/seeds.h"
#include "bayes_imitation/hal/policy_loop.h"
#include "bayes_imitation/sim/simulator.h"

namespace bayes_imitation {
namespace experiments {
namespace {

enum class EpisodeKind { kDemonstration, kAutonomous };

// Shared state of one teaching session.
class TeachingSession {
 public:
  TeachingSession(const sim::WorldSpec& world, const TeachingOptions& options)
      : world_(world),
        options_(options),
        route_(RouteForWorld(world)),
        clearance_(world),
        features_(CreateFeatureModel(options.feature_model)),  // throws for an unknown name
        // One teaching session; its autonomous runs drive from the live
        // table, so the totals take the samples in record order.
        learner_(Model(features_), options.log_path.empty() ? "scripted operator (not logged)" : options.log_path,
                 SessionTotals::kRecordOrder) {
    if (!options.log_path.empty()) log_ = std::make_unique<ScanLogWriter>(options.log_path);
    for (size_t i = 1; i < options.budgets_min.size(); ++i) {
      if (!(options.budgets_min[i] > options.budgets_min[i - 1])) {
        throw std::invalid_argument("teaching budgets must be ascending");
      }
    }
    if (!(options.varied_start_share >= 0.0 && options.varied_start_share <= 1.0)) {
      throw std::invalid_argument("the varied start share must be in [0, 1]");
    }
    if (options.budgets_min.empty() || !(options.budgets_min.front() > 0)) {
      throw std::invalid_argument("teaching budgets must be positive");
    }
  }

  std::vector<TeachingSnapshot> Run(const std::function<void(const std::string&)>& progress) {
    int episode = 0;
    bool demonstrate_next = false;
    while (snapshots_.size() < options_.budgets_min.size()) {
      const bool demo = episode < options_.initial_demonstrations || !options_.takeover || demonstrate_next;
      const std::string result = RunEpisode(episode, demo ? EpisodeKind::kDemonstration : EpisodeKind::kAutonomous);
      session_time_s_ += episode_end_s_ + 1.0;  // log times keep growing across episodes
      // A run the robot finished alone taught nothing: show the whole task again.
      demonstrate_next = result == "success";
      if (progress) {
        std::ostringstream line;
        line << "episode " << episode << (demo ? " demonstration" : " autonomous") << ": " << result
             << ", teaching " << stats_.operator_s / 60.0 << " min";
        progress(line.str());
      }
      ++episode;
      if (episode > 100000) throw std::runtime_error("teaching does not converge to its budget");
    }
    return snapshots_;
  }

 private:
  std::string RunEpisode(int episode, EpisodeKind kind) {
    sim::SimOptions sim_options;
    sim_options.seed = MixSeed(options_.seed, 2 * episode);
    sim_options.noise_stddev_mm = options_.laser_noise_mm;
    sim_options.dropout_probability = options_.laser_dropout;
    sim_options.odometry = options_.odometry;
    sim::Simulator sim(world_, sim_options);
    OperatorOptions op_options = options_.op;
    op_options.seed = MixSeed(options_.seed, 2 * episode + 1);
    ScriptedOperator op(route_, world_.goal, &clearance_, op_options);

    std::unique_ptr<Policy> policy;  // demonstrations: the operator alone
    bool operator_driving = kind == EpisodeKind::kDemonstration;
    if (!operator_driving) {
      PolicyOptions policy_options;
      policy_options.max_trans_mm_s = world_.robot.max_trans_mm_s;
      policy_options.max_rot_deg_s = world_.robot.max_rot_deg_s;
      policy_options.fallback = options_.fallback;
      policy_options.backoff_min_samples = options_.backoff_min_samples;
      policy_options.near_cells = options_.near_cells;
      policy_options.seed = MixSeed(options_.seed, 1000003 + episode);
      // The feature model with what it learned so far beside the CPT (a map).
      policy = std::make_unique<Policy>(learner_.features(), learner_.table(), policy_options);
      ++stats_.autonomous_runs;
    } else {
      ++stats_.demonstrations;
    }
    if (!operator_driving && options_.varied_start_share > 0.0) PlaceAtVariedStart(episode, &sim);
    const Pose2D start = sim.TruePose();
    RouteTracker tracker(route_, start);
    const double start_s = tracker.s_mm();
    LostDetector lost(options_.lost, 0.0, start_s);
    if (operator_driving) op.TakeOver(0.0, start, {0.0, 0.0}, start_s);
    const double lap_end_s = start_s + options_.laps_per_demonstration * route_.Length();
    const double scan_period_s = 1.0 / world_.robot.laser.rate_hz;

    // One run per episode: the session's clock starts at its first scan
    // (t = 0) and its previous action is the one in force, whoever drove.
    OperatorRecorder recorder(this, &op);
    Session session(std::move(policy), SessionOptions(), &recorder);
    PolicyLoop loop(&session, &sim, &sim);
    int64_t handled_scans = 0;
    // The evaluation's rule for "reached the goal and stopped"; its other
    // verdicts are the lost detector's business here.
    ClassifierOptions goal_rule;
    goal_rule.time_limit_s = options_.episode_limit_s + 1.0;
    goal_rule.no_progress_s = goal_rule.time_limit_s;
    goal_rule.away_stopped_s = goal_rule.time_limit_s;
    TrialClassifier goal_check(world_.goal, goal_rule);
    std::string result = "episode time limit";
    while (sim.time_s() < options_.episode_limit_s) {
      if (sim.scan_count() > handled_scans) {
        handled_scans = sim.scan_count();
        const double t = sim.time_s();
        episode_end_s_ = t;
        const Pose2D pose = sim.TruePose();
        true_pose_ = pose;
        tracker.Update(pose);
        if (!operator_driving) {
          stats_.autonomous_s += scan_period_s;
          // Finished alone?
          if (route_.loop()) {
            if (tracker.best_s_mm() >= lap_end_s) {
              ++stats_.autonomous_successes;
              return "success";
            }
          } else {
            TrialSample sample;
            sample.time_s = t;
            sample.pose = pose;
            sample.travelled_mm = sim.travelled_mm();
            sample.route_s_mm = tracker.best_s_mm();
            if (goal_check.Update(sample) == TrialOutcome::kGoalReached) {
              ++stats_.autonomous_successes;
              return "success";
            }
          }
          LostReason reason = lost.Update(t, tracker.s_mm(), tracker.lateral_mm(), clearance_.FootprintClearanceMm(pose));
          if (!sim.bumps().empty()) reason = LostReason::kAboutToTouch;
          if (reason != LostReason::kNone) {
            ++stats_.takeovers[reason];
            operator_driving = true;
            op.TakeOver(t, pose, {sim.GetVel(), sim.GetRotVel()}, tracker.s_mm());
            result = "lost (" + ToString(reason) + ") at t=" + std::to_string(t);
          } else {
            loop.Step();
          }
        }
        if (operator_driving) {
          const sim::Twist2D command = op.Command(t, pose);
          loop.Step(Velocities{command.trans_mm_s, command.rot_deg_s});  // records via OperatorRecorder
          if (snapshots_.size() >= options_.budgets_min.size()) return result + ", budget reached";
          const bool finished = route_.loop() ? tracker.best_s_mm() >= lap_end_s : op.Done();
          if (finished) return kind == EpisodeKind::kDemonstration ? "demonstrated" : result + ", operator finished";
        }
      }
      sim.Step();
    }
    return result;
  }

  // With probability varied_start_share, puts an autonomous run's robot at a
  // start drawn from the world's start region (its own stream of the seed:
  // neither the laser's, the operator's, the policy's nor the evaluation's).
  void PlaceAtVariedStart(int episode, sim::Simulator* sim) {
    if (world_.start_regions.empty()) throw std::invalid_argument(world_.file + ": no start region for varied teaching starts");
    std::mt19937_64 rng(MixSeed(options_.seed ^ kVariedStartStream, episode));
    if (std::uniform_real_distribution<double>(0.0, 1.0)(rng) >= options_.varied_start_share) return;
    const std::optional<Pose2D> pose = sim->SampleStartPose(world_.start_regions.front(), &rng);
    if (!pose) throw std::runtime_error(world_.file + ": no free start pose in region " + world_.start_regions.front().name);
    sim->PlaceRobot(*pose);
    sim->StartOdometryAt(*pose);
    ++stats_.varied_start_runs;
  }
  // "teachvar" in ASCII.
  static constexpr uint64_t kVariedStartStream = 0x7465616368766172ULL;

  // The operator's steps of an episode, once the operator has reacted
  // (before that the robot still rolls on what it did).
  class OperatorRecorder : public StepRecorderInterface {
   public:
    OperatorRecorder(TeachingSession* teaching, const ScriptedOperator* op) : teaching_(teaching), op_(op) {}
    void Record(const RecordedStep& step) override {
      if (op_->InControl(step.time_s)) teaching_->Record(step);
    }

   private:
    TeachingSession* teaching_;
    const ScriptedOperator* op_;
  };

  // One operator-driven scan: what the log of a human session holds (the
  // measured velocities and the odometry), learned with the session's
  // context: the odometry, the action in force before it, and the time
  // since the episode started (the run clock of the phase model).
  void Record(const RecordedStep& step) {
    ScanLogRecord record;
    record.scan_id = ++logged_;
    record.time_s = session_time_s_ + step.time_s;
    record.run_time_s = step.context.run_time_s;  // the episode's clock, across the operator's takeovers
    record.trans_mm_s = step.velocities.trans_mm_s;
    record.rot_deg_s = step.velocities.rot_deg_s;
    record.robot_global = *step.context.odometry;
    record.scan = step.scan;
    if (log_) {
      record.scan.time_s = record.time_s;
      log_->Write(record);
    }
    learner_.Add(record, step.context);
    stats_.skipped_no_cell = learner_.skipped_no_cell();  // less the steps placed late
    learner_.ObserveTruth(true_pose_);  // the simulator knows where the taught frame lies in the world
    ++stats_.operator_samples;
    stats_.operator_s = stats_.operator_samples / world_.robot.laser.rate_hz;
    const size_t next = snapshots_.size();
    if (next < options_.budgets_min.size() && stats_.operator_s >= options_.budgets_min[next] * 60.0 - 1e-9) {
      TeachingSnapshot snapshot{options_.budgets_min[next], learner_.Snapshot(), {}};
      snapshot.stats = stats_;
      snapshots_.push_back(std::move(snapshot));
    }
  }

  const sim::WorldSpec& world_;
  const TeachingOptions& options_;
  const Route route_;
  const ClearanceMap clearance_;
  std::shared_ptr<const FeatureModelInterface> features_;
  SessionLearner learner_;
  std::unique_ptr<ScanLogWriter> log_;
  std::vector<TeachingSnapshot> snapshots_;
  TeachingStats stats_;
  int64_t logged_ = 0;
  double session_time_s_ = 0.0;
  double episode_end_s_ = 0.0;
  Pose2D true_pose_;  // of the scan being handled
};

}  // namespace

std::vector<TeachingSnapshot> RunTeaching(const sim::WorldSpec& world, const TeachingOptions& options,
                                          const std::function<void(const std::string&)>& progress) {
  TeachingSession session(world, options);
  return session.Run(progress);
}

}  // namespace experiments
}  // namespace bayes_imitation
