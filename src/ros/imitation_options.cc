#include "src/ros/imitation_options.h"

#include <cmath>
#include <ctime>
#include <filesystem>
#include <sstream>

#include <ros/package.h>

#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/core/io/robot_params.h"

namespace bayes_imitation {
namespace {

constexpr double kMmPerM = 1000.0;
constexpr double kDegPerRad = 180.0 / M_PI;

// Reads ~name if it is set; throws when it is set with the wrong type.
template <typename T>
bool ReadIfSet(const ros::NodeHandle& nh, const std::string& name, const char* type, T* value) {
  if (!nh.hasParam(name)) return false;
  if (!nh.getParam(name, *value)) {
    throw ImitationOptionsError("parameter " + nh.resolveName(name) + ": expected " + type);
  }
  return true;
}

std::string ReadString(const ros::NodeHandle& nh, const std::string& name,
                       const std::string& fallback) {
  std::string value = fallback;
  ReadIfSet(nh, name, "a string", &value);
  return value;
}

bool ReadBool(const ros::NodeHandle& nh, const std::string& name, bool fallback) {
  bool value = fallback;
  ReadIfSet(nh, name, "true or false", &value);
  return value;
}

// A finite number; `positive`: > 0, otherwise >= 0.
double ReadNumber(const ros::NodeHandle& nh, const std::string& name, double fallback,
                  bool positive) {
  double value = fallback;
  if (!ReadIfSet(nh, name, "a number", &value)) return value;
  if (!std::isfinite(value) || value < 0.0 || (positive && value == 0.0)) {
    std::ostringstream message;
    message << "parameter " << nh.resolveName(name) << ": " << value << " must be "
            << (positive ? "> 0" : ">= 0");
    throw ImitationOptionsError(message.str());
  }
  return value;
}

// PREFIX_YYYYmmdd_HHMMSS.log (local time), relative to the working directory
// (ROS_HOME for nodes started by roslaunch).
std::string DefaultLogName(const std::string& prefix) {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[32];
  std::strftime(stamp, sizeof(stamp), "%Y%m%d_%H%M%S", &local);
  return prefix + "_" + stamp + ".log";
}

// The package's robots/p3dx.yaml, or "" (built-in P3DX defaults) when the
// package cannot be found.
std::string DefaultRobotFile() {
  const std::string package = ros::package::getPath("bayes_imitation");
  if (package.empty()) return "";
  const std::string path = package + "/robots/p3dx.yaml";
  std::error_code error;
  return std::filesystem::exists(path, error) ? path : "";
}

ImitationMode ParseMode(const ros::NodeHandle& nh, const std::string& name) {
  if (name == "learn") return ImitationMode::kLearn;
  if (name == "run") return ImitationMode::kRun;
  throw ImitationOptionsError("parameter " + nh.resolveName("mode") + ": '" + name +
                              "' is not learn or run");
}

VelocitySource ParseVelocitySource(const ros::NodeHandle& nh, const std::string& name) {
  if (name == "odom") return VelocitySource::kOdometry;
  if (name == "command") return VelocitySource::kCommand;
  throw ImitationOptionsError("parameter " + nh.resolveName("velocity_source") + ": '" + name +
                              "' is not odom or command");
}

}  // namespace

std::string ToString(ImitationMode mode) { return mode == ImitationMode::kLearn ? "learn" : "run"; }

std::string ToString(VelocitySource source) {
  return source == VelocitySource::kOdometry ? "odom" : "command";
}

ImitationOptions ReadImitationOptions(const ros::NodeHandle& nh) {
  ImitationOptions options;
  options.mode = ParseMode(nh, ReadString(nh, "mode", "learn"));
  const bool learn = options.mode == ImitationMode::kLearn;
  // Unset or empty: a new file per session, so no session overwrites another.
  options.log_path = ReadString(nh, "log", "");
  if (options.log_path.empty()) {
    options.log_path = DefaultLogName(learn ? "imitation_learn" : "imitation_corrections");
  }
  options.overwrite_log = ReadBool(nh, "overwrite_log", false);
  options.velocity_source = ParseVelocitySource(nh, ReadString(nh, "velocity_source", "odom"));
  options.learn_on_exit = ReadBool(nh, "learn_on_exit", false);
  options.model_path = ReadString(nh, "model", "");
  options.feature_model = ReadString(nh, "feature_model", kDefaultFeatureModel);
  if (!FeatureModelRegistry::Instance().Find(options.feature_model)) {
    throw ImitationOptionsError("parameter " + nh.resolveName("feature_model") + ": unknown model '" +
                                options.feature_model + "' (known: " +
                                FeatureModelRegistry::Instance().NamesText() + ")");
  }
  if (options.model_path.empty() && (!learn || options.learn_on_exit)) {
    throw ImitationOptionsError("parameter " + nh.resolveName("model") + ": required " +
                                (learn ? "with learn_on_exit" : "in run mode"));
  }

  // Limits: the robot file first, then single parameters in ROS units.
  options.robot_file = ReadString(nh, "robot_file", DefaultRobotFile());
  RobotParams robot;
  if (!options.robot_file.empty()) {
    try {
      robot = LoadRobotParams(options.robot_file);
    } catch (const std::exception& e) {
      throw ImitationOptionsError("parameter " + nh.resolveName("robot_file") + ": " + e.what());
    }
  }
  VelocityLimits& limits = options.limits;
  limits.max_trans_mm_s =
      kMmPerM * ReadNumber(nh, "max_linear_speed", robot.max_trans_mm_s / kMmPerM, true);
  limits.max_rot_deg_s =
      kDegPerRad * ReadNumber(nh, "max_angular_speed", robot.max_rot_deg_s / kDegPerRad, true);
  limits.trans_accel_mm_s2 =
      kMmPerM * ReadNumber(nh, "linear_accel", robot.trans_accel_mm_s2 / kMmPerM, false);
  limits.trans_decel_mm_s2 =
      kMmPerM * ReadNumber(nh, "linear_decel", robot.trans_decel_mm_s2 / kMmPerM, false);
  limits.rot_accel_deg_s2 =
      kDegPerRad * ReadNumber(nh, "angular_accel", robot.rot_accel_deg_s2 / kDegPerRad, false);
  limits.rot_decel_deg_s2 =
      kDegPerRad * ReadNumber(nh, "angular_decel", robot.rot_decel_deg_s2 / kDegPerRad, false);

  options.policy.max_trans_mm_s = limits.max_trans_mm_s;
  options.policy.max_rot_deg_s = limits.max_rot_deg_s;
  const std::string fallback = ReadString(nh, "fallback", ToString(options.policy.fallback));
  try {
    options.policy.fallback = ParseFallbackMode(fallback);
  } catch (const std::exception& e) {
    throw ImitationOptionsError("parameter " + nh.resolveName("fallback") + ": " + e.what());
  }
  int seed = 0;
  if (ReadIfSet(nh, "seed", "an integer", &seed) && seed < 0) {
    throw ImitationOptionsError("parameter " + nh.resolveName("seed") + ": must be >= 0");
  }
  options.policy.seed = static_cast<uint64_t>(seed);

  options.arbiter.scan_timeout_s = ReadNumber(nh, "scan_timeout", 0.5, true);
  options.arbiter.takeover_quiet_s = ReadNumber(nh, "takeover_quiet_time", 2.0, false);
  options.arbiter.start_paused = ReadBool(nh, "start_paused", false);
  options.watchdog_rate_hz = ReadNumber(nh, "watchdog_rate", 20.0, true);
  options.publish_markers = ReadBool(nh, "publish_markers", true);
  options.text_frame = ReadString(nh, "text_frame", "");
  ReadIfSet(nh, "text_x", "a number", &options.text_x_m);
  ReadIfSet(nh, "text_y", "a number", &options.text_y_m);
  ReadIfSet(nh, "text_z", "a number", &options.text_z_m);
  return options;
}

std::string ToString(const ImitationOptions& o) {
  std::ostringstream out;
  out << "mode: " << ToString(o.mode) << "\n"
      << "log: " << o.log_path << (o.overwrite_log ? " (may overwrite)" : "") << "\n"
      << "velocity_source: " << ToString(o.velocity_source) << "\n"
      << "model: " << (o.model_path.empty() ? "(none)" : o.model_path) << "\n"
      << "learn_on_exit: " << (o.learn_on_exit ? "true" : "false") << "\n"
      << "feature_model (learn mode): " << o.feature_model << "\n"
      << "robot_file: " << (o.robot_file.empty() ? "(built-in p3dx defaults)" : o.robot_file)
      << "\n"
      << "max speed: " << o.limits.max_trans_mm_s << " mm/s, " << o.limits.max_rot_deg_s
      << " deg/s\n"
      << "accel / decel: " << o.limits.trans_accel_mm_s2 << " / " << o.limits.trans_decel_mm_s2
      << " mm/s^2, " << o.limits.rot_accel_deg_s2 << " / " << o.limits.rot_decel_deg_s2
      << " deg/s^2 (0 = unlimited)\n"
      << "fallback: " << ToString(o.policy.fallback) << ", seed: " << o.policy.seed << "\n"
      << "scan_timeout: " << o.arbiter.scan_timeout_s << " s, takeover_quiet_time: "
      << o.arbiter.takeover_quiet_s << " s (0 = until resumed), start_paused: "
      << (o.arbiter.start_paused ? "true" : "false") << "\n"
      << "watchdog_rate: " << o.watchdog_rate_hz << " Hz, publish_markers: "
      << (o.publish_markers ? "true" : "false") << "\n"
      << "text: frame " << (o.text_frame.empty() ? "base_link" : o.text_frame) << " at ("
      << o.text_x_m << ", " << o.text_y_m << ", " << o.text_z_m << ") m";
  return out.str();
}

}  // namespace bayes_imitation
