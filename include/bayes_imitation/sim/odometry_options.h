#ifndef BAYES_IMITATION_SIM_ODOMETRY_OPTIONS_H_
#define BAYES_IMITATION_SIM_ODOMETRY_OPTIONS_H_

#include <stdexcept>
#include <string>

namespace bayes_imitation {
namespace sim {

// Where the odometry's frame is: the world's (the odometry reads the true
// pose at the start) or the run's own start (it reads (0, 0, 0) there, as
// RosAria's does wherever the robot is switched on).
enum class OdometryOrigin { kWorld, kStart };

// How the wheel odometry errs, as a real robot's does. The defaults are a
// perfect odometry in the world frame.
struct OdometryOptions {
  OdometryOrigin origin = OdometryOrigin::kWorld;
  // Translation scale error, a fraction: 0.02 reads 1020 mm for 1000 mm driven.
  double scale_error = 0.0;
  // Heading drift, degrees per metre travelled (counter-clockwise positive):
  // 1 reads a heading 2 degrees too far left after 2 m.
  double drift_deg_per_m = 0.0;
};

// "start" or "world"; throws std::invalid_argument otherwise.
inline OdometryOrigin ParseOdometryOrigin(const std::string& text) {
  if (text == "world") return OdometryOrigin::kWorld;
  if (text == "start") return OdometryOrigin::kStart;
  throw std::invalid_argument("odometry origin: expected start or world, got '" + text + "'");
}

}  // namespace sim
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_SIM_ODOMETRY_OPTIONS_H_
