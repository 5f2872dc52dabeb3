// Run mode of the real imitation_node (started as a child process against a
// small model written here): every scan is answered with a sample of its
// cell's Gaussians, the watchdog and invalid scans stop the robot, the
// operator takes over within one scan and is recorded, pause / resume work,
// and a missing or invalid model or parameter ends the node with an error.
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <vector>

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_srvs/SetBool.h>
#include <std_msgs/String.h>
#include <std_srvs/Trigger.h>
#include <visualization_msgs/MarkerArray.h>

#include "bayes_imitation/core/features/config_feature_model.h"
#include "bayes_imitation/core/learning/learn_from_source.h"
#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/core/features/paper_feature_model.h"
#include "bayes_imitation/core/io/scan_log.h"
#include "bayes_imitation/core/learning/welford.h"
#include "test/core/core_test_util.h"
#include "test/ros/imitation_test_util.h"
#include "rostest_main.h"

namespace bayes_imitation {
namespace {

using testing::NodeProcess;
using testing::PaperScan;
using testing::TempPath;
using testing::WaitFor;

constexpr double kRadPerDeg = M_PI / 180.0;
// The known model: cell 150 (nothing near) v ~ N(400, 50^2) mm/s,
// w ~ N(20, 10^2) deg/s from 200 samples; cell 75 (obstacle ahead at 250 mm)
// v = -100 mm/s, w = 30 deg/s with no spread.
constexpr double kFarTransMean = 400.0, kFarTransSd = 50.0;
constexpr double kFarRotMean = 20.0, kFarRotSd = 10.0;
constexpr double kNearTrans = -100.0, kNearRot = 30.0;

std::string WriteKnownModel() {
  Model model = Model::Named("paper");
  const int64_t n = 200;
  model.table.Mutable(150).translation_mm_s =
      Welford::FromMoments(n, kFarTransMean, n * kFarTransSd * kFarTransSd);
  model.table.Mutable(150).rotation_deg_s =
      Welford::FromMoments(n, kFarRotMean, n * kFarRotSd * kFarRotSd);
  model.table.Mutable(75).translation_mm_s = Welford::FromMoments(10, kNearTrans, 0.0);
  model.table.Mutable(75).rotation_deg_s = Welford::FromMoments(10, kNearRot, 0.0);
  const std::string path = TempPath("known.model");
  SaveModel(path, model);
  return path;
}

// A model with provenance, learned as the learn tool does from two logs
// written here. Session 1 (teach.log): cell 150 from 00:10 to 00:20, then
// after a pause cell 75 from 02:15 to 02:40 (segment 2, 8 samples). Session 2
// (fix.log): cell 75 at 00:00-00:01 (2 samples). Cell 75 keeps the known
// model's v = -100 mm/s, w = 30 deg/s.
std::string WriteTaughtModel() {
  Scan far;
  far.ranges_mm.fill(kMaxRangeMm);
  Scan front = far;
  front.ranges_mm[80] = 250.0;
  const auto& record = testing_util::MakeRecord;
  const std::string teach = TempPath("teach.log"), fix = TempPath("fix.log");
  {
    ScanLogWriter writer(teach);
    for (int i = 0; i <= 10; ++i) writer.Write(record(1 + i, 10.0 + i, far, 400, 20));
    for (int i = 0; i < 8; ++i) {
      writer.Write(record(100 + i, 135.0 + 25.0 * i / 7.0, front, kNearTrans, kNearRot));
    }
  }
  {
    ScanLogWriter writer(fix);
    writer.Write(record(1, 0.0, front, kNearTrans, kNearRot));
    writer.Write(record(2, 1.0, front, kNearTrans, kNearRot));
  }
  Model model = Model::Named("paper");
  model.has_provenance = true;
  const PaperFeatureModel paper;
  SegmentOptions options;
  options.gap_s = 30.0;  // learn --segment-gap 30: only the pause splits
  for (const std::string& log : {teach, fix}) {
    ScanLogReader reader(log);
    LearnSession(&reader, &model, options);
  }
  const std::string path = TempPath("taught.model");
  SaveModel(path, model);
  return path;
}

struct Command {
  double linear = 0.0;
  double angular = 0.0;
  ros::WallTime received;
};

class ImitationRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scan_pub_ = nh_.advertise<sensor_msgs::LaserScan>("scan", 100);
    teleop_pub_ = nh_.advertise<geometry_msgs::Twist>("teleop/cmd_vel", 10);
    cmd_sub_ = nh_.subscribe<geometry_msgs::Twist>(
        "cmd_vel", 1000,
        [this](const geometry_msgs::Twist::ConstPtr& msg) {
          std::lock_guard<std::mutex> lock(mutex_);
          commands_.push_back({msg->linear.x, msg->angular.z, ros::WallTime::now()});
        },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
    model_path_ = WriteKnownModel();
    log_path_ = TempPath("corrections.log");
  }

