#include "bayes_imitation/arcos/robot_world.h"

#include <chrono>
#include <cmath>

#include "bayes_imitation/urg/urg_emulator.h"

namespace bayes_imitation {
namespace arcos {

RobotWorld::RobotWorld(const sim::WorldSpec& world, const std::string& start_pose,
                       const std::vector<SonarPose>& sonars) {
  sim::SimOptions options;
  if (!start_pose.empty()) options.start_pose = start_pose;
  options.laser_enabled = false;  // the URG emulator scans on its own clock
  sim_ = std::make_unique<sim::Simulator>(world, options);
  sim_->MoveOdometryTo(Pose2D{});  // a robot's odometry starts at zero where it is switched on

  // The URG-04LX's 769 steps from the URDF's laser mount (as world_scene.cc).
  const urg::UrgParameters p = urg::UrgEmulator::Parameters();
  LaserParams laser = world.robot.laser;
  const double step_deg = 360.0 / p.ares;
  laser.beams = urg::UrgEmulator::kMaxStep + 1;
  laser.first_beam_deg = -p.afrt * step_deg;
  laser.beam_step_deg = step_deg;
  laser.min_range_mm = p.dmin_mm;
  laser.max_range_mm = p.dmax_mm;
  laser.noise_stddev_mm = 0.0;
  laser.dropout_probability = 0.0;
  urg_ = std::make_unique<sim::SimLaser>(laser, sim_->laser().mount(), 0);

  // Each sonar as a one-beam range finder at its place on the ring.
  for (const SonarPose& s : sonars) {
    LaserParams beam;
    beam.beams = 1;
    beam.first_beam_deg = 0.0;
    beam.beam_step_deg = 1.0;
    beam.min_range_mm = 0.0;
    beam.max_range_mm = kSonarMaxMm;
    Pose2D mount{s.x_mm, s.y_mm, s.heading_deg};
    sonars_.push_back(std::make_unique<sim::SimLaser>(beam, mount, 0));
  }
}

RobotWorld::~RobotWorld() { Stop(); }

void RobotWorld::Start() {
  if (thread_.joinable()) return;
  stop_ = false;
  thread_ = std::thread([this] { Run(); });
}

void RobotWorld::Stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void RobotWorld::Run() {
  // Real time: one fixed physics step per step period, catching up if late.
  using Clock = std::chrono::steady_clock;
  const auto step = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(sim_->time_step_s()));
  auto next = Clock::now();
  while (!stop_) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      sim_->Step();
    }
    next += step;
    const auto now = Clock::now();
    if (now > next + 10 * step) next = now;  // far behind (machine paused): skip ahead
    std::this_thread::sleep_until(next);     // a little behind: catches up at once
  }
}

void RobotWorld::Advance(double seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  sim_->StepFor(seconds);
}

void RobotWorld::SetCommand(double vel_mm_s, double rot_vel_deg_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  sim_->SetVel(vel_mm_s);
  sim_->SetRotVel(rot_vel_deg_s);
}

BaseState RobotWorld::State() const {
  std::lock_guard<std::mutex> lock(mutex_);
  BaseState s;
  s.odometry = sim_->GetPose();
  s.true_pose = sim_->TruePose();
  s.vel_mm_s = sim_->wheel_velocity().trans_mm_s;
  s.rot_vel_deg_s = sim_->wheel_velocity().rot_deg_s;
  s.bumped = sim_->IsBumped();
  s.stalled = sim_->IsStalled();
  return s;
}

void RobotWorld::ResetOdometry() {
  std::lock_guard<std::mutex> lock(mutex_);
  sim_->MoveOdometryTo(Pose2D{});
}

std::vector<uint32_t> RobotWorld::UrgRangesMm() const {
  std::lock_guard<std::mutex> lock(mutex_);
  const urg::UrgParameters p = urg::UrgEmulator::Parameters();
  const std::vector<double>& raw = urg_->SenseRaw(sim_->world(), sim_->robot_body());
  std::vector<uint32_t> ranges(raw.size(), 0);
  for (int step = p.amin; step <= p.amax && step < static_cast<int>(raw.size()); ++step) {
    ranges[static_cast<size_t>(step)] = static_cast<uint32_t>(std::lround(raw[static_cast<size_t>(step)]));
  }
  return ranges;
}

std::vector<double> RobotWorld::SonarRangesMm() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<double> ranges;
  for (const auto& sonar : sonars_) {
    ranges.push_back(sonar->SenseRaw(sim_->world(), sim_->robot_body()).at(0));
  }
  return ranges;
}

}  // namespace arcos
}  // namespace bayes_imitation
