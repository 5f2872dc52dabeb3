#include "src/ros/imitation_options.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include <ros/package.h>

#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/core/io/robot_params.h"
#include "bayes_imitation/ros/node_params.h"

namespace bayes_imitation {
namespace {

constexpr double kMmPerM = 1000.0, kDegPerRad = 180.0 / M_PI;

// The package's robots/p3dx.yaml, or "" (built-in P3DX defaults) without the package.
std::string DefaultRobotFile() {
  const std::string package = ros::package::getPath("bayes_imitation");
  std::error_code error;
  const std::string path = package + "/robots/p3dx.yaml";
  return !package.empty() && std::filesystem::exists(path, error) ? path : "";
}

}  // namespace

ImitationOptions ReadImitationOptions(const ros::NodeHandle& nh) {
  const ParamReader p(nh);
  ImitationOptions options;
  ImitationRuntimeOptions& o = options.runtime;
  o.mode = p.Choice<ImitationMode>("mode", "learn", {{"learn", ImitationMode::kLearn}, {"run", ImitationMode::kRun}});
  const bool learn = o.mode == ImitationMode::kLearn;
  o.log_path = p.String("log", "");  // unset or empty: a new file per session
  if (o.log_path.empty()) o.log_path = DefaultLogName(learn ? "imitation_learn" : "imitation_corrections");
  o.overwrite_log = p.Bool("overwrite_log", false);
  o.velocity_source = p.Choice<VelocitySource>(
      "velocity_source", "odom", {{"odom", VelocitySource::kOdometry}, {"command", VelocitySource::kCommand}});
  o.learn_on_exit = p.Bool("learn_on_exit", false);
  o.model_path = p.String("model", "");
  o.feature_model = p.String("feature_model", kDefaultFeatureModel);
  if (o.feature_model.empty()) o.feature_model = kDefaultFeatureModel;  // launch files' "" = the default
  if (!FeatureModelRegistry::Instance().Find(o.feature_model)) {
    p.Fail("feature_model",
           "unknown model '" + o.feature_model + "' (known: " + FeatureModelRegistry::Instance().NamesText() + ")");
  }
  if (o.model_path.empty() && (!learn || o.learn_on_exit)) {
    p.Fail("model", learn ? "required with learn_on_exit" : "required in run mode");
  }
  o.robot_file = p.String("robot_file", DefaultRobotFile());
  RobotParams robot;
  try {
    if (!o.robot_file.empty()) robot = LoadRobotParams(o.robot_file);
  } catch (const std::exception& e) {
    p.Fail("robot_file", e.what());
  }
  // Limits: the robot file's, unless set one by one (m/s, rad/s).
  const auto metres = [&](const char* name, double mm, NumberRange range) {
    return kMmPerM * p.Number(name, mm / kMmPerM, range);
  };
  const auto radians = [&](const char* name, double deg, NumberRange range) {
    return kDegPerRad * p.Number(name, deg / kDegPerRad, range);
  };
  VelocityLimits limits;
  limits.max_trans_mm_s = metres("max_linear_speed", robot.max_trans_mm_s, NumberRange::kPositive);
  limits.max_rot_deg_s = radians("max_angular_speed", robot.max_rot_deg_s, NumberRange::kPositive);
  limits.trans_accel_mm_s2 = metres("linear_accel", robot.trans_accel_mm_s2, NumberRange::kNonNegative);
  limits.trans_decel_mm_s2 = metres("linear_decel", robot.trans_decel_mm_s2, NumberRange::kNonNegative);
  limits.rot_accel_deg_s2 = radians("angular_accel", robot.rot_accel_deg_s2, NumberRange::kNonNegative);
  limits.rot_decel_deg_s2 = radians("angular_decel", robot.rot_decel_deg_s2, NumberRange::kNonNegative);
  o.session.limits = limits;
  o.policy.max_trans_mm_s = limits.max_trans_mm_s;
  o.policy.max_rot_deg_s = limits.max_rot_deg_s;
  o.policy.fallback = p.Choice<FallbackMode>("fallback", "nearest",
                                             {{"nearest", FallbackMode::kNearest}, {"stop", FallbackMode::kStop}});
  o.policy.seed = static_cast<uint64_t>(p.Int("seed", 0, 0));
  o.session.arbiter.scan_timeout_s = p.Number("scan_timeout", 0.5, NumberRange::kPositive);
  o.session.arbiter.takeover_quiet_s = p.Number("takeover_quiet_time", 2.0, NumberRange::kNonNegative);
  o.session.arbiter.start_paused = p.Bool("start_paused", false);
  o.session.record = learn ? RecordSteps::kAll : RecordSteps::kOperator;
  options.watchdog_rate_hz = p.Number("watchdog_rate", 20.0, NumberRange::kPositive);
  options.publish_markers = p.Bool("publish_markers", true);
  options.text_frame = p.String("text_frame", "");
  options.text_x_m = p.Number("text_x", 0.0);
  options.text_y_m = p.Number("text_y", 0.0);
  options.text_z_m = p.Number("text_z", 0.8);
  options.place_frame = p.String("place_frame", "map");
  if (options.place_frame.empty()) p.Fail("place_frame", "must name a frame (map or odom)");
  return options;
}

std::string ToString(const ImitationOptions& o) {
  std::ostringstream out;
  out << ToString(o.runtime) << "\nwatchdog_rate: " << o.watchdog_rate_hz << " Hz, publish_markers: "
      << o.publish_markers << "\ntext: frame " << (o.text_frame.empty() ? "base_link" : o.text_frame) << " at ("
      << o.text_x_m << ", " << o.text_y_m << ", " << o.text_z_m << ") m, place markers in " << o.place_frame;
  return out.str();
}

}  // namespace bayes_imitation