  // Starts the node in run mode with the known model and no acceleration
  // limit (so each command is the raw sample), plus `extra` parameters.
  void StartNode(const std::vector<std::string>& extra = {}) {
    static int instance = 0;
    std::vector<std::string> args = {"__name:=imitation_run_" + std::to_string(++instance),
                                     "_mode:=run",
                                     "_model:=" + model_path_,
                                     "_log:=" + log_path_,
                                     "_overwrite_log:=true",
                                     "_linear_accel:=0",
                                     "_linear_decel:=0",
                                     "_angular_accel:=0",
                                     "_angular_decel:=0",
                                     "_seed:=7"};
    args.insert(args.end(), extra.begin(), extra.end());
    node_ = std::make_unique<NodeProcess>(IMITATION_NODE_PATH, args, TempPath("node.out"));
    ASSERT_TRUE(WaitFor(
        [this] {
          return scan_pub_.getNumSubscribers() > 0 && teleop_pub_.getNumSubscribers() > 0 &&
                 cmd_sub_.getNumPublishers() > 0;
        },
        20.0))
        << "imitation_node never connected:\n"
        << node_->Output();
  }

  size_t CommandCount() {
    std::lock_guard<std::mutex> lock(mutex_);
    return commands_.size();
  }
  Command CommandAt(size_t i) {
    std::lock_guard<std::mutex> lock(mutex_);
    return commands_.at(i);
  }

  // Publishes a scan and waits for the command it causes.
  bool ScanAndWait(const sensor_msgs::LaserScan& scan, Command* command) {
    const size_t before = CommandCount();
    scan_pub_.publish(scan);
    if (!WaitFor([&] { return CommandCount() > before; }, 2.0)) return false;
    *command = CommandAt(before);
    return true;
  }

