#include "bayes_imitation/experiments/operator_drive.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "bayes_imitation/experiments/clearance.h"
#include "bayes_imitation/experiments/route.h"
#include "bayes_imitation/experiments/trial_monitor.h"
#include "bayes_imitation/sim/simulator.h"

namespace bayes_imitation {
namespace experiments {

OperatorDriveResult DriveWithOperator(const sim::WorldSpec& world, const OperatorOptions& options,
                                      std::optional<Pose2D> start, uint64_t laser_seed, int laps,
                                      double limit_s) {
  const Route route = RouteForWorld(world);
  const ClearanceMap clearance(world);
  sim::SimOptions sim_options;
  sim_options.seed = laser_seed;
  sim::Simulator sim(world, sim_options);
  if (start && !sim.PlaceRobot(*start)) throw std::invalid_argument("start pose is not free");
  ScriptedOperator op(route, world.goal, &clearance, options);
  OperatorDriveResult result;
  result.start = sim.TruePose();
  result.min_clearance_mm = std::numeric_limits<double>::infinity();
  RouteTracker tracker(route, result.start);
  const double lap_end = tracker.s_mm() + laps * route.Length();
  op.TakeOver(0.0, result.start, {0.0, 0.0}, tracker.s_mm());
  int64_t handled = 0;
  while (sim.time_s() < limit_s) {
    if (sim.scan_count() > handled) {
      handled = sim.scan_count();
      const Pose2D pose = sim.TruePose();
      tracker.Update(pose);
      result.max_lateral_mm = std::max(result.max_lateral_mm, tracker.lateral_mm());
      result.min_clearance_mm = std::min(result.min_clearance_mm, clearance.FootprintClearanceMm(pose));
      const sim::Twist2D command = op.Command(sim.time_s(), pose);
      if (command.trans_mm_s < -20.0) result.reversing_s += 1.0 / world.robot.laser.rate_hz;
      sim.SetVel(command.trans_mm_s);
      sim.SetRotVel(command.rot_deg_s);
      if (route.loop() ? tracker.best_s_mm() >= lap_end : op.Done()) {
        result.finished = true;
        break;
      }
    }
    sim.Step();
  }
  result.time_s = sim.time_s();
  result.end = sim.TruePose();
  result.bumps = static_cast<int>(sim.bumps().size());
  result.scans = handled;
  return result;
}

}  // namespace experiments
}  // namespace bayes_imitation
