#include "bayes_imitation/urg/world_scene.h"

#include <cmath>

#include "bayes_imitation/sim/laser.h"
#include "bayes_imitation/sim/simulator.h"
#include "bayes_imitation/sim/world.h"
#include "bayes_imitation/urg/urg_emulator.h"

namespace bayes_imitation {
namespace urg {

std::vector<uint32_t> WorldSceneRangesMm(const std::string& world_path,
                                         const std::string& start_pose) {
  const sim::WorldSpec world = sim::LoadWorld(world_path);
  sim::SimOptions options;
  if (!start_pose.empty()) options.start_pose = start_pose;
  sim::Simulator simulator(world, options);

  const UrgParameters p = UrgEmulator::Parameters();
  const double step_deg = 360.0 / p.ares;
  LaserParams laser = simulator.laser().params();
  laser.beams = UrgEmulator::kMaxStep + 1;
  laser.first_beam_deg = -p.afrt * step_deg;  // step 0
  laser.beam_step_deg = step_deg;
  laser.min_range_mm = p.dmin_mm;
  laser.max_range_mm = p.dmax_mm;
  laser.noise_stddev_mm = 0.0;
  laser.dropout_probability = 0.0;
  sim::SimLaser urg(laser, simulator.laser().mount(), /*seed=*/0);
  const std::vector<double>& raw = urg.SenseRaw(simulator.world(), simulator.robot_body());

  std::vector<uint32_t> ranges(raw.size(), 0);
  for (int step = p.amin; step <= p.amax; ++step) {
    ranges[static_cast<size_t>(step)] = static_cast<uint32_t>(std::lround(raw[static_cast<size_t>(step)]));
  }
  return ranges;
}

}  // namespace urg
}  // namespace bayes_imitation
