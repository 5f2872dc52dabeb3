#include "src/tools/bag_record_source.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/exceptions.h>
#include <ros/time.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/utils.h>

#include "bayes_imitation/core/io/scan_log.h"

#include "bayes_imitation/ros/msg_conversion.h"

namespace bayes_imitation {
namespace {

constexpr char kLaserScanType[] = "sensor_msgs/LaserScan";
constexpr char kOdometryType[] = "nav_msgs/Odometry";
constexpr char kTwistType[] = "geometry_msgs/Twist";
constexpr char kTwistStampedType[] = "geometry_msgs/TwistStamped";

// Bags store topics with their leading slash; accept "scan" for "/scan".
std::string Absolute(const std::string& topic) {
  return !topic.empty() && topic[0] == '/' ? topic : "/" + topic;
}

// The message type on `topic`; throws when it has none or several.
std::string TopicType(const rosbag::Bag& bag, const std::string& path, const std::string& topic) {
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  std::string type;
  for (const rosbag::ConnectionInfo* connection : view.getConnections()) {
    if (!type.empty() && connection->datatype != type) {
      throw BagRecordSourceError(path + ": topic " + topic + ": mixed message types " + type +
                                 " and " + connection->datatype);
    }
    type = connection->datatype;
  }
  if (type.empty() || view.size() == 0) {
    throw BagRecordSourceError(path + ": topic " + topic + ": no messages in the bag");
  }
  return type;
}

}  // namespace

BagRecordSource::BagRecordSource(const BagRecordSourceOptions& options) : options_(options) {
  options_.scan_topic = Absolute(options_.scan_topic);
  options_.velocity_topic = Absolute(options_.velocity_topic);
  std::error_code error;
  bytes_ = std::filesystem::file_size(options_.path, error);
  if (error) {
    throw BagRecordSourceError(options_.path + ": cannot read the bag: " + error.message());
  }
  if (!ros::Time::isValid()) ros::Time::init();
  try {
    bag_.open(options_.path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw BagRecordSourceError(options_.path + ": not a readable bag: " + e.what());
  }
  const std::string scan_type = TopicType(bag_, options_.path, options_.scan_topic);
  if (scan_type != kLaserScanType) {
    throw BagRecordSourceError(options_.path + ": topic " + options_.scan_topic + ": " +
                               scan_type + " is not " + kLaserScanType);
  }
  const std::string velocity_type = TopicType(bag_, options_.path, options_.velocity_topic);
  if (velocity_type != kOdometryType && velocity_type != kTwistType &&
      velocity_type != kTwistStampedType) {
    throw BagRecordSourceError(options_.path + ": topic " + options_.velocity_topic + ": " +
                               velocity_type + " is none of " + kOdometryType + ", " +
                               kTwistType + ", " + kTwistStampedType);
  }
  view_ = std::make_unique<rosbag::View>(
      bag_, rosbag::TopicQuery({options_.scan_topic, options_.velocity_topic}));
  next_ = view_->begin();
}

BagRecordSource::~BagRecordSource() = default;

bool BagRecordSource::Next(ScanLogRecord* record) {
  for (; next_ != view_->end(); ++next_) {
    const rosbag::MessageInstance& message = *next_;
    if (message.getTopic() == options_.velocity_topic) {
      if (const auto odom = message.instantiate<nav_msgs::Odometry>()) {
        velocity_ = odom->twist.twist;
        const auto& q = odom->pose.pose.orientation;
        pose_.x_mm = 1000.0 * odom->pose.pose.position.x;
        pose_.y_mm = 1000.0 * odom->pose.pose.position.y;
        pose_.theta_deg = 180.0 / M_PI * tf2::getYaw(tf2::Quaternion(q.x, q.y, q.z, q.w));
      } else if (const auto twist = message.instantiate<geometry_msgs::Twist>()) {
        velocity_ = *twist;
      } else if (const auto stamped = message.instantiate<geometry_msgs::TwistStamped>()) {
        velocity_ = stamped->twist;
      }
      continue;
    }
    const auto scan = message.instantiate<sensor_msgs::LaserScan>();
    if (!scan) continue;
    const double stamp_s =
        scan->header.stamp.isZero() ? message.getTime().toSec() : scan->header.stamp.toSec();
    if (!velocity_) {
      std::ostringstream text;
      text.precision(17);
      text << options_.path << ": scan at " << message.getTime().toSec() << " s: no message on "
           << options_.velocity_topic << " before it";
      bad_record_messages_.push_back(text.str());
      ++bad_records_skipped_;
      continue;
    }
    double trans_mm_s = 0.0, rot_deg_s = 0.0;
    TwistToMmDeg(*velocity_, &trans_mm_s, &rot_deg_s);
    const std::string problem = VelocityProblem(trans_mm_s, rot_deg_s);
    if (!problem.empty()) {  // a bad record, as in a scan log
      std::ostringstream text;
      text.precision(17);
      text << options_.path << ": scan at " << message.getTime().toSec() << " s: "
           << options_.velocity_topic << ": " << problem;
      bad_record_messages_.push_back(text.str());
      ++bad_records_skipped_;
      continue;
    }
    if (!first_scan_time_s_) first_scan_time_s_ = stamp_s;
    *record = ScanLogRecord();
    record->scan_id = records_read_ + 1;
    record->time_s = stamp_s - *first_scan_time_s_;
    record->trans_mm_s = trans_mm_s;
    record->rot_deg_s = rot_deg_s;
    record->robot_global = pose_;
    record->scan = ScanFromLaserScan(*scan);
    record->scan.time_s = record->time_s;
    ++records_read_;
    ++next_;
    return true;
  }
  return false;
}

}  // namespace bayes_imitation
