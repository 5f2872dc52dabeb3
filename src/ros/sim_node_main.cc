// sim_node: the Box2D P3DX + URG simulator as a ROS node (see sim_node.h).
#include <ros/ros.h>

#include "bayes_imitation/ros/node_params.h"
#include "bayes_imitation/ros/node_usage.h"
#include "sim_node.h"

namespace {

constexpr char kUsage[] =
    "usage: rosrun bayes_imitation sim_node [_world:=scenario1] [_seed:=0] [_start:=NAME]\n"
    "       [_speed:=1.0] [_noise_stddev_mm:=0] [_dropout_probability:=0] [_reset_to:=NAME]\n"
    "       [_cmd_vel_timeout:=0.6] [_odom_rate:=50] [_worlds_dir:=DIR]\n"
    "The Box2D P3DX + URG simulator: subscribes cmd_vel, publishes scan, odom, tf,\n"
    "ground_truth, bump, bumped, world_markers (and /clock with use_sim_time).\n"
    "Services: ~reset (std_srvs/Trigger). Topics in: set_pose, initialpose.\n"
    "Parameters are described in the README (section \"Simulator\").\n";

}  // namespace

int main(int argc, char** argv) {
  if (bayes_imitation::PrintUsageIfAsked(argc, argv, kUsage)) return 0;
  ros::init(argc, argv, "sim_node");
  ros::NodeHandle nh;
  const auto options =
      bayes_imitation::ReadNodeOptions("sim_node", [] { return bayes_imitation::ReadSimNodeOptions(ros::NodeHandle("~")); });
  if (!options) return bayes_imitation::kBadParameterExit;
  try {
    bayes_imitation::SimNode node(nh, *options);
    node.Run();
  } catch (const std::exception& e) {
    // World and robot errors name the file, line and field.
    ROS_FATAL("sim_node: %s", e.what());
    return 1;
  }
  return 0;
}
