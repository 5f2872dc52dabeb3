#ifndef BAYES_IMITATION_SIM_SIMULATOR_H_
#define BAYES_IMITATION_SIM_SIMULATOR_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <box2d/box2d.h>

#include "bayes_imitation/core/features/pose.h"
#include "bayes_imitation/core/features/scan.h"
#include "bayes_imitation/hal/range_device.h"
#include "bayes_imitation/hal/robot_base.h"
#include "bayes_imitation/sim/diff_drive.h"
#include "bayes_imitation/sim/laser.h"
#include "bayes_imitation/sim/odometry_options.h"
#include "bayes_imitation/sim/world.h"

namespace bayes_imitation {
namespace sim {

// Overrides of the robot file for one run.
struct SimOptions {
  uint64_t seed = 0;  // laser noise and dropouts
  std::optional<double> noise_stddev_mm;
  std::optional<double> dropout_probability;
  std::optional<std::string> start_pose;  // name; default: the world's first start pose
  bool laser_enabled = true;  // false: no scans at all (to time physics alone)
  OdometryOptions odometry;
};

// The robot touched a wall or obstacle: when (sim time), where (world mm, the
// contact point) and what.
struct BumpEvent {
  double time_s = 0.0;
  PointMm where;
  std::string obstacle;
};

class RobotContactListener;

// The Box2D world of one WorldSpec with a P3DX and its URG, stepped with a
// fixed time step, bit-for-bit reproducible for a given world and seed. It is
// the simulated hardware: the robot base and range device interfaces of the
// HAL, so a policy loop drives it exactly as it drives the real robot.
class Simulator : public RobotBaseInterface, public RangeDeviceInterface {
 public:
  // Throws WorldError if the URDF is broken or the start pose is not free.
  Simulator(const WorldSpec& world, const SimOptions& options);
  ~Simulator() override;
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  // One fixed physics step: ramps the wheel velocities, writes them into the
  // body, steps Box2D, integrates odometry, and scans when the laser is due.
  void Step();
  // Steps until `seconds` more of simulated time have passed.
  void StepFor(double seconds);

  double time_s() const { return steps_ * time_step_s_; }
  int64_t steps() const { return steps_; }
  double time_step_s() const { return time_step_s_; }
  // Number of scans taken so far; it grows by one when a new scan is out.
  int64_t scan_count() const { return scan_count_; }

  // "Lift and replace": puts the robot at `pose` (world mm, deg) at rest.
  // Odometry does not see the move, as on the real robot. The laser then
  // takes a scan there at once (a new scan: scan_count() grows, stamped
  // time_s()), so after a placement the latest scan always shows the placed
  // robot's surroundings, never the pose it was lifted from: a real robot's
  // laser scans all through the lift, so its latest scan once it is put down
  // is taken where it stands. Returns false (and leaves the robot and its
  // scan) if the footprint would overlap a wall or obstacle.
  bool PlaceRobot(const Pose2D& pose);
  // Whether the robot's footprint at `pose` is clear of walls and obstacles.
  bool PoseIsFree(const Pose2D& pose) const;
  // A free pose drawn uniformly from `region` that does not face a wall
  // closer than `min_clearance_mm` (the paper never starts facing a wall);
  // nullopt after 1000 tries.
  std::optional<Pose2D> SampleStartPose(const StartRegion& region, std::mt19937_64* rng,
                                        double min_clearance_mm = 600.0) const;

  // Ground truth pose of base_link in the world (mm, deg).
  Pose2D TruePose() const;
  // Path length driven since the start (mm, ground truth).
  double travelled_mm() const { return travelled_mm_; }
  // Every bump since the start, oldest first.
  const std::vector<BumpEvent>& bumps() const;
  // Commanded (ramped) wheel velocities of the motor controller.
  const Twist2D& wheel_velocity() const { return drive_.velocity(); }

  // RobotBaseInterface (ARIA units).
  void SetVel(double mm_per_s) override;
  void SetRotVel(double deg_per_s) override;
  double GetVel() const override;
  double GetRotVel() const override;
  Pose2D GetPose() const override { return odometry_; }
  // Sets the odometry pose without moving the robot (ARIA's moveTo).
  void MoveOdometryTo(const Pose2D& pose) { odometry_ = pose; }
  // A run starts at `true_pose` (the pose the robot was just placed at): the
  // odometry reads it (origin world) or (0, 0, 0) (origin start).
  void StartOdometryAt(const Pose2D& true_pose);
  bool IsBumped() const override;
  bool IsStalled() const override;

  // RangeDeviceInterface.
  std::optional<Scan> LatestScan() const override { return latest_scan_; }

  const WorldSpec& spec() const { return spec_; }
  const b2World& world() const { return *world_; }
  const b2Body* robot_body() const { return robot_; }
  const SimLaser& laser() const { return *laser_; }

 private:
  void TakeScan();

  const WorldSpec spec_;
  const double time_step_s_;
  const int steps_per_scan_;
  const bool laser_enabled_;
  const OdometryOptions odometry_options_;
  std::unique_ptr<b2World> world_;
  std::unique_ptr<RobotContactListener> contacts_;
  std::vector<std::string> obstacle_names_;
  b2Body* static_body_ = nullptr;
  b2Body* robot_ = nullptr;
  b2PolygonShape footprint_;
  DiffDrive drive_;
  std::unique_ptr<SimLaser> laser_;
  int64_t steps_ = 0;
  int64_t scan_count_ = 0;
  std::optional<Scan> latest_scan_;
  Pose2D odometry_;
  double travelled_mm_ = 0.0;
};

}  // namespace sim
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_SIM_SIMULATOR_H_
