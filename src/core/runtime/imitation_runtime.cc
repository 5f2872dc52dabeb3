#include "bayes_imitation/core/runtime/imitation_runtime.h"

#include <ctime>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/core/io/scan_log.h"
#include "bayes_imitation/core/learning/learn_from_source.h"

namespace bayes_imitation {

std::string DefaultLogName(const std::string& prefix) {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[32];
  std::strftime(stamp, sizeof(stamp), "%Y%m%d_%H%M%S", &local);
  return prefix + "_" + stamp + ".log";
}

std::string ToString(const ImitationRuntimeOptions& o) {
  const VelocityLimits& l = *o.session.limits;
  const DriveArbiterOptions& a = o.session.arbiter;
  std::ostringstream out;
  out << "mode: " << (o.mode == ImitationMode::kLearn ? "learn" : "run") << ", log: " << o.log_path
      << (o.overwrite_log ? " (may overwrite)" : "") << ", velocity_source: "
      << (o.velocity_source == VelocitySource::kOdometry ? "odom" : "command") << "\nmodel: "
      << (o.model_path.empty() ? "(none)" : o.model_path) << ", learn_on_exit: " << o.learn_on_exit
      << ", feature_model (learn mode): " << o.feature_model << "\nrobot_file: "
      << (o.robot_file.empty() ? "(built-in p3dx defaults)" : o.robot_file) << "\nmax speed: " << l.max_trans_mm_s
      << " mm/s, " << l.max_rot_deg_s << " deg/s; accel / decel: " << l.trans_accel_mm_s2 << " / "
      << l.trans_decel_mm_s2 << " mm/s^2, " << l.rot_accel_deg_s2 << " / " << l.rot_decel_deg_s2
      << " deg/s^2 (0 = unlimited)\nfallback: " << ToString(o.policy.fallback) << ", seed: " << o.policy.seed
      << "\nscan_timeout: " << a.scan_timeout_s << " s (ROS and wall clock), takeover_quiet_time: "
      << a.takeover_quiet_s << " s (0 = until resumed), start_paused: " << a.start_paused;
  return out.str();
}

ImitationRuntime::ImitationRuntime(const ImitationRuntimeOptions& options) : options_(options) {
  const bool run = options_.mode == ImitationMode::kRun;
  std::unique_ptr<Policy> policy;
  if (run) {
    const Model model = LoadModel(options_.model_path);  // throws naming file and line
    features_ = model.shared_features();
    policy = std::make_unique<Policy>(features_, model.table, options_.policy);
    explainer_ = std::make_unique<DecisionExplainer>(model);
    description_ = "Loaded " + options_.model_path + ": feature model " + model.feature_model_name() + ", " +
                   std::to_string(model.table.SeenCells()) + " of " + std::to_string(model.table.CellCount()) +
                   " cells seen, " +
                   (model.has_provenance ? std::to_string(model.inputs.size()) + " teaching session(s)"
                                         : "no provenance (explanations say 'unknown')");
  } else {
    features_ = CreateFeatureModel(options_.feature_model);  // throws for an unknown name
    description_ = "Recording to " + options_.log_path;
  }
  recorder_ = std::make_unique<LogRecorder>(options_.log_path, options_.overwrite_log, run ? nullptr : features_);
  session_ = std::make_unique<Session>(std::move(policy), options_.session, recorder_.get());
}

ImitationStep ImitationRuntime::Step(const Scan& scan, double time_s, double steady_s,
                                     const std::optional<Pose2D>& odom_pose,
                                     const std::optional<Velocities>& odom_velocities) {
  ImitationStep result;
  const bool learn = !session_->policy();
  const bool from_odometry = options_.velocity_source == VelocitySource::kOdometry;
  result.waiting_for_odometry = !learn && features_->NeedsOdometry() && !odom_pose;
  result.recording_zero_velocities = learn && from_odometry && !odom_velocities;
  StepInput input;
  input.scan = &scan;
  input.time_s = time_s;
  input.steady_s = steady_s;
  input.odometry = odom_pose;
  if (from_odometry) input.recorded = odom_velocities.value_or(Velocities{});
  const int64_t skipped = recorder_->skipped_bad_velocity();
  result.step = session_->Step(input);
  result.not_recorded = recorder_->skipped_bad_velocity() > skipped;
  result.stop_no_cell = result.step.driver == Driver::kRobot &&
                        result.step.decision->source == PolicyDecision::Source::kStopNoCell;
  if (explainer_ && result.step.decision) {
    std::string text = explainer_->Explain(*result.step.decision);
    if (text != last_explanation_) result.explanation = text;
    last_explanation_ = std::move(text);
  }
  return result;
}

Velocities ImitationRuntime::OnOperatorCommand(const Velocities& command, double time_s, bool* takes_over) {
  *takes_over = session_->policy() && session_->CurrentDriver(time_s) != Driver::kOperator;
  return session_->OnOperatorCommand(command, time_s);
}

const CellTable& ImitationRuntime::table() const {
  return session_->policy() ? session_->policy()->table() : *recorder_->live_table();
}

std::string ImitationRuntime::LearnOnExit() const {
  if (options_.mode != ImitationMode::kLearn || !options_.learn_on_exit) return "";
  if (recorder_->records() == 0) throw std::runtime_error("no scan was recorded in " + options_.log_path);
  ScanLogReader reader(options_.log_path);
  Model model(features_);
  model.has_provenance = true;
  const ModelInput input = LearnSession(&reader, &model);
  SaveModel(options_.model_path, model);
  return options_.model_path + " from " + std::to_string(input.records) + " records (" +
         std::to_string(input.skipped_no_cell) + " without cell" +
         (input.skipped_not_localised > 0
              ? ", of which " + std::to_string(input.skipped_not_localised) + " not localised"
              : std::string()) +
         "), " + std::to_string(model.table.SeenCells()) +
         " cells seen";
}

}  // namespace bayes_imitation
