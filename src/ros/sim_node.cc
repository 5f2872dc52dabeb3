#include "sim_node.h"

#include <cmath>

#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/Bool.h>
#include <visualization_msgs/MarkerArray.h>

#include "bayes_imitation/ros/msg_conversion.h"
#include "sim_markers.h"

namespace bayes_imitation {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

geometry_msgs::Quaternion Yaw(double yaw_rad) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(yaw_rad / 2);
  q.w = std::cos(yaw_rad / 2);
  return q;
}

geometry_msgs::TransformStamped Transform(const ros::Time& stamp, const std::string& parent,
                                          const std::string& child, double x_m, double y_m, double yaw_rad) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation.x = x_m;
  t.transform.translation.y = y_m;
  t.transform.rotation = Yaw(yaw_rad);
  return t;
}

}  // namespace

SimNodeOptions ReadSimNodeOptions(const ros::NodeHandle& private_nh) {
  SimNodeOptions o;
  private_nh.param("world", o.world, o.world);
  private_nh.param("worlds_dir", o.worlds_dir, std::string(BAYES_IMITATION_SOURCE_DIR) + "/worlds");
  private_nh.param("seed", o.seed, o.seed);
  double value = 0.0;
  if (private_nh.getParam("noise_stddev_mm", value)) o.noise_stddev_mm = value;
  if (private_nh.getParam("dropout_probability", value)) o.dropout_probability = value;
  private_nh.param("start", o.start, o.start);
  private_nh.param("speed", o.speed, o.speed);
  private_nh.param("cmd_vel_timeout", o.cmd_vel_timeout_s, o.cmd_vel_timeout_s);
  private_nh.param("odom_rate", o.odom_rate_hz, o.odom_rate_hz);
  private_nh.param("map_frame", o.map_frame, o.map_frame);
  private_nh.param("odom_frame", o.odom_frame, o.odom_frame);
  ros::param::param("/use_sim_time", o.use_sim_time, false);
  return o;
}

SimNode::SimNode(ros::NodeHandle nh, const SimNodeOptions& options)
    : nh_(nh), options_(options), world_(sim::LoadWorld(sim::ResolveWorldPath(options.world, options.worlds_dir))) {
  sim::SimOptions sim_options;
  sim_options.seed = static_cast<uint64_t>(options.seed);
  sim_options.noise_stddev_mm = options.noise_stddev_mm;
  sim_options.dropout_probability = options.dropout_probability;
  if (!options.start.empty()) sim_options.start_pose = options.start;
  sim_ = std::make_unique<sim::Simulator>(world_, sim_options);
  start_rng_.seed(static_cast<uint64_t>(options.seed));
  steps_per_odom_ = std::max(1, static_cast<int>(std::lround(1.0 / (options.odom_rate_hz * sim_->time_step_s()))));
  if (options_.speed <= 0 && !options_.use_sim_time) {
    ROS_WARN("~speed 0 (as fast as possible) needs use_sim_time; running at real time");
    options_.speed = 1.0;
  }
  ROS_INFO("sim_node: world %s (%s), robot %s, seed %d, speed %g%s, step %g s, cmd_vel timeout %g s",
           world_.name.c_str(), world_.file.c_str(), world_.robot.name.c_str(), options_.seed, options_.speed,
           options_.use_sim_time ? " (publishing /clock)" : "", sim_->time_step_s(), options_.cmd_vel_timeout_s);

  scan_pub_ = nh_.advertise<sensor_msgs::LaserScan>("scan", 10);
  odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 10);
  truth_pub_ = nh_.advertise<nav_msgs::Odometry>("ground_truth", 10);
  bump_pub_ = nh_.advertise<geometry_msgs::PointStamped>("bump", 10);
  bumped_pub_ = nh_.advertise<std_msgs::Bool>("bumped", 1, true);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("world_markers", 1, true);
  if (options_.use_sim_time) clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  cmd_vel_sub_ = nh_.subscribe("cmd_vel", 10, &SimNode::OnCmdVel, this);
  set_pose_sub_ = nh_.subscribe("set_pose", 1, &SimNode::OnSetPose, this);
  initial_pose_sub_ = nh_.subscribe("initialpose", 1, &SimNode::OnInitialPose, this);
  ros::NodeHandle private_nh("~");
  reset_srv_ = private_nh.advertiseService("reset", &SimNode::OnReset, this);

  markers_pub_.publish(WorldMarkers(world_, options_.map_frame));
  std_msgs::Bool bumped;
  bumped.data = false;
  bumped_pub_.publish(bumped);
}