  ros::NodeHandle nh_;
  ros::Publisher scan_pub_;
  ros::Publisher teleop_pub_;
  ros::Subscriber cmd_sub_;
  std::mutex mutex_;
  std::vector<Command> commands_;
  std::string model_path_;
  std::string log_path_;
  std::unique_ptr<NodeProcess> node_;
};

TEST_F(ImitationRunTest, EveryScanGetsASampleOfItsCellsGaussians) {
  StartNode();
  Welford trans, rot;
  const int kScans = 400;
  for (int i = 0; i < kScans; ++i) {
    Command c;
    ASSERT_TRUE(ScanAndWait(PaperScan(false), &c)) << "no cmd_vel for scan " << i;
    trans.Add(1000.0 * c.linear);
    rot.Add(c.angular / kRadPerDeg);
  }
  // Means within 4 standard errors, deviations within 15 % (n = 400).
  EXPECT_NEAR(trans.mean(), kFarTransMean, 4.0 * kFarTransSd / std::sqrt(kScans));
  EXPECT_NEAR(rot.mean(), kFarRotMean, 4.0 * kFarRotSd / std::sqrt(kScans));
  EXPECT_NEAR(std::sqrt(trans.Variance()), kFarTransSd, 0.15 * kFarTransSd);
  EXPECT_NEAR(std::sqrt(rot.Variance()), kFarRotSd, 0.15 * kFarRotSd);

  // Cell 75 has no spread: each command is exactly its mean, in m/s and rad/s.
  for (int i = 0; i < 20; ++i) {
    Command c;
    ASSERT_TRUE(ScanAndWait(PaperScan(true), &c));
    EXPECT_NEAR(c.linear, kNearTrans / 1000.0, 1e-9);
    EXPECT_NEAR(c.angular, kNearRot * kRadPerDeg, 1e-9);
  }
  EXPECT_EQ(CommandCount(), static_cast<size_t>(kScans + 20)) << "one command per scan";
}

// A config model (docs/models.md): paper cell 150 (nothing near) taught
// 200 mm/s at (1.5 m, 0.5 m) heading east and 100 mm/s, 10 deg/s at
// (3.5 m, 0.5 m), 10 samples each without spread; the node drives by the
// odometry it receives on `odom`.
TEST_F(ImitationRunTest, AConfigModelDrivesByTheOdometry) {
  Model model = Model::Named("config");
  // pose bin 16 xb + 4 yb + hb: x 1500 -> xb 1, y 500 -> yb 0, east -> 0: 16; x 3500 -> 48.
  model.table.Mutable(128 * 150 + 16).translation_mm_s = Welford::FromMoments(10, 200.0, 0.0);
  model.table.Mutable(128 * 150 + 16).rotation_deg_s = Welford::FromMoments(10, 0.0, 0.0);
  model.table.Mutable(128 * 150 + 48).translation_mm_s = Welford::FromMoments(10, 100.0, 0.0);
  model.table.Mutable(128 * 150 + 48).rotation_deg_s = Welford::FromMoments(10, 10.0, 0.0);
  model_path_ = TempPath("config.model");
  SaveModel(model_path_, model);
  ros::Publisher odom_pub = nh_.advertise<nav_msgs::Odometry>("odom", 10);
  StartNode();
  ASSERT_TRUE(WaitFor([&] { return odom_pub.getNumSubscribers() > 0; }, 20.0)) << node_->Output();

  Command c;
  ASSERT_TRUE(ScanAndWait(PaperScan(false), &c));  // no odometry yet: no cell, stop
  EXPECT_EQ(c.linear, 0.0);
  EXPECT_EQ(c.angular, 0.0);

  const auto odom_at = [&](double x_m, double y_m) {
    nav_msgs::Odometry odom;
    odom.pose.pose.position.x = x_m;
    odom.pose.pose.position.y = y_m;
    odom.pose.pose.orientation.w = 1.0;  // heading east
    odom_pub.publish(odom);
    ros::WallDuration(0.2).sleep();  // the node sees it before the next scan
  };
  odom_at(1.5, 0.5);
  ASSERT_TRUE(ScanAndWait(PaperScan(false), &c));
  EXPECT_NEAR(c.linear, 0.2, 1e-9);
  EXPECT_NEAR(c.angular, 0.0, 1e-9);
  odom_at(3.5, 0.5);
  ASSERT_TRUE(ScanAndWait(PaperScan(false), &c));
  EXPECT_NEAR(c.linear, 0.1, 1e-9);
  EXPECT_NEAR(c.angular, 10.0 * kRadPerDeg, 1e-9);
}

TEST_F(ImitationRunTest, WatchdogStopsTheRobotWithinSixTenthsOfASecond) {
  StartNode({"_scan_timeout:=0.5"});
  Command c;
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(ScanAndWait(PaperScan(true), &c));
    ros::WallDuration(0.1).sleep();
  }
  ASSERT_NE(c.linear, 0.0);
  const size_t before = CommandCount();
  const ros::WallTime last_scan = ros::WallTime::now();
  scan_pub_.publish(PaperScan(true));
  ASSERT_TRUE(WaitFor(
      [&] {
        const size_t n = CommandCount();
        return n > before + 1 && CommandAt(n - 1).linear == 0.0 && CommandAt(n - 1).angular == 0.0;
      },
      2.0))
      << "no zero command after the scans stopped";
  const Command stop = CommandAt(CommandCount() - 1);
  const double delay = (stop.received - last_scan).toSec();
  EXPECT_LE(delay, 0.6);
  EXPECT_GE(delay, 0.5) << "stopped before the scan timeout: not the watchdog";
}

