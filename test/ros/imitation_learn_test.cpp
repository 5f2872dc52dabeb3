// Learn mode of the real imitation_node (a child process): operator commands
// are forwarded, N scans give N log records with the odometry's (or the
// commanded) velocities, SIGINT loses no record and leaves a well-formed
// file, and learn_on_exit writes the model of exactly those records.
#include <atomic>
#include <cmath>
#include <mutex>
#include <thread>
#include <vector>

#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <visualization_msgs/MarkerArray.h>

#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/core/io/scan_log.h"
#include "test/ros/imitation_test_util.h"
#include "rostest_main.h"

namespace bayes_imitation {
namespace {

using testing::NodeProcess;
using testing::PaperScan;
using testing::TempPath;
using testing::WaitFor;

constexpr double kRadPerDeg = M_PI / 180.0;

class ImitationLearnTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scan_pub_ = nh_.advertise<sensor_msgs::LaserScan>("scan", 1000);
    teleop_pub_ = nh_.advertise<geometry_msgs::Twist>("teleop/cmd_vel", 10);
    odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 10);
    cmd_sub_ = nh_.subscribe<geometry_msgs::Twist>(
        "cmd_vel", 100, [this](const geometry_msgs::Twist::ConstPtr& msg) {
          std::lock_guard<std::mutex> lock(mutex_);
          commands_.push_back(*msg);
        });
    // One marker array per handled scan: the acknowledgement of each scan.
    marker_sub_ = nh_.subscribe<visualization_msgs::MarkerArray>(
        "imitation/markers", 1000,
        [this](const visualization_msgs::MarkerArray::ConstPtr&) { ++scans_handled_; });
    log_path_ = TempPath("learn.log");
    model_path_ = TempPath("learn.model");
    std::remove(model_path_.c_str());
  }

  void StartNode(const std::vector<std::string>& extra) {
    static int instance = 0;
    std::vector<std::string> args = {"__name:=imitation_learn_" + std::to_string(++instance),
                                     "_mode:=learn", "_log:=" + log_path_,
                                     "_overwrite_log:=true"};
    args.insert(args.end(), extra.begin(), extra.end());
    node_ = std::make_unique<NodeProcess>(IMITATION_NODE_PATH, args, TempPath("learn.out"));
    ASSERT_TRUE(WaitFor(
        [this] {
          return scan_pub_.getNumSubscribers() > 0 && teleop_pub_.getNumSubscribers() > 0 &&
                 odom_pub_.getNumSubscribers() > 0 && cmd_sub_.getNumPublishers() > 0 &&
                 marker_sub_.getNumPublishers() > 0;
        },
        20.0))
        << node_->Output();
  }

  // Publishes odometry moving at (v m/s, w rad/s) and gives the node time to see it.
  void PublishOdometry(double v, double w) {
    nav_msgs::Odometry odom;
    odom.header.frame_id = "odom";
    odom.child_frame_id = "base_link";
    odom.pose.pose.position.x = 1.5;
    odom.pose.pose.position.y = -0.25;
    odom.pose.pose.orientation.z = std::sin(M_PI / 4.0);  // yaw 90 deg
    odom.pose.pose.orientation.w = std::cos(M_PI / 4.0);
    odom.twist.twist.linear.x = v;
    odom.twist.twist.angular.z = w;
    odom_pub_.publish(odom);
    ros::WallDuration(0.3).sleep();
  }

  // Publishes `count` scans, each after the previous one was handled.
  void PublishScansAcked(int count, bool obstacle_ahead) {
    for (int i = 0; i < count; ++i) {
      const int before = scans_handled_;
      scan_pub_.publish(PaperScan(obstacle_ahead));
      ASSERT_TRUE(WaitFor([&] { return scans_handled_ > before; }, 2.0)) << "scan " << i;
    }
  }

  size_t CommandCount() {
    std::lock_guard<std::mutex> lock(mutex_);
    return commands_.size();
  }

  std::vector<ScanLogRecord> ReadLog() {
    std::vector<ScanLogRecord> records;
    ScanLogReader reader(log_path_);  // throws on any malformed record
    ScanLogRecord record;
    while (reader.Next(&record)) records.push_back(record);
    return records;
  }

  ros::NodeHandle nh_;
  ros::Publisher scan_pub_, teleop_pub_, odom_pub_;
  ros::Subscriber cmd_sub_, marker_sub_;
  std::mutex mutex_;
  std::vector<geometry_msgs::Twist> commands_;
  std::atomic<int> scans_handled_{0};
  std::string log_path_, model_path_;
  std::unique_ptr<NodeProcess> node_;
};

