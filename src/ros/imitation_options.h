#ifndef BAYES_IMITATION_SRC_ROS_IMITATION_OPTIONS_H_
#define BAYES_IMITATION_SRC_ROS_IMITATION_OPTIONS_H_

#include <string>

#include <ros/node_handle.h>

#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/inference/policy.h"
#include "bayes_imitation/core/runtime/session.h"

namespace bayes_imitation {

enum class ImitationMode { kLearn, kRun };  // record the operator / drive from a model
enum class VelocitySource { kOdometry, kCommand };  // what learn mode logs: odom twist / cmd_vel

// imitation_node's parameters (README, "Teach and run"), read once at start.
struct ImitationOptions {
  ImitationMode mode = ImitationMode::kLearn;
  std::string log_path;  // default: a new imitation_{learn,corrections}_TIME.log
  bool overwrite_log = false;
  VelocitySource velocity_source = VelocitySource::kOdometry;
  bool learn_on_exit = false;
  std::string model_path;  // run: the model; learn with learn_on_exit: the one written
  std::string feature_model = kDefaultFeatureModel;  // learn mode
  std::string robot_file;  // limits (default robots/p3dx.yaml; "" built-in)
  PolicyOptions policy;
  SessionOptions session;  // arbiter, limits (always set), recording
  double watchdog_rate_hz = 20.0;
  bool publish_markers = true;
  std::string text_frame;  // "" = base_link
  double text_x_m = 0.0, text_y_m = 0.0, text_z_m = 0.8;
};

// Reads them from the private node handle, ROS units (m/s, rad/s) into the
// core's mm/s and deg/s, limits from the robot file unless set one by one.
// Throws ParameterError naming the parameter.
ImitationOptions ReadImitationOptions(const ros::NodeHandle& private_nh);
// One line per option, for the start-up log.
std::string ToString(const ImitationOptions& options);

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_SRC_ROS_IMITATION_OPTIONS_H_