TEST_F(ImitationRunTest, InvalidScansStopTheRobotAndNeverKillTheNode) {
  StartNode();
  std::vector<sensor_msgs::LaserScan> bad;
  sensor_msgs::LaserScan nan_scan = PaperScan(false);
  nan_scan.ranges.assign(161, std::numeric_limits<float>::quiet_NaN());
  bad.push_back(nan_scan);
  sensor_msgs::LaserScan error_codes = PaperScan(false);  // URG error codes: below 20 mm
  error_codes.ranges.assign(161, 0.001f);
  bad.push_back(error_codes);
  sensor_msgs::LaserScan half_nan = PaperScan(false);  // 81 of 161 invalid
  for (int i = 0; i < 81; ++i) half_nan.ranges[i] = -std::numeric_limits<float>::infinity();
  bad.push_back(half_nan);
  sensor_msgs::LaserScan short_scan = PaperScan(false);
  short_scan.ranges.resize(10);
  bad.push_back(short_scan);
  sensor_msgs::LaserScan empty = PaperScan(false);
  empty.ranges.clear();
  bad.push_back(empty);
  sensor_msgs::LaserScan zero_increment = PaperScan(false);
  zero_increment.angle_increment = 0.0f;
  bad.push_back(zero_increment);
  sensor_msgs::LaserScan nan_geometry = PaperScan(false);
  nan_geometry.angle_min = std::numeric_limits<float>::quiet_NaN();
  bad.push_back(nan_geometry);

  for (size_t i = 0; i < bad.size(); ++i) {
    Command c;
    ASSERT_TRUE(ScanAndWait(PaperScan(true), &c)) << "node died before bad scan " << i;
    ASSERT_NE(c.linear, 0.0);
    ASSERT_TRUE(ScanAndWait(bad[i], &c)) << "no command for bad scan " << i;
    EXPECT_EQ(c.linear, 0.0) << "bad scan " << i;
    EXPECT_EQ(c.angular, 0.0) << "bad scan " << i;
  }
  // All +inf reads 3995 mm everywhere: a valid scan of cell 150 (the spec).
  sensor_msgs::LaserScan inf_scan = PaperScan(false);
  inf_scan.ranges.assign(161, std::numeric_limits<float>::infinity());
  Command c;
  ASSERT_TRUE(ScanAndWait(inf_scan, &c));
  EXPECT_NE(c.linear, 0.0);
  EXPECT_EQ(node_->WaitForExit(0.0), -1) << "node exited";
}

TEST_F(ImitationRunTest, OperatorTakesOverWithinOneScanAndIsRecorded) {
  StartNode({"_takeover_quiet_time:=1.0", "_velocity_source:=command"});
  Command c;
  ASSERT_TRUE(ScanAndWait(PaperScan(true), &c));
  EXPECT_NEAR(c.linear, kNearTrans / 1000.0, 1e-9) << "robot drives first";

  geometry_msgs::Twist op;
  op.linear.x = 0.123;
  op.angular.z = 0.2;
  const size_t before = CommandCount();
  teleop_pub_.publish(op);
  ASSERT_TRUE(WaitFor([&] { return CommandCount() > before; }, 2.0));
  EXPECT_DOUBLE_EQ(CommandAt(before).linear, 0.123) << "operator command forwarded";
  EXPECT_DOUBLE_EQ(CommandAt(before).angular, 0.2);

  // The very next scans belong to the operator: no robot command at all.
  const int kCorrections = 5;
  for (int i = 0; i < kCorrections; ++i) {
    scan_pub_.publish(PaperScan(true));
    ros::WallDuration(0.03).sleep();
  }
  ros::WallDuration(0.2).sleep();
  EXPECT_EQ(CommandCount(), before + 1) << "the robot drove during the takeover";

  // Those scans are correction data with the operator's velocities.
  ScanLogReader reader(log_path_);
  ScanLogRecord record;
  int records = 0;
  while (reader.Next(&record)) {
    ++records;
    EXPECT_NEAR(record.trans_mm_s, 123.0, 1e-6);
    EXPECT_NEAR(record.rot_deg_s, 0.2 / kRadPerDeg, 1e-6);
    EXPECT_NEAR(record.scan.ranges_mm[80], 250.0, 1.0);
  }
  EXPECT_EQ(records, kCorrections);

  // After the quiet time (1 s since the operator's command) the robot drives again.
  ros::WallDuration(1.0).sleep();
  ASSERT_TRUE(ScanAndWait(PaperScan(true), &c));
  EXPECT_NEAR(c.linear, kNearTrans / 1000.0, 1e-9);

  // The resume service ends a takeover at once.
  teleop_pub_.publish(op);
  ASSERT_TRUE(WaitFor([&] { return CommandAt(CommandCount() - 1).linear == 0.123; }, 2.0));
  std_srvs::Trigger resume;
  ASSERT_TRUE(ros::service::call("imitation/resume", resume));
  EXPECT_TRUE(resume.response.success);
  ASSERT_TRUE(ScanAndWait(PaperScan(true), &c));
  EXPECT_NEAR(c.linear, kNearTrans / 1000.0, 1e-9);
}