ros::Time SimNode::Stamp() const {
  // In sim time the stamps are the simulator's clock; otherwise wall time at
  // the start plus simulated time, so stamps advance exactly with the sim.
  return start_stamp_ + ros::Duration(sim_->time_s());
}

void SimNode::OnCmdVel(const geometry_msgs::Twist& twist) {
  double trans_mm_s = 0.0, rot_deg_s = 0.0;
  TwistToMmDeg(twist, &trans_mm_s, &rot_deg_s);
  sim_->SetVel(trans_mm_s);
  sim_->SetRotVel(rot_deg_s);
  last_cmd_time_s_ = sim_->time_s();
  moving_by_cmd_ = true;
}

bool SimNode::LiftAndReplace(const Pose2D& pose, std::string* message) {
  if (!sim_->PlaceRobot(pose)) {
    *message = "pose (" + std::to_string(pose.x_mm) + ", " + std::to_string(pose.y_mm) +
               ") mm overlaps a wall or obstacle; robot not moved";
    ROS_WARN("sim_node: %s", message->c_str());
    return false;
  }
  *message = "robot lifted and put down at (" + std::to_string(pose.x_mm) + ", " + std::to_string(pose.y_mm) +
             ") mm, " + std::to_string(pose.theta_deg) + " deg";
  ROS_INFO("sim_node: %s", message->c_str());
  moving_by_cmd_ = false;
  return true;
}

void SimNode::OnSetPose(const geometry_msgs::Pose2D& pose) {
  std::string message;
  LiftAndReplace(Pose2D{pose.x * 1000.0, pose.y * 1000.0, pose.theta / kDegToRad}, &message);
}

void SimNode::OnInitialPose(const geometry_msgs::PoseWithCovarianceStamped& msg) {
  const auto& q = msg.pose.pose.orientation;
  const double yaw = std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
  std::string message;
  LiftAndReplace(Pose2D{msg.pose.pose.position.x * 1000.0, msg.pose.pose.position.y * 1000.0, yaw / kDegToRad},
                 &message);
}

bool SimNode::OnReset(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& response) {
  // The target is read at call time, so `rosparam set ~reset_to q1` picks another pose.
  // A start region's name draws a varied start from it (seeded by ~seed).
  std::string name = options_.start.empty() ? world_.start_poses.front().first : options_.start;
  ros::NodeHandle("~").getParam("reset_to", name);
  for (const sim::StartRegion& region : world_.start_regions) {
    if (region.name != name) continue;
    const std::optional<Pose2D> pose = sim_->SampleStartPose(region, &start_rng_);
    response.success = pose && LiftAndReplace(*pose, &response.message);
    if (!pose) response.message = "no free start pose found in region '" + name + "'";
    return true;
  }
  try {
    response.success = LiftAndReplace(sim::StartPose(world_, name), &response.message);
  } catch (const sim::WorldError& e) {
    response.success = false;
    response.message = e.what();
  }
  return true;
}

void SimNode::PublishScan() {
  const Scan scan = *sim_->LatestScan();
  sensor_msgs::LaserScan msg;
  msg.header.stamp = start_stamp_ + ros::Duration(scan.time_s);
  msg.header.frame_id = world_.robot.laser.frame;
  msg.angle_min = kFirstBeamDeg * kDegToRad;
  msg.angle_max = BeamAngleDeg(kScanBeams - 1) * kDegToRad;
  msg.angle_increment = kBeamStepDeg * kDegToRad;
  msg.scan_time = 1.0 / world_.robot.laser.rate_hz;
  msg.time_increment = 0.0;  // the simulated sweep is instantaneous
  msg.range_min = world_.robot.laser.min_range_mm / 1000.0;
  msg.range_max = world_.robot.laser.max_range_mm / 1000.0;
  msg.ranges.reserve(kScanBeams);
  for (double r : scan.ranges_mm) msg.ranges.push_back(static_cast<float>(r / 1000.0));
  scan_pub_.publish(msg);
}

