#ifndef BAYES_IMITATION_SRC_ROS_IMITATION_OPTIONS_H_
#define BAYES_IMITATION_SRC_ROS_IMITATION_OPTIONS_H_

#include <string>

#include <ros/node_handle.h>

#include "bayes_imitation/core/runtime/imitation_runtime.h"

namespace bayes_imitation {

// imitation_node's parameters (README, "Teach and run"), read once at start:
// the core runtime's and the node's own (watchdog timer, rviz view).
struct ImitationOptions {
  ImitationRuntimeOptions runtime;
  double watchdog_rate_hz = 20.0;
  bool publish_markers = true;
  std::string text_frame;  // "" = base_link
  double text_x_m = 0.0, text_y_m = 0.0, text_z_m = 0.8;
  // Frame of a localising model's place markers: map (the simulator's world,
  // where a model taught in it knows its taught frame lies) or odom (a robot
  // switched on where teaching began: its taught frame is the odometry's origin).
  std::string place_frame = "map";
};

// Reads them from the private node handle, ROS units (m/s, rad/s) into the
// core's mm/s and deg/s, limits from the robot file unless set one by one.
// Throws ParameterError naming the parameter.
ImitationOptions ReadImitationOptions(const ros::NodeHandle& private_nh);
// One line per option, for the start-up log.
std::string ToString(const ImitationOptions& options);

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_SRC_ROS_IMITATION_OPTIONS_H_
