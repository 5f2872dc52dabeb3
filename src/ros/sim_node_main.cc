// sim_node: the Box2D P3DX + URG simulator as a ROS node (see sim_node.h).
#include <ros/ros.h>

#include "sim_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_node");
  ros::NodeHandle nh;
  try {
    bayes_imitation::SimNode node(nh, bayes_imitation::ReadSimNodeOptions(ros::NodeHandle("~")));
    node.Run();
  } catch (const std::exception& e) {
    // World and robot errors name the file, line and field.
    ROS_FATAL("sim_node: %s", e.what());
    return 1;
  }
  return 0;
}
