// cell_node: publishes the feature cell of every scan, so a user can see in
// `rostopic echo cell` which CPT cell the robot is in while teaching or debugging.
//   subscribes: scan (sensor_msgs/LaserScan)
//   publishes:  cell (std_msgs/Int32, -1 when the scan has no cell),
//               cell_description (std_msgs/String, e.g. "D=3 A=15 (cones 3,0)")
//   parameters: ~feature_model (string, default "paper")
#include <memory>
#include <string>

#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/Int32.h>
#include <std_msgs/String.h>

#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/ros/msg_conversion.h"
#include "bayes_imitation/ros/node_params.h"
#include "bayes_imitation/ros/node_usage.h"

namespace {

constexpr char kUsage[] =
    "usage: rosrun bayes_imitation cell_node [_feature_model:=paper]\n"
    "Publishes the feature cell of every scan: subscribes scan (sensor_msgs/LaserScan),\n"
    "publishes cell (std_msgs/Int32, -1 when the scan has no cell) and cell_description\n"
    "(std_msgs/String, e.g. \"D=3 A=15 (cones 3,0)\").\n";

}  // namespace

int main(int argc, char** argv) {
  if (bayes_imitation::PrintUsageIfAsked(argc, argv, kUsage)) return 0;
  ros::init(argc, argv, "cell_node");
  ros::NodeHandle node;
  ros::NodeHandle private_node("~");

  std::string model_name;  // as given (an alias stays an alias in the log)
  const auto read = bayes_imitation::ReadNodeOptions("cell_node", [&] {
    const bayes_imitation::ParamReader params(private_node);
    model_name = params.String("feature_model", "paper");
    try {
      return bayes_imitation::CreateFeatureModel(model_name);
    } catch (const bayes_imitation::UnknownFeatureModelError& e) {
      params.Fail("feature_model", e.what());
    }
  });
  if (!read) return bayes_imitation::kBadParameterExit;
  const std::shared_ptr<const bayes_imitation::FeatureModelInterface> model = *read;
  ROS_INFO("cell_node: feature_model=%s (%d cells)", model_name.c_str(), model->CellCount());

  ros::Publisher cell_pub = node.advertise<std_msgs::Int32>("cell", 10);
  ros::Publisher description_pub = node.advertise<std_msgs::String>("cell_description", 10);
  ros::Subscriber scan_sub = node.subscribe<sensor_msgs::LaserScan>(
      "scan", 10, [&](const sensor_msgs::LaserScan::ConstPtr& msg) {
        const std::optional<int> cell = model->Cell(bayes_imitation::ScanFromLaserScan(*msg));
        std_msgs::Int32 cell_msg;
        cell_msg.data = cell ? *cell : -1;
        cell_pub.publish(cell_msg);
        std_msgs::String description;
        description.data = cell ? model->DescribeCell(*cell) : "no cell (too few valid readings)";
        description_pub.publish(description);
      });
  ros::spin();
  return 0;
}
