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
#include "bayes_imitation/ros/node_params.h"
#include "sim_markers.h"

namespace bayes_imitation {
SimNodeOptions ReadSimNodeOptions(const ros::NodeHandle& private_nh) {
  const ParamReader p(private_nh);
  SimNodeOptions o;
  o.world = p.String("world", o.world);
  o.worlds_dir = p.String("worlds_dir", std::string(BAYES_IMITATION_SOURCE_DIR) + "/worlds");
  o.seed = p.Int("seed", o.seed, 0);
  o.noise_stddev_mm = p.OptionalNumber("noise_stddev_mm", NumberRange::kNonNegative);
  o.dropout_probability = p.OptionalNumber("dropout_probability", NumberRange::kNonNegative);
  if (o.dropout_probability && *o.dropout_probability > 1.0) p.Fail("dropout_probability", "must be in [0, 1]");
  o.start = p.String("start", o.start);
  o.odometry.origin = p.Choice<sim::OdometryOrigin>(
      "odometry_origin", "world", {{"world", sim::OdometryOrigin::kWorld}, {"start", sim::OdometryOrigin::kStart}});
  const double scale_pct = p.Number("odometry_scale_error", 0.0);
  if (!(scale_pct > -100.0 && scale_pct < 100.0)) p.Fail("odometry_scale_error", "must be in (-100, 100) percent");
  o.odometry.scale_error = scale_pct / 100.0;
  o.odometry.drift_deg_per_m = p.Number("odometry_drift", 0.0);
  if (std::abs(o.odometry.drift_deg_per_m) > 360.0) p.Fail("odometry_drift", "must be in [-360, 360] deg/m");
  o.speed = p.Number("speed", o.speed, NumberRange::kNonNegative);
  o.cmd_vel_timeout_s = p.Number("cmd_vel_timeout", o.cmd_vel_timeout_s, NumberRange::kPositive);
  o.odom_rate_hz = p.Number("odom_rate", o.odom_rate_hz, NumberRange::kPositive);
  o.map_frame = p.String("map_frame", o.map_frame);
  o.odom_frame = p.String("odom_frame", o.odom_frame);
  ros::param::param("/use_sim_time", o.use_sim_time, false);  // global, not the node's own
  return o;
}

SimNode::SimNode(ros::NodeHandle nh, const SimNodeOptions& options)
    : nh_(nh), options_(options), world_(sim::LoadWorld(sim::ResolveWorldPath(options.world, options.worlds_dir))) {
  sim::SimOptions sim_options;
  sim_options.seed = static_cast<uint64_t>(options.seed);
  sim_options.noise_stddev_mm = options.noise_stddev_mm;
  sim_options.dropout_probability = options.dropout_probability;
  if (!options.start.empty()) sim_options.start_pose = options.start;
  sim_options.odometry = options.odometry;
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
  const Velocities command = VelocitiesFromTwist(twist);
  sim_->SetVel(command.trans_mm_s);
  sim_->SetRotVel(command.rot_deg_s);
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
  LiftAndReplace(PoseFromPose2DMsg(pose), &message);
}

void SimNode::OnInitialPose(const geometry_msgs::PoseWithCovarianceStamped& msg) {
  std::string message;
  LiftAndReplace(PoseFromPoseMsg(msg.pose.pose), &message);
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

void SimNode::PublishScan(const Scan& scan) {
  const LaserParams& laser = world_.robot.laser;
  scan_pub_.publish(LaserScanFromScan(scan, start_stamp_ + ros::Duration(scan.time_s), laser.frame,
                                      laser.min_range_mm, laser.max_range_mm, laser.rate_hz));
}

void SimNode::PublishOdometry() {
  const ros::Time stamp = Stamp();
  const Pose2D odom = sim_->GetPose(), truth = sim_->TruePose();
  const std::string& base = world_.robot.base_frame;

  const Velocities velocities{sim_->GetVel(), sim_->GetRotVel()};
  const nav_msgs::Odometry msg = OdometryFromPose(odom, velocities, stamp, options_.odom_frame, base);
  odom_pub_.publish(msg);
  tf_.sendTransform(TransformFromPose(odom, stamp, options_.odom_frame, base));

  truth_pub_.publish(OdometryFromPose(truth, velocities, stamp, options_.map_frame, base));

  // map -> odom = truth * odom^-1: a perfect localiser, so rviz shows the
  // robot where it is even after a lift-and-replace that odometry missed.
  const double dth_deg = truth.theta_deg - odom.theta_deg;
  const double c = std::cos(dth_deg * M_PI / 180.0), s = std::sin(dth_deg * M_PI / 180.0);
  const Pose2D map_to_odom{truth.x_mm - (c * odom.x_mm - s * odom.y_mm), truth.y_mm - (s * odom.x_mm + c * odom.y_mm),
                           dth_deg};
  tf_.sendTransform(TransformFromPose(map_to_odom, stamp, options_.map_frame, options_.odom_frame));
}

void SimNode::PublishBumps() {
  const auto& bumps = sim_->bumps();
  for (; published_bumps_ < bumps.size(); ++published_bumps_) {
    const sim::BumpEvent& bump = bumps[published_bumps_];
    geometry_msgs::PointStamped msg;
    msg.header.stamp = start_stamp_ + ros::Duration(bump.time_s);
    msg.header.frame_id = options_.map_frame;
    msg.point = PointFromMm(bump.where.x_mm, bump.where.y_mm);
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
    if (const std::optional<Scan> scan = scan_feed_.Next(*sim_)) PublishScan(*scan);
    PublishBumps();
    if (pacer) pacer->WaitUntil(sim_->time_s());
  }
}

}  // namespace bayes_imitation
