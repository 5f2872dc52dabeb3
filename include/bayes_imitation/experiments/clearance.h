#ifndef BAYES_IMITATION_EXPERIMENTS_CLEARANCE_H_
#define BAYES_IMITATION_EXPERIMENTS_CLEARANCE_H_

#include <vector>

#include "bayes_imitation/core/features/pose.h"
#include "bayes_imitation/sim/world.h"

namespace bayes_imitation {
namespace experiments {

// Ground-truth gap between the robot's rectangular footprint and the nearest
// wall or obstacle of a world (the "about to touch something" test of the
// lost detector and the operator's back-up rule). Not available to the robot.
class ClearanceMap {
 public:
  explicit ClearanceMap(const sim::WorldSpec& world);

  // Smallest distance in mm from the footprint at `pose` to any wall or
  // obstacle; 0 when they overlap.
  double FootprintClearanceMm(const Pose2D& pose) const;
  // Distance from a point to the nearest arena wall (inner boundary), mm.
  double DistanceToArenaWallMm(const sim::PointMm& p) const;

  // A polygon's bounding box, mm.
  struct Box {
    double x0, x1, y0, y1;
  };

 private:
  std::vector<std::vector<sim::PointMm>> polygons_;
  std::vector<Box> bounds_;  // of each polygon
  double width_mm_, height_mm_, length_mm_, robot_width_mm_;
};

}  // namespace experiments
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_EXPERIMENTS_CLEARANCE_H_