TEST_F(ImitationLearnTest, RecordsEveryScanWithTheOdometryVelocitiesAndLearnsOnExit) {
  StartNode({"_learn_on_exit:=true", "_model:=" + model_path_, "_feature_model:=paper"});
  // The operator's command goes through to the base.
  geometry_msgs::Twist op;
  op.linear.x = 0.3;
  op.angular.z = -0.1;
  teleop_pub_.publish(op);
  ASSERT_TRUE(WaitFor([&] { return CommandCount() > 0; }, 2.0));
  geometry_msgs::Twist forwarded;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    forwarded = commands_.at(0);
  }
  EXPECT_DOUBLE_EQ(forwarded.linear.x, 0.3);
  EXPECT_DOUBLE_EQ(forwarded.angular.z, -0.1);

  PublishOdometry(0.25, 0.5);
  PublishScansAcked(30, false);  // cell 150
  PublishOdometry(-0.1, 0.0);
  PublishScansAcked(20, true);  // cell 75

  node_->Signal(SIGINT);
  ASSERT_EQ(node_->WaitForExit(20.0), 0) << node_->Output();

  const std::vector<ScanLogRecord> records = ReadLog();
  ASSERT_EQ(records.size(), 50u);
  for (size_t i = 0; i < records.size(); ++i) {
    const bool first = i < 30;
    EXPECT_EQ(records[i].scan_id, static_cast<int64_t>(i + 1));
    EXPECT_NEAR(records[i].trans_mm_s, first ? 250.0 : -100.0, 1e-6) << i;
    EXPECT_NEAR(records[i].rot_deg_s, first ? 0.5 / kRadPerDeg : 0.0, 1e-6) << i;
    EXPECT_NEAR(records[i].robot_global.x_mm, 1500.0, 1e-6);
    EXPECT_NEAR(records[i].robot_global.y_mm, -250.0, 1e-6);
    EXPECT_NEAR(records[i].robot_global.theta_deg, 90.0, 1e-6);
    if (i > 0) {
      EXPECT_GE(records[i].time_s, records[i - 1].time_s);
    }
  }
  EXPECT_EQ(records[0].time_s, 0.0) << "time is seconds since the start of the log";

  // learn_on_exit: cell 150 holds the 30 first records, cell 75 the 20 others.
  const Model model = LoadModel(model_path_);
  EXPECT_EQ(model.table.SeenCells(), 2);
  EXPECT_EQ(model.table.At(150).translation_mm_s.n(), 30);
  EXPECT_NEAR(model.table.At(150).translation_mm_s.mean(), 250.0, 1e-9);
  EXPECT_NEAR(model.table.At(150).translation_mm_s.Variance(), 0.0, 1e-9);
  EXPECT_NEAR(model.table.At(150).rotation_deg_s.mean(), 0.5 / kRadPerDeg, 1e-9);
  EXPECT_EQ(model.table.At(75).translation_mm_s.n(), 20);
  EXPECT_NEAR(model.table.At(75).translation_mm_s.mean(), -100.0, 1e-9);
  ASSERT_EQ(model.inputs.size(), 1u);
  EXPECT_EQ(model.inputs[0].records, 50);
  // With provenance, as the learn tool writes it: one session, one segment
  // (the scans came without a pause), so explain and unlearn work on it.
  EXPECT_TRUE(model.has_provenance);
  EXPECT_EQ(model.inputs[0].session, 1);
  EXPECT_EQ(model.inputs[0].segments.size(), 1u);
  EXPECT_EQ(model.contributions.size(), 2u);  // cells 75 and 150
}

TEST_F(ImitationLearnTest, CommandedVelocitiesWhenAskedFor) {
  StartNode({"_velocity_source:=command"});
  PublishOdometry(0.9, 0.9);  // must be ignored
  geometry_msgs::Twist op;
  op.linear.x = 0.2;
  op.angular.z = 0.4;
  teleop_pub_.publish(op);
  ASSERT_TRUE(WaitFor([&] { return CommandCount() > 0; }, 2.0));
  PublishScansAcked(10, false);
  node_->Signal(SIGINT);
  ASSERT_EQ(node_->WaitForExit(20.0), 0) << node_->Output();
  const std::vector<ScanLogRecord> records = ReadLog();
  ASSERT_EQ(records.size(), 10u);
  for (const ScanLogRecord& r : records) {
    EXPECT_NEAR(r.trans_mm_s, 200.0, 1e-6);
    EXPECT_NEAR(r.rot_deg_s, 0.4 / kRadPerDeg, 1e-6);
  }
}

