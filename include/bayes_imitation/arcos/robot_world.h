#ifndef BAYES_IMITATION_ARCOS_ROBOT_WORLD_H_
#define BAYES_IMITATION_ARCOS_ROBOT_WORLD_H_

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "bayes_imitation/arcos/arcos_params.h"
#include "bayes_imitation/core/features/pose.h"
#include "bayes_imitation/sim/laser.h"
#include "bayes_imitation/sim/simulator.h"
#include "bayes_imitation/sim/world.h"

namespace bayes_imitation {
namespace arcos {

// What the emulated firmware reads back from the motors each SIP.
struct BaseState {
  Pose2D odometry;      // mm, deg, from where it was switched on or the last SETO
  Pose2D true_pose;     // ground truth in the world
  double vel_mm_s = 0.0;       // ramped wheel velocities
  double rot_vel_deg_s = 0.0;
  bool bumped = false;
  bool stalled = false;
};

// The one simulated world both emulators see: a Box2D Simulator stepped in
// real time by its own thread, the P3-DX driven by the ARCOS emulator and
// scanned by the URG emulator (URG-04LX steps) and the sonar ring, all from
// the same robot pose. Thread-safe.
class RobotWorld {
 public:
  // Throws sim::WorldError if the world or start pose is bad.
  RobotWorld(const sim::WorldSpec& world, const std::string& start_pose,
             const std::vector<SonarPose>& sonars);
  ~RobotWorld();
  RobotWorld(const RobotWorld&) = delete;
  RobotWorld& operator=(const RobotWorld&) = delete;

  void Start();
  void Stop();

  // The velocities the motor controller aims at (mm/s, deg/s); the
  // simulator ramps towards them with the robot file's accelerations.
  void SetCommand(double vel_mm_s, double rot_vel_deg_s);
  BaseState State() const;
  // SETO: odometry back to 0, 0, 0.
  void ResetOdometry();
  // Range in mm at every URG-04LX step 0..768 (0 outside AMIN..AMAX).
  std::vector<uint32_t> UrgRangesMm() const;
  // Range in mm of each sonar (5000 when nothing echoes).
  std::vector<double> SonarRangesMm() const;
  // Steps the physics by `seconds` at once (tests; Start() not needed).
  void Advance(double seconds);

  static constexpr double kSonarMaxMm = 5000.0;

 private:
  void Run();

  mutable std::mutex mutex_;
  std::unique_ptr<sim::Simulator> sim_;
  mutable std::unique_ptr<sim::SimLaser> urg_;
  mutable std::vector<std::unique_ptr<sim::SimLaser>> sonars_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
};

}  // namespace arcos
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_ARCOS_ROBOT_WORLD_H_
