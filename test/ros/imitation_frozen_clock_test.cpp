// The scan watchdog under simulated time (issue 15, item 4): with
// use_sim_time true a stalled simulator freezes /clock, so staleness measured
// on ROS time never grows. The watchdog must also measure it on a steady
// clock: the robot stops within 0.5 s of the last scan (+ one watchdog period)
// although ROS time stands still, and drives again once the simulator goes on.
#include <signal.h>

#include <mutex>
#include <vector>

#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>

#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/core/features/paper_feature_model.h"
#include "bayes_imitation/core/learning/welford.h"
#include "test/ros/imitation_test_util.h"
#include "rostest_main.h"

namespace bayes_imitation {
namespace {

using testing::NodeProcess;
using testing::TempPath;
using testing::WaitFor;

constexpr double kRotDegS = 20.0;  // every cell: turn on the spot, never bump

std::string WriteTurningModel() {
  Model model = Model::Named("paper");
  for (int cell = 0; cell < PaperFeatureModel::kCells; ++cell) {
    model.table.Mutable(cell).translation_mm_s = Welford::FromMoments(10, 0.0, 0.0);
    model.table.Mutable(cell).rotation_deg_s = Welford::FromMoments(10, kRotDegS, 0.0);
  }
  const std::string path = TempPath("turning.model");
  SaveModel(path, model);
  return path;
}

struct Command {
  double angular = 0.0;
  ros::WallTime received;
};

TEST(ImitationFrozenClockTest, WatchdogStopsTheRobotWhenTheSimulatorAndItsClockFreeze) {
  ros::NodeHandle nh;
  std::mutex mutex;
  std::vector<Command> commands;
  ros::WallTime last_scan;
  ros::Subscriber cmd_sub = nh.subscribe<geometry_msgs::Twist>(
      "cmd_vel", 1000,
      [&](const geometry_msgs::Twist::ConstPtr& msg) {
        std::lock_guard<std::mutex> lock(mutex);
        commands.push_back({msg->angular.z, ros::WallTime::now()});
      },
      ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  ros::Subscriber scan_sub = nh.subscribe<sensor_msgs::LaserScan>(
      "scan", 100, [&](const sensor_msgs::LaserScan::ConstPtr&) {
        std::lock_guard<std::mutex> lock(mutex);
        last_scan = ros::WallTime::now();
      });
  const auto last_command = [&]() {
    std::lock_guard<std::mutex> lock(mutex);
    return commands.empty() ? Command{} : commands.back();
  };

  NodeProcess sim(SIM_NODE_PATH, {"__name:=frozen_clock_sim", "_world:=box"}, TempPath("sim.out"));
  NodeProcess node(IMITATION_NODE_PATH,
                   {"__name:=frozen_clock_imitation", "_mode:=run", "_model:=" + WriteTurningModel(),
                    "_log:=" + TempPath("corrections.log"), "_overwrite_log:=true",
                    "_scan_timeout:=0.5", "_publish_markers:=false"},
                   TempPath("node.out"));
  ASSERT_TRUE(WaitFor([&] { return last_command().angular > 0.0; }, 40.0))
      << "the robot never turned\nsim_node:\n" << sim.Output() << "\nimitation_node:\n" << node.Output();
  ros::WallDuration(1.0).sleep();  // driving steadily
  ASSERT_GT(last_command().angular, 0.0);

  sim.Signal(SIGSTOP);  // no scan, no /clock from now on
  const ros::WallTime frozen = ros::WallTime::now();
  const bool stopped = WaitFor(
      [&] {
        const Command c = last_command();
        return c.received > frozen && c.angular == 0.0;
      },
      3.0);
  const Command stop = last_command();
  ros::WallTime scan_before_freeze;
  {
    std::lock_guard<std::mutex> lock(mutex);
    scan_before_freeze = last_scan;
  }
  sim.Signal(SIGCONT);
  ASSERT_TRUE(stopped) << "no zero command within 3 s of freezing the simulator and its clock\n"
                       << node.Output();
  const double after_last_scan = (stop.received - scan_before_freeze).toSec();
  // The figures go into the JUnit XML (test_results/.../rosunit-imitation_frozen_clock_test.xml).
  RecordProperty("stop_after_last_scan_ms", static_cast<int>(1000.0 * after_last_scan));
  RecordProperty("stop_after_sigstop_ms", static_cast<int>(1000.0 * (stop.received - frozen).toSec()));
  EXPECT_GE(after_last_scan, 0.5) << "stopped before the scan timeout: not the watchdog";
  // 0.5 s timeout + one 20 Hz watchdog period + delivery.
  EXPECT_LE(after_last_scan, 0.6);

  // The simulator goes on: the robot drives again.
  EXPECT_TRUE(WaitFor([&] { return last_command().angular > 0.0; }, 10.0))
      << "the robot did not drive again after the simulator resumed";
}

}  // namespace
}  // namespace bayes_imitation

int main(int argc, char** argv) {
  return bayes_imitation::testing::RunRostest(argc, argv, "imitation_frozen_clock_test", 1, bayes_imitation::testing::RemoveTempFiles);
}