TEST_F(ImitationRunTest, PauseStopsAndResumeDrivesAgain) {
  StartNode();
  Command c;
  ASSERT_TRUE(ScanAndWait(PaperScan(true), &c));
  std_srvs::SetBool pause;
  pause.request.data = false;
  const size_t before = CommandCount();
  ASSERT_TRUE(ros::service::call("imitation/set_autonomy", pause));
  EXPECT_TRUE(pause.response.success);
  ASSERT_TRUE(WaitFor([&] { return CommandCount() > before; }, 2.0));
  EXPECT_EQ(CommandAt(before).linear, 0.0) << "pausing sends a stop";
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(ScanAndWait(PaperScan(true), &c));
    EXPECT_EQ(c.linear, 0.0);
    EXPECT_EQ(c.angular, 0.0);
  }
  std_srvs::SetBool resume;
  resume.request.data = true;
  ASSERT_TRUE(ros::service::call("imitation/set_autonomy", resume));
  ASSERT_TRUE(ScanAndWait(PaperScan(true), &c));
  EXPECT_NEAR(c.linear, kNearTrans / 1000.0, 1e-9);
}

// Run mode explains each decision on imitation/explanation (only when it
// changes) and in the rviz text: the cell and who taught it.
TEST_F(ImitationRunTest, PublishesWhoTaughtTheCurrentCell) {
  model_path_ = WriteTaughtModel();
  std::mutex mutex;
  std::vector<std::string> explanations;
  std::string marker_text;
  ros::Subscriber explanation_sub = nh_.subscribe<std_msgs::String>(
      "imitation/explanation", 10, [&](const std_msgs::String::ConstPtr& msg) {
        std::lock_guard<std::mutex> lock(mutex);
        explanations.push_back(msg->data);
      });
  ros::Subscriber marker_sub = nh_.subscribe<visualization_msgs::MarkerArray>(
      "imitation/markers", 10, [&](const visualization_msgs::MarkerArray::ConstPtr& msg) {
        std::lock_guard<std::mutex> lock(mutex);
        for (const auto& m : msg->markers) {
          if (m.ns == "cell_text") marker_text = m.text;
        }
      });
  StartNode();
  ASSERT_TRUE(WaitFor([&] { return explanation_sub.getNumPublishers() > 0; }, 10.0));
  const auto explanation_count = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return explanations.size();
  };
  const auto explanation_at = [&](size_t i) {
    std::lock_guard<std::mutex> lock(mutex);
    return explanations.at(i);
  };

  Command c;
  ASSERT_TRUE(ScanAndWait(PaperScan(false), &c));
  ASSERT_TRUE(WaitFor([&] { return explanation_count() >= 1; }, 2.0));
  EXPECT_EQ(explanation_at(0), "cell 150: taught by session 1.1 at 00:10-00:20 (100%)");
  ASSERT_TRUE(ScanAndWait(PaperScan(true), &c));
  EXPECT_NEAR(c.linear, kNearTrans / 1000.0, 1e-9);
  ASSERT_TRUE(WaitFor([&] { return explanation_count() >= 2; }, 2.0));
  EXPECT_EQ(explanation_at(1),
            "cell 75: taught by session 1.2 at 02:15-02:40 (80%), "
            "session 2 at 00:00-00:01 (20%)");
  // The same cell again: nothing new is sent.
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(ScanAndWait(PaperScan(true), &c));
  ros::WallDuration(0.3).sleep();
  EXPECT_EQ(explanation_count(), 2u);

  // The rviz text carries the same (markers go out once rviz listens).
  const auto text_has = [&](const std::string& needle) {
    std::lock_guard<std::mutex> lock(mutex);
    return marker_text.find(needle) != std::string::npos;
  };
  ASSERT_TRUE(WaitFor(
      [&] {
        scan_pub_.publish(PaperScan(true));
        return text_has("taught by session 1.2 at 02:15-02:40 (80%)");
      },
      5.0))
      << marker_text;
  node_->Signal(SIGINT);
  EXPECT_EQ(node_->WaitForExit(20.0), 0) << node_->Output();
}

