#ifndef BAYES_IMITATION_CORE_RUNTIME_IMITATION_RUNTIME_H_
#define BAYES_IMITATION_CORE_RUNTIME_IMITATION_RUNTIME_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "bayes_imitation/core/explain/explain.h"
#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/features/scan.h"
#include "bayes_imitation/core/inference/policy.h"
#include "bayes_imitation/core/runtime/log_recorder.h"
#include "bayes_imitation/core/runtime/session.h"

namespace bayes_imitation {

enum class ImitationMode { kLearn, kRun };  // record the operator / drive from a model
enum class VelocitySource { kOdometry, kCommand };  // what learn mode logs: odom twist / the command

// What the robot side runs (imitation_node's parameters, README "Teach and
// run", in the core's units).
struct ImitationRuntimeOptions {
  ImitationMode mode = ImitationMode::kLearn;
  std::string log_path;
  bool overwrite_log = false;
  VelocitySource velocity_source = VelocitySource::kOdometry;
  bool learn_on_exit = false;
  std::string model_path;  // run: the model; learn with learn_on_exit: the one written
  std::string feature_model = kDefaultFeatureModel;  // learn mode
  std::string robot_file;  // where the limits came from ("" built-in), for the start-up log
  PolicyOptions policy;
  SessionOptions session;  // arbiter, limits, recording
};

// PREFIX_YYYYmmdd_HHMMSS.log in the working directory: a new log per run.
std::string DefaultLogName(const std::string& prefix);
// One line per option, for the start-up log.
std::string ToString(const ImitationRuntimeOptions& options);

// What one scan gave, beyond the session's step: what to tell the operator.
struct ImitationStep {
  StepResult step;
  std::optional<std::string> explanation;  // run mode: when it changed since the last scan
  bool waiting_for_odometry = false;       // run mode, a model that needs odometry has none yet
  bool recording_zero_velocities = false;  // learn mode from odom, none came yet
  bool not_recorded = false;               // a non-finite or absurd velocity kept the scan out of the log
  bool stop_no_cell = false;               // the robot drives and the scan has no cell
};

// The robot side of teaching and running, ROS or not: in learn mode a
// recorder of the operator's drive (a scan log, with a live table), in run
// mode a model's policy with its explainer, and one runtime Session over
// either. imitation_node converts messages and forwards them here.
class ImitationRuntime {
 public:
  // Opens the log and, in run mode, loads the model; throws naming the file.
  explicit ImitationRuntime(const ImitationRuntimeOptions& options);

  // One scan with the session's clock, a steady clock, and the odometry so
  // far (pose and velocities, unset before the first message).
  ImitationStep Step(const Scan& scan, double time_s, double steady_s, const std::optional<Pose2D>& odom_pose,
                     const std::optional<Velocities>& odom_velocities);
  // The operator's command; *takes_over when it ends the robot's drive.
  Velocities OnOperatorCommand(const Velocities& command, double time_s, bool* takes_over);
  Velocities Stop(double time_s) { return session_->Stop(time_s); }
  bool WatchdogStop(double time_s, double steady_s) { return session_->WatchdogStop(time_s, steady_s); }
  void SetAutonomyEnabled(bool enabled) { session_->SetAutonomyEnabled(enabled); }

  // A line on what was loaded or where it records, for the start-up log.
  const std::string& description() const { return description_; }
  const FeatureModelInterface& features() const { return *features_; }
  // The table the view shows: the model's (run) or the live one (learn).
  const CellTable& table() const;
  const Session& session() const { return *session_; }
  const DecisionExplainer* explainer() const { return explainer_.get(); }
  int64_t records() const { return recorder_->records(); }

  // Learn mode with learn_on_exit: learns the log as written into the model
  // file, as `learn` would. Returns the summary line ("" when not asked);
  // throws naming what went wrong.
  std::string LearnOnExit() const;

 private:
  ImitationRuntimeOptions options_;
  std::shared_ptr<const FeatureModelInterface> features_;
  std::unique_ptr<DecisionExplainer> explainer_;  // run mode only
  std::unique_ptr<LogRecorder> recorder_;
  std::unique_ptr<Session> session_;
  std::string description_;
  std::string last_explanation_;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_RUNTIME_IMITATION_RUNTIME_H_
