#ifndef BAYES_IMITATION_SRC_TOOLS_BAG_RECORD_SOURCE_H_
#define BAYES_IMITATION_SRC_TOOLS_BAG_RECORD_SOURCE_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <geometry_msgs/Twist.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include "bayes_imitation/core/features/pose.h"
#include "bayes_imitation/core/learning/record_source.h"
#include "bayes_imitation/core/io/scan_log.h"

namespace bayes_imitation {

struct BagRecordSourceOptions {
  std::string path;
  std::string scan_topic = "scan";  // sensor_msgs/LaserScan
  // nav_msgs/Odometry (measured, as the paper), geometry_msgs/Twist or
  // geometry_msgs/TwistStamped (commanded).
  std::string velocity_topic = "odom";
};

// A bag that cannot be read as learning data; what() names the file and topic.
class BagRecordSourceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Learning records from a rosbag (Debian's rosbag C++ API): each LaserScan on
// the scan topic, converted like the live node does, paired with the latest
// velocity message before it in bag time. Scans that come before any velocity
// message cannot be paired: they are dropped, counted as bad records and
// described in bad_record_messages(). Streams the bag (one message at a time).
class BagRecordSource : public RecordSourceInterface {
 public:
  // Throws BagRecordSourceError when the bag cannot be opened, a topic has no
  // message, or a topic holds a message type it cannot use.
  explicit BagRecordSource(const BagRecordSourceOptions& options);
  ~BagRecordSource() override;

  bool Next(ScanLogRecord* record) override;

  std::string Description() const override { return options_.path; }
  uint64_t Bytes() const override { return bytes_; }
  int64_t records_read() const override { return records_read_; }
  int64_t bad_records_skipped() const override { return bad_records_skipped_; }
  const std::vector<std::string>& bad_record_messages() const override {
    return bad_record_messages_;
  }

 private:
  BagRecordSourceOptions options_;
  uint64_t bytes_ = 0;
  rosbag::Bag bag_;
  std::unique_ptr<rosbag::View> view_;
  rosbag::View::iterator next_;
  std::optional<geometry_msgs::Twist> velocity_;  // latest velocity so far
  Pose2D pose_;                                   // latest odometry pose (mm, deg)
  std::optional<double> first_scan_time_s_;
  int64_t records_read_ = 0;
  int64_t bad_records_skipped_ = 0;
  std::vector<std::string> bad_record_messages_;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_SRC_TOOLS_BAG_RECORD_SOURCE_H_