// A model without provenance (as older learn tools wrote them) still runs;
// the explanation says who taught the cell is unknown.
TEST_F(ImitationRunTest, ExplanationOfAModelWithoutProvenance) {
  std::mutex mutex;
  std::string last;
  ros::Subscriber sub = nh_.subscribe<std_msgs::String>(
      "imitation/explanation", 10, [&](const std_msgs::String::ConstPtr& msg) {
        std::lock_guard<std::mutex> lock(mutex);
        last = msg->data;
      });
  StartNode();
  ASSERT_TRUE(WaitFor([&] { return sub.getNumPublishers() > 0; }, 10.0));
  Command c;
  ASSERT_TRUE(ScanAndWait(PaperScan(false), &c));
  EXPECT_TRUE(WaitFor(
      [&] {
        std::lock_guard<std::mutex> lock(mutex);
        return last == "cell 150: taught by: unknown (model without provenance)";
      },
      2.0))
      << last;
  node_->Signal(SIGINT);
  EXPECT_EQ(node_->WaitForExit(20.0), 0) << node_->Output();
}

TEST_F(ImitationRunTest, MissingModelExitsWithAClearError) {
  model_path_ = TempPath("no_such.model");
  NodeProcess node(IMITATION_NODE_PATH, {"__name:=imitation_missing", "_mode:=run",
                                         "_model:=" + model_path_, "_log:=" + log_path_},
                   TempPath("missing.out"));
  EXPECT_EQ(node.WaitForExit(20.0), 1);
  EXPECT_NE(node.Output().find(model_path_), std::string::npos) << node.Output();
}

TEST_F(ImitationRunTest, InvalidModelExitsNamingTheFile) {
  model_path_ = TempPath("garbage.model");
  std::ofstream(model_path_) << "format_version: 99\nthis is not a model\n";
  NodeProcess node(IMITATION_NODE_PATH, {"__name:=imitation_invalid", "_mode:=run",
                                         "_model:=" + model_path_, "_log:=" + log_path_},
                   TempPath("invalid.out"));
  EXPECT_EQ(node.WaitForExit(20.0), 1);
  EXPECT_NE(node.Output().find(model_path_), std::string::npos) << node.Output();
}

TEST_F(ImitationRunTest, BadParameterExitsNamingIt) {
  NodeProcess node(IMITATION_NODE_PATH, {"__name:=imitation_badparam", "_mode:=fly"},
                   TempPath("badparam.out"));
  EXPECT_EQ(node.WaitForExit(20.0), 2);
  EXPECT_NE(node.Output().find("/imitation_badparam/mode"), std::string::npos) << node.Output();
}

}  // namespace
}  // namespace bayes_imitation

int main(int argc, char** argv) {
  return bayes_imitation::testing::RunRostest(argc, argv, "imitation_run_test", 1, bayes_imitation::testing::RemoveTempFiles);
}