void SimNode::PublishOdometry() {
  const ros::Time stamp = Stamp();
  const Pose2D odom = sim_->GetPose(), truth = sim_->TruePose();
  const std::string& base = world_.robot.base_frame;

  nav_msgs::Odometry msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = options_.odom_frame;
  msg.child_frame_id = base;
  msg.pose.pose.position.x = odom.x_mm / 1000.0;
  msg.pose.pose.position.y = odom.y_mm / 1000.0;
  msg.pose.pose.orientation = Yaw(odom.theta_deg * kDegToRad);
  msg.twist.twist.linear.x = sim_->GetVel() / 1000.0;
  msg.twist.twist.angular.z = sim_->GetRotVel() * kDegToRad;
  odom_pub_.publish(msg);
  tf_.sendTransform(Transform(stamp, options_.odom_frame, base, msg.pose.pose.position.x,
                              msg.pose.pose.position.y, odom.theta_deg * kDegToRad));

  nav_msgs::Odometry truth_msg = msg;
  truth_msg.header.frame_id = options_.map_frame;
  truth_msg.pose.pose.position.x = truth.x_mm / 1000.0;
  truth_msg.pose.pose.position.y = truth.y_mm / 1000.0;
  truth_msg.pose.pose.orientation = Yaw(truth.theta_deg * kDegToRad);
  truth_pub_.publish(truth_msg);

  // map -> odom = truth * odom^-1: a perfect localiser, so rviz shows the
  // robot where it is even after a lift-and-replace that odometry missed.
  const double dth = (truth.theta_deg - odom.theta_deg) * kDegToRad;
  const double c = std::cos(dth), s = std::sin(dth);
  const double ox = odom.x_mm / 1000.0, oy = odom.y_mm / 1000.0;
  tf_.sendTransform(Transform(stamp, options_.map_frame, options_.odom_frame,
                              truth.x_mm / 1000.0 - (c * ox - s * oy), truth.y_mm / 1000.0 - (s * ox + c * oy), dth));
}

void SimNode::PublishBumps() {
  const auto& bumps = sim_->bumps();
  for (; published_bumps_ < bumps.size(); ++published_bumps_) {
    const sim::BumpEvent& bump = bumps[published_bumps_];
    geometry_msgs::PointStamped msg;
    msg.header.stamp = start_stamp_ + ros::Duration(bump.time_s);
    msg.header.frame_id = options_.map_frame;
    msg.point.x = bump.where.x_mm / 1000.0;
    msg.point.y = bump.where.y_mm / 1000.0;
    bump_pub_.publish(msg);
    ROS_WARN("sim_node: bump into %s at t=%.2f s at (%.0f, %.0f) mm", bump.obstacle.c_str(), bump.time_s,
             bump.where.x_mm, bump.where.y_mm);
  }
  if (sim_->IsBumped() != last_bumped_) {
    last_bumped_ = sim_->IsBumped();
    std_msgs::Bool msg;
    msg.data = last_bumped_;
    bumped_pub_.publish(msg);
  }
}

void SimNode::Run() {
  if (options_.use_sim_time) {
    start_stamp_ = ros::Time(0);
    rosgraph_msgs::Clock clock;
    clock.clock = Stamp();
    clock_pub_.publish(clock);
  } else {
    start_stamp_ = ros::Time::now();
  }
  std::optional<sim::RealTimePacer> pacer;
  if (options_.speed > 0) pacer.emplace(options_.speed);
  while (ros::ok()) {
    ros::spinOnce();
    // Watchdog: a teleop that went silent must not leave the robot running.
    if (moving_by_cmd_ && sim_->time_s() - last_cmd_time_s_ > options_.cmd_vel_timeout_s) {
      sim_->SetVel(0);
      sim_->SetRotVel(0);
      moving_by_cmd_ = false;
    }
    sim_->Step();
    if (options_.use_sim_time) {
      rosgraph_msgs::Clock clock;
      clock.clock = Stamp();
      clock_pub_.publish(clock);
    }
    if (sim_->steps() % steps_per_odom_ == 0) PublishOdometry();
    if (sim_->scan_count() > published_scans_) {
      published_scans_ = sim_->scan_count();
      PublishScan();
    }
    PublishBumps();
    if (pacer) pacer->WaitUntil(sim_->time_s());
  }
}

}  // namespace bayes_imitation