TEST_F(ImitationLearnTest, SigintWhileScansStreamLosesNoHandledScan) {
  StartNode({});
  PublishOdometry(0.1, 0.0);
  // Stream at about 200 Hz and interrupt the node in the middle of it.
  std::atomic<int> published{0};
  std::atomic<bool> stop{false};
  std::thread streamer([&] {
    while (!stop) {
      scan_pub_.publish(PaperScan(false));
      ++published;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  });
  ASSERT_TRUE(WaitFor([&] { return scans_handled_ >= 100; }, 10.0));
  node_->Signal(SIGINT);
  const int exit_code = node_->WaitForExit(20.0);
  stop = true;
  streamer.join();
  ASSERT_EQ(exit_code, 0) << node_->Output();
  ros::WallDuration(0.2).sleep();  // the last acknowledgements in flight

  // Every scan the node acknowledged is in the file, and the file reads cleanly.
  const std::vector<ScanLogRecord> records = ReadLog();
  EXPECT_GE(static_cast<int>(records.size()), scans_handled_.load());
  EXPECT_LE(static_cast<int>(records.size()), published.load());
  for (size_t i = 0; i < records.size(); ++i) {
    EXPECT_EQ(records[i].scan_id, static_cast<int64_t>(i + 1));
  }
}

TEST_F(ImitationLearnTest, LearnsTheFeatureModelItIsGiven) {
  // mixture (docs/models.md): cell 3 P + rb(taught rotation).
  StartNode({"_learn_on_exit:=true", "_model:=" + model_path_, "_feature_model:=mixture"});
  PublishOdometry(0.25, 0.5);  // 0.5 rad/s = 28.6 deg/s > 5: component 2 (left)
  PublishScansAcked(30, false);  // paper cell 150
  PublishOdometry(-0.1, 0.0);  // component 1 (straight)
  PublishScansAcked(20, true);  // paper cell 75
  node_->Signal(SIGINT);
  ASSERT_EQ(node_->WaitForExit(20.0), 0) << node_->Output();
  const Model model = LoadModel(model_path_);
  EXPECT_EQ(model.feature_model_name(), "mixture");
  EXPECT_EQ(model.table.CellCount(), 540);
  EXPECT_EQ(model.table.SeenCells(), 2);
  EXPECT_EQ(model.table.At(3 * 150 + 2).translation_mm_s.n(), 30);
  EXPECT_EQ(model.table.At(3 * 75 + 1).translation_mm_s.n(), 20);
}

TEST_F(ImitationLearnTest, UnknownFeatureModelExitsNamingTheParameter) {
  NodeProcess node(IMITATION_NODE_PATH,
                   {"__name:=imitation_learn_badmodel", "_mode:=learn", "_log:=" + log_path_,
                    "_overwrite_log:=true", "_feature_model:=fancy"},
                   TempPath("badmodel.out"));
  EXPECT_EQ(node.WaitForExit(20.0), 2);
  EXPECT_NE(node.Output().find("/imitation_learn_badmodel/feature_model: unknown model 'fancy'"),
            std::string::npos)
      << node.Output();
}

TEST_F(ImitationLearnTest, AnExistingLogIsNeverOverwrittenUnlessAsked) {
  std::ofstream(log_path_) << "# an earlier session\n";
  NodeProcess node(IMITATION_NODE_PATH,
                   {"__name:=imitation_learn_existing", "_mode:=learn", "_log:=" + log_path_},
                   TempPath("existing.out"));
  EXPECT_EQ(node.WaitForExit(20.0), 1);
  EXPECT_NE(node.Output().find(log_path_ + ": log exists"), std::string::npos) << node.Output();
  std::ifstream in(log_path_);
  std::string first_line;
  std::getline(in, first_line);
  EXPECT_EQ(first_line, "# an earlier session");
}

}  // namespace
}  // namespace bayes_imitation

int main(int argc, char** argv) {
  return bayes_imitation::testing::RunRostest(argc, argv, "imitation_learn_test", 1, bayes_imitation::testing::RemoveTempFiles);
}
