// imitation_node: learn (teleop + recording) or run (policy + takeover) mode.
// Parameters: see src/ros/imitation_options.h and the README.
#include <atomic>
#include <csignal>
#include <exception>

#include <ros/callback_queue.h>
#include <ros/ros.h>

#include "bayes_imitation/ros/node_params.h"
#include "bayes_imitation/ros/node_usage.h"
#include "src/ros/imitation_node.h"

namespace {

std::atomic<bool> g_stop_requested{false};

// Our own handler instead of roscpp's: the node must still publish a last zero
// command after Ctrl-C, which roscpp's handler (shutdown at once) forbids.
void RequestStop(int) { g_stop_requested = true; }

constexpr char kUsage[] =
    "usage: rosrun bayes_imitation imitation_node [_mode:=learn|run] [_log:=FILE] "
    "[_model:=FILE] [_learn_on_exit:=true] [_feature_model:=NAME] [_velocity_source:=odom|command] ...\n"
    "Teaches (learn) or runs (run) the paper's imitation policy, with any feature model of\n"
    "docs/models.md (learn mode: _feature_model, default config; run mode: the model file's).\n"
    "Topics: scan, odom, teleop/cmd_vel -> cmd_vel, imitation/markers, and in run mode\n"
    "imitation/explanation (std_msgs/String: the cell and who taught it, docs/explain.md).\n"
    "Services (run): imitation/set_autonomy (std_srvs/SetBool), imitation/resume "
    "(std_srvs/Trigger).\n"
    "All parameters are listed in the README (section \"Teach and run\").\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace bayes_imitation;
  if (PrintUsageIfAsked(argc, argv, kUsage)) return 0;
  ros::init(argc, argv, "imitation_node", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, RequestStop);
  std::signal(SIGTERM, RequestStop);
  // Kept for the whole run: when the last NodeHandle dies roscpp shuts down,
  // and rosconsole with it (later errors would vanish).
  ros::NodeHandle private_node_handle("~");
  ImitationOptions options;
  std::unique_ptr<ImitationNode> node;
  try {
    options = ReadImitationOptions(private_node_handle);
    ROS_INFO_STREAM("imitation_node options:\n" << ToString(options));
    node = std::make_unique<ImitationNode>(options, ros::NodeHandle());
  } catch (const ParameterError& e) {
    ROS_FATAL("imitation_node: %s", e.what());
    return kBadParameterExit;
  } catch (const std::exception& e) {
    ROS_FATAL("imitation_node: %s", e.what());
    return 1;
  }
  ros::CallbackQueue* queue = ros::getGlobalCallbackQueue();
  while (ros::ok() && !g_stop_requested) {
    // Wakes at once when a message arrives; the timeout only bounds how long a stop request waits.
    queue->callAvailable(ros::WallDuration(0.05));
  }
  node->StopRobot();
  ros::WallDuration(0.1).sleep();  // let the zero command leave before the sockets close
  ROS_INFO("imitation_node: %lld records in %s", static_cast<long long>(node->records_written()),
           options.log_path.c_str());
  const bool learned = node->LearnOnExit();  // before ros::shutdown(), which also ends rosconsole
  ros::shutdown();
  return learned ? 0 : 1;
}
