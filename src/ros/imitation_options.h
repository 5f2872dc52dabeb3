#ifndef BAYES_IMITATION_SRC_ROS_IMITATION_OPTIONS_H_
#define BAYES_IMITATION_SRC_ROS_IMITATION_OPTIONS_H_

#include <stdexcept>
#include <string>

#include <ros/node_handle.h>

#include "bayes_imitation/core/runtime/drive_arbiter.h"
#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/inference/policy.h"
#include "bayes_imitation/core/runtime/velocity_limiter.h"

namespace bayes_imitation {

enum class ImitationMode {
  kLearn,  // the operator drives, every scan is recorded
  kRun,    // the policy drives, the operator may take over
};

// Where the logged velocities come from.
enum class VelocitySource {
  kOdometry,  // measured: the latest odom twist (as in the paper)
  kCommand,   // the last command sent on cmd_vel
};

// Everything imitation_node reads from the parameter server, read once at start.
struct ImitationOptions {
  ImitationMode mode = ImitationMode::kLearn;
  // Scan log: every scan in learn mode, the operator's corrections in run mode.
  // Default: imitation_learn_<time>.log / imitation_corrections_<time>.log.
  std::string log_path;
  // An existing non-empty log is an error unless this is set (hours of
  // teaching must not vanish because a launch was repeated).
  bool overwrite_log = false;
  VelocitySource velocity_source = VelocitySource::kOdometry;
  // Learn mode: learn `model_path` from the log on exit. Run mode: the model.
  bool learn_on_exit = false;
  std::string model_path;
  // Learn mode: the feature model learned (docs/models.md). Run mode: the
  // model file says which.
  std::string feature_model = kDefaultFeatureModel;
  // Robot file the limits came from (default: the package's robots/p3dx.yaml;
  // "" = built-in P3DX defaults).
  std::string robot_file;

  PolicyOptions policy;
  VelocityLimits limits;
  DriveArbiterOptions arbiter;
  double watchdog_rate_hz = 20.0;  // how often the scan watchdog is checked
  bool publish_markers = true;
  // The cell text: frame ("" = the robot's base_link) and position in it, m.
  std::string text_frame;
  double text_x_m = 0.0, text_y_m = 0.0, text_z_m = 0.8;
};

// A parameter that is missing where required, has the wrong type or value.
class ImitationOptionsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads all of imitation_node's parameters from `private_nh` (~mode, ~log,
// ~overwrite_log,
// ~model, ~learn_on_exit, ~velocity_source, ~robot_file, ~max_linear_speed,
// ~max_angular_speed, ~linear_accel, ~linear_decel, ~angular_accel,
// ~angular_decel, ~fallback, ~seed, ~scan_timeout, ~takeover_quiet_time,
// ~start_paused, ~watchdog_rate, ~publish_markers, ~text_frame, ~text_x,
// ~text_y, ~text_z). ROS units (m/s, rad/s)
// are converted to the core's mm/s and deg/s. Limits default to the robot
// file. Throws ImitationOptionsError naming the parameter.
ImitationOptions ReadImitationOptions(const ros::NodeHandle& private_nh);

// One line per option, for the start-up log.
std::string ToString(const ImitationOptions& options);

std::string ToString(ImitationMode mode);
std::string ToString(VelocitySource source);

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_SRC_ROS_IMITATION_OPTIONS_H_
