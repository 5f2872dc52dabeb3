#ifndef BAYES_IMITATION_EXPERIMENTS_OPERATOR_DRIVE_H_
#define BAYES_IMITATION_EXPERIMENTS_OPERATOR_DRIVE_H_

#include <cstdint>
#include <optional>
#include <vector>

#include "bayes_imitation/core/features/pose.h"
#include "bayes_imitation/experiments/scripted_operator.h"
#include "bayes_imitation/sim/world.h"

namespace bayes_imitation {
namespace experiments {

// What a drive of the operator alone did (ground truth).
struct OperatorDriveResult {
  bool finished = false;  // stopped and held at the goal, or lapped (loop worlds)
  double time_s = 0.0;
  Pose2D start;
  Pose2D end;
  int bumps = 0;
  double max_lateral_mm = 0.0;   // farthest from the route
  double min_clearance_mm = 0.0; // closest footprint gap to a wall or obstacle
  int64_t scans = 0;
  double reversing_s = 0.0;  // time it commanded driving backwards (< -20 mm/s)
};

// The operator alone drives the robot from `start` (the world's first start
// pose if unset) to the goal, or `laps` laps of a loop route, within
// `limit_s`. The teacher must never fail this.
OperatorDriveResult DriveWithOperator(const sim::WorldSpec& world, const OperatorOptions& options,
                                      std::optional<Pose2D> start = std::nullopt, uint64_t laser_seed = 0,
                                      int laps = 1, double limit_s = 300.0);

}  // namespace experiments
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_EXPERIMENTS_OPERATOR_DRIVE_H_
