#ifndef BAYES_IMITATION_CORE_IO_ROBOT_PARAMS_H_
#define BAYES_IMITATION_CORE_IO_ROBOT_PARAMS_H_

#include <cstdint>
#include <string>

#include "bayes_imitation/core/io/file_line_error.h"

namespace YAML {
class Node;
}  // namespace YAML

namespace bayes_imitation {

// The URG laser as mounted on the robot (robots/*.yaml `laser:` block). Its
// pose on the robot is not here: it comes from the URDF named by `urdf`, so
// the simulator, robot_state_publisher and rviz share one source of truth.
struct LaserParams {
  int beams = 161;
  double first_beam_deg = -80.0;
  double beam_step_deg = 1.0;
  double min_range_mm = 20.0;
  double max_range_mm = 3995.0;  // anything farther reads this value
  double rate_hz = 10.0;
  double noise_stddev_mm = 0.0;       // Gaussian range noise, 0 = off
  double dropout_probability = 0.0;   // a dropped beam reads 0 (URG error code)
  std::string frame = "laser";        // URDF link of the laser
};

// One robot's numbers (robots/*.yaml), the single source of the limits used by
// the simulator, the policy and the ROS nodes. ARIA units: mm, mm/s, deg/s.
// Defaults are the paper's 30 x 30 cm P3DX with MobileSim's p3dx limits.
struct RobotParams {
  std::string name = "p3dx";
  std::string file;  // the YAML file these came from ("" for defaults)

  double length_mm = 300.0;  // along x (forward)
  double width_mm = 300.0;   // along y (left)
  double mass_kg = 9.0;

  double max_trans_mm_s = 1000.0;
  double max_rot_deg_s = 100.0;
  double trans_accel_mm_s2 = 300.0;
  double trans_decel_mm_s2 = 600.0;
  double rot_accel_deg_s2 = 100.0;
  double rot_decel_deg_s2 = 100.0;

  // URDF with the base and laser links; absolute after loading (relative
  // paths in the YAML file are resolved against the YAML file's folder).
  std::string urdf;
  std::string base_frame = "base_link";

  LaserParams laser;
};

// A robot file that cannot be read; what() is "FILE:LINE: FIELD: message"
// (the core's one input error, FileLineError).
class RobotParamsError : public FileLineError {
 public:
  using FileLineError::FileLineError;
  explicit RobotParamsError(const FileLineError& e) : FileLineError(e) {}
};

// Reads a robot file (robots/p3dx.yaml). Every field is required, unknown keys
// are errors, values are range-checked; throws RobotParamsError naming the
// file, line and key.
RobotParams LoadRobotParams(const std::string& yaml_path);

// The same for a robot block inside another file (a world with its robot
// inline): errors name `file` and the block's lines; a relative urdf path is
// resolved against `file`'s folder. `path` prefixes field names ("robot").
RobotParams ParseRobotParams(const YAML::Node& node, const std::string& file,
                             const std::string& path = "");

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_IO_ROBOT_PARAMS_H_
