// The `place` model in the ROS nodes as in the simulator (issue 17, items 1
// and 6): a model taught at test time by the teach tool (scenario 1, the
// odometry zero at the start, 2 % scale error, 1 deg/m drift), then sim_node
// with the same odometry and imitation_node in run mode: the robot drives and
// the place markers (namespace place, frame map) stand where the simulator's
// ground truth says the robot is. The node seeds the model's particle filter
// from ~seed: the same records replayed give the same commands and places.
// And learn mode with learn_on_exit writes a place model whose learned map is
// not empty and which loads back.
#include <signal.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <mutex>
#include <regex>
#include <string>
#include <vector>

#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/core/io/scan_log.h"
#include "bayes_imitation/ros/msg_conversion.h"
#include "test/ros/imitation_test_util.h"
#include "rostest_main.h"

namespace bayes_imitation {
namespace {

using testing::NodeProcess;
using testing::TempPath;
using testing::WaitFor;

constexpr double kRadToDeg = 180.0 / M_PI;
const std::vector<std::string> kOdometry = {"_odometry_origin:=start", "_odometry_scale_error:=2",
                                            "_odometry_drift:=1"};

struct StampedPose {
  double t = 0.0, x = 0.0, y = 0.0, theta_deg = 0.0;
};

double YawDeg(const geometry_msgs::Quaternion& q) {
  return kRadToDeg * std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

double AngleDiffDeg(double a, double b) { return std::remainder(a - b, 360.0); }

std::vector<std::string> Concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// Teaches scenario 1's place model with RosAria-style odometry (a short
// budget); `log` also writes the operator's records there.
std::string TeachPlaceModel(const std::string& log = "") {
  const std::string dir = TempPath("teach");
  const std::string command = std::string(TEACH_PATH) +
                              " --world scenario1 --out " + dir +
                              " --budgets 5 --feature-model place --odometry-origin start"
                              " --odometry-scale-error 2 --odometry-drift 1 --quiet" +
                              (log.empty() ? "" : " --log " + log) + " > " + TempPath("teach.out") + " 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return dir + "/model_5min.yaml";
}

// What the test hears: commands, the simulator's truth and odometry, and the
// place arrows (marker 0 of namespace place: points[0] the pose, points[1]
// the tip along its heading).
class Listener {
 public:
  explicit Listener(ros::NodeHandle& nh) {
    cmd_ = nh.subscribe<geometry_msgs::Twist>("cmd_vel", 1000, [this](const geometry_msgs::Twist::ConstPtr& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      max_linear_ = std::max(max_linear_, m->linear.x);
      ++commands_;
    });
    truth_ = nh.subscribe<nav_msgs::Odometry>("ground_truth", 1000, [this](const nav_msgs::Odometry::ConstPtr& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      truth_frame_ = m->header.frame_id;
      truths_.push_back(PoseOf(*m));
    });
    odom_ = nh.subscribe<nav_msgs::Odometry>("odom", 1000, [this](const nav_msgs::Odometry::ConstPtr& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      odoms_.push_back(PoseOf(*m));
    });
    markers_ = nh.subscribe<visualization_msgs::MarkerArray>(
        "imitation/markers", 1000, [this](const visualization_msgs::MarkerArray::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          for (const auto& marker : m->markers) {
            if (marker.ns != "place" || marker.id != 0 || marker.points.size() != 2) continue;
            place_frame_ = marker.header.frame_id;
            const auto& a = marker.points[0];
            const auto& b = marker.points[1];
            places_.push_back({marker.header.stamp.toSec(), a.x, a.y, kRadToDeg * std::atan2(b.y - a.y, b.x - a.x)});
          }
        });
  }

  static StampedPose PoseOf(const nav_msgs::Odometry& m) {
    return {m.header.stamp.toSec(), m.pose.pose.position.x, m.pose.pose.position.y, YawDeg(m.pose.pose.orientation)};
  }

  size_t places() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return places_.size();
  }

  mutable std::mutex mutex_;
  ros::Subscriber cmd_, truth_, odom_, markers_;
  double max_linear_ = 0.0;
  int commands_ = 0;
  std::string truth_frame_, place_frame_;
  std::vector<StampedPose> truths_, odoms_, places_;
};

// The truth with the stamp nearest t (the simulator stamps scan and truth alike).
const StampedPose* TruthAt(const std::vector<StampedPose>& truths, double t) {
  const StampedPose* best = nullptr;
  for (const StampedPose& p : truths) {
    if (!best || std::abs(p.t - t) < std::abs(best->t - t)) best = &p;
  }
  return best && std::abs(best->t - t) <= 0.06 ? best : nullptr;
}

TEST(ImitationPlaceTest, RunModeDrivesAndDrawsThePlaceWhereTheSimulatorSaysTheRobotIs) {
  const std::string model = TeachPlaceModel();
  ros::NodeHandle nh;
  Listener listener(nh);
  NodeProcess sim(SIM_NODE_PATH, Concat({"__name:=place_sim", "_world:=scenario1"}, kOdometry), TempPath("sim.out"));
  NodeProcess node(IMITATION_NODE_PATH,
                   {"__name:=place_imitation", "_mode:=run", "_model:=" + model, "_seed:=3",
                    "_log:=" + TempPath("corrections.log"), "_overwrite_log:=true"},
                   TempPath("node.out"));
  ASSERT_TRUE(WaitFor([&] { return listener.places() > 0; }, 40.0))
      << "no place marker\nsim_node:\n" << sim.Output() << "\nimitation_node:\n" << node.Output();
  // About 8 s of driving (scans at 10 Hz).
  ASSERT_TRUE(WaitFor([&] { return listener.places() >= 80; }, 20.0)) << node.Output();

  std::lock_guard<std::mutex> lock(listener.mutex_);
  EXPECT_EQ(listener.place_frame_, "map");
  EXPECT_EQ(listener.truth_frame_, "map");
  EXPECT_GT(listener.max_linear_, 0.05) << "never drove forward";
  ASSERT_FALSE(listener.truths_.empty());
  ASSERT_FALSE(listener.odoms_.empty());
  // RosAria-style: the odometry starts at zero while the truth is q0 (400, 1700) mm,
  // so a place in the world frame cannot be the odometry passed through.
  const StampedPose& first_truth = listener.truths_.front();
  const StampedPose& first_odom = listener.odoms_.front();
  EXPECT_NEAR(first_truth.x, 0.4, 0.05);
  EXPECT_NEAR(first_truth.y, 1.7, 0.05);
  EXPECT_LT(std::hypot(first_odom.x, first_odom.y), 0.05);
  const StampedPose& last_truth = listener.truths_.back();
  EXPECT_GT(std::hypot(last_truth.x - first_truth.x, last_truth.y - first_truth.y), 0.5) << "the robot hardly moved";

  // After the first 3 s (the filter settles): every arrow within 300 mm and
  // 20 deg of the truth at its stamp.
  const double settled = listener.places_.front().t + 3.0;
  std::vector<double> errors_mm;
  int within = 0, heading_within = 0;
  for (const StampedPose& place : listener.places_) {
    if (place.t < settled) continue;
    const StampedPose* truth = TruthAt(listener.truths_, place.t);
    if (!truth) continue;
    const double error_mm = 1000.0 * std::hypot(place.x - truth->x, place.y - truth->y);
    errors_mm.push_back(error_mm);
    within += error_mm <= 300.0;
    heading_within += std::abs(AngleDiffDeg(place.theta_deg, truth->theta_deg)) <= 20.0;
  }
  ASSERT_GE(errors_mm.size(), 30u) << "too few place markers matched a truth stamp";
  std::sort(errors_mm.begin(), errors_mm.end());
  RecordProperty("place_markers", static_cast<int>(errors_mm.size()));
  RecordProperty("place_error_median_mm", static_cast<int>(errors_mm[errors_mm.size() / 2]));
  RecordProperty("place_error_max_mm", static_cast<int>(errors_mm.back()));
  std::printf("place error after 3 s over %zu markers: median %.0f mm, max %.0f mm\n", errors_mm.size(),
              errors_mm[errors_mm.size() / 2], errors_mm.back());
  EXPECT_EQ(within, static_cast<int>(errors_mm.size())) << "max error " << errors_mm.back() << " mm";
  EXPECT_EQ(heading_within, static_cast<int>(errors_mm.size()));
}

TEST(ImitationPlaceTest, PlaceFrameParameterNamesTheMarkersFrame) {
  const std::string model = TeachPlaceModel();
  ros::NodeHandle nh;
  Listener listener(nh);
  NodeProcess sim(SIM_NODE_PATH, Concat({"__name:=place_frame_sim", "_world:=scenario1"}, kOdometry),
                  TempPath("sim_frame.out"));
  NodeProcess node(IMITATION_NODE_PATH,
                   {"__name:=place_frame_imitation", "_mode:=run", "_model:=" + model, "_place_frame:=odom",
                    "_log:=" + TempPath("corrections_frame.log"), "_overwrite_log:=true"},
                   TempPath("node_frame.out"));
  ASSERT_TRUE(WaitFor([&] { return listener.places() > 0; }, 40.0)) << node.Output();
  std::lock_guard<std::mutex> lock(listener.mutex_);
  EXPECT_EQ(listener.place_frame_, "odom");
}

TEST(ImitationPlaceTest, LearnOnExitWritesAPlaceModelWithALearnedMap) {
  ros::NodeHandle nh;
  Listener listener(nh);
  ros::Publisher teleop = nh.advertise<geometry_msgs::Twist>("teleop/cmd_vel", 10);
  const std::string model_path = TempPath("learned_place.model");
  NodeProcess sim(SIM_NODE_PATH, Concat({"__name:=place_learn_sim", "_world:=scenario1"}, kOdometry),
                  TempPath("sim_learn.out"));
  NodeProcess node(IMITATION_NODE_PATH,
                   {"__name:=place_learn_imitation", "_mode:=learn", "_feature_model:=place",
                    "_learn_on_exit:=true", "_model:=" + model_path, "_log:=" + TempPath("learn.log"),
                    "_overwrite_log:=true"},
                   TempPath("node_learn.out"));
  ASSERT_TRUE(WaitFor([&] { return teleop.getNumSubscribers() > 0; }, 40.0)) << node.Output();
  // The operator drives down from q0 (scenario 1 faces -90 deg there) for 3 s.
  geometry_msgs::Twist forward;
  forward.linear.x = 0.25;
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(3.0);
  while (ros::WallTime::now() < until) {
    teleop.publish(forward);
    ros::WallDuration(0.1).sleep();
  }
  teleop.publish(geometry_msgs::Twist());
  ros::WallDuration(0.3).sleep();
  node.Signal(SIGINT);
  ASSERT_EQ(node.WaitForExit(30.0), 0) << node.Output();
  {
    std::lock_guard<std::mutex> lock(listener.mutex_);
    ASSERT_FALSE(listener.truths_.empty());
    EXPECT_GT(std::hypot(listener.truths_.back().x - listener.truths_.front().x,
                         listener.truths_.back().y - listener.truths_.front().y),
              0.3)
        << "the operator's commands did not move the robot";
  }

  const Model model = LoadModel(model_path);
  EXPECT_EQ(model.features().Name(), "place");
  EXPECT_GT(model.table.SeenCells(), 0);
  // The learned map (docs/models.md, place): occupied grid cells and nodes.
  const std::string learned = model.features().LearnedText();
  std::smatch occupied, nodes;
  ASSERT_TRUE(std::regex_search(learned, occupied, std::regex("occupied (\\d+)"))) << learned.substr(0, 400);
  ASSERT_TRUE(std::regex_search(learned, nodes, std::regex("nodes (\\d+)"))) << learned.substr(0, 400);
  EXPECT_GT(std::stoi(occupied[1]), 20) << "the laser saw walls for 3 s";
  EXPECT_GT(std::stoi(nodes[1]), 0);
  // The node's model has no world anchor: ROS learning does not know the world.
  EXPECT_NE(learned.find("anchor none"), std::string::npos);
  // Written again from the loaded model: the same learned text (it loads back whole).
  const std::string again = TempPath("learned_place_again.model");
  SaveModel(again, model);
  EXPECT_EQ(LoadModel(again).features().LearnedText(), learned);
}

// What the node answered to a replay: each command and each place arrow.
struct Replay {
  std::vector<std::pair<double, double>> commands;  // linear, angular
  std::vector<std::pair<double, double>> places;    // x, y
};

// Feeds the node the first `count` records of a log one by one (odometry,
// then the scan, then waits for its command), so its input does not depend on
// timing; returns what it answered.
Replay ReplayLog(const std::string& model, const std::string& log, int seed, int count) {
  ros::NodeHandle nh;
  ros::Publisher scan_pub = nh.advertise<sensor_msgs::LaserScan>("scan", 100);
  ros::Publisher odom_pub = nh.advertise<nav_msgs::Odometry>("odom", 100);
  std::mutex mutex;
  Replay replay;
  ros::Subscriber cmd = nh.subscribe<geometry_msgs::Twist>("cmd_vel", 100, [&](const geometry_msgs::Twist::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex);
    replay.commands.emplace_back(m->linear.x, m->angular.z);
  });
  ros::Subscriber markers = nh.subscribe<visualization_msgs::MarkerArray>(
      "imitation/markers", 100, [&](const visualization_msgs::MarkerArray::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex);
        for (const auto& marker : m->markers) {
          if (marker.ns == "place" && marker.id == 0 && !marker.points.empty()) {
            replay.places.emplace_back(marker.points[0].x, marker.points[0].y);
          }
        }
      });
  const std::string name = "place_replay_" + std::to_string(seed) + "_" + std::to_string(ros::WallTime::now().nsec);
  NodeProcess node(IMITATION_NODE_PATH,
                   {"__name:=" + name, "_mode:=run", "_model:=" + model, "_seed:=" + std::to_string(seed),
                    "_scan_timeout:=30", "_log:=" + TempPath(name + ".log"), "_overwrite_log:=true",
                    // No ramps: the limiter ramps over the time between scans, which is the
                    // test's timing, not the node's decisions.
                    "_linear_accel:=0", "_linear_decel:=0", "_angular_accel:=0", "_angular_decel:=0"},
                   TempPath(name + ".out"));
  EXPECT_TRUE(WaitFor([&] { return scan_pub.getNumSubscribers() > 0 && odom_pub.getNumSubscribers() > 0 &&
                                   cmd.getNumPublishers() > 0 && markers.getNumPublishers() > 0; },
                      30.0))
      << node.Output();
  ros::WallDuration(0.5).sleep();  // the connections settle both ways
  ScanLogReader reader(log);
  ScanLogRecord record;
  for (int i = 0; i < count && reader.Next(&record); ++i) {
    const ros::Time stamp(1000.0 + record.time_s);
    odom_pub.publish(OdometryFromPose(record.robot_global, Velocities{record.trans_mm_s, record.rot_deg_s}, stamp,
                                      "odom", "base_link"));
    ros::WallDuration(0.03).sleep();
    const size_t before = [&] {
      std::lock_guard<std::mutex> lock(mutex);
      return replay.commands.size();
    }();
    scan_pub.publish(LaserScanFromScan(record.scan, stamp, "laser", 20.0, 4000.0, 10.0));
    EXPECT_TRUE(WaitFor([&] {
      std::lock_guard<std::mutex> lock(mutex);
      return replay.commands.size() > before;
    }, 5.0)) << "no command for record " << i << "\n" << node.Output();
  }
  ros::WallDuration(0.2).sleep();  // the last markers
  std::lock_guard<std::mutex> lock(mutex);
  Replay answered = replay;  // without the stop the node sends on exit
  node.Signal(SIGINT);
  EXPECT_EQ(node.WaitForExit(20.0), 0) << node.Output();
  return answered;
}

TEST(ImitationPlaceTest, SameSeedSameDecisionsAndPlacesOtherSeedOtherPlaces) {
  const std::string log = TempPath("teach.log");
  const std::string model = TeachPlaceModel(log);
  constexpr int kRecords = 30;
  const Replay a = ReplayLog(model, log, 5, kRecords);
  const Replay b = ReplayLog(model, log, 5, kRecords);
  const Replay c = ReplayLog(model, log, 6, kRecords);
  ASSERT_EQ(a.commands.size(), static_cast<size_t>(kRecords));
  ASSERT_GE(a.places.size(), static_cast<size_t>(kRecords / 2));
  EXPECT_EQ(a.commands, b.commands);
  EXPECT_EQ(a.places, b.places);
  // Another seed: the particle filter draws other particles, so its mean differs.
  ASSERT_EQ(c.places.size(), a.places.size());
  EXPECT_NE(c.places, a.places);
}

}  // namespace
}  // namespace bayes_imitation

int main(int argc, char** argv) {
  return bayes_imitation::testing::RunRostest(argc, argv, "imitation_place_test", 1,
                                              bayes_imitation::testing::RemoveTempFiles);
}
