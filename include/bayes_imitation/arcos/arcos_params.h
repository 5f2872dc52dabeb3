#ifndef BAYES_IMITATION_ARCOS_ARCOS_PARAMS_H_
#define BAYES_IMITATION_ARCOS_ARCOS_PARAMS_H_

#include <string>
#include <vector>

#include "bayes_imitation/core/io/file_line_error.h"

namespace bayes_imitation {
namespace arcos {

// Where a sonar transducer sits on the robot (ARIA's SonarUnit lines).
struct SonarPose {
  double x_mm = 0.0;
  double y_mm = 0.0;
  double heading_deg = 0.0;
};

// The `arcos:` block of a robot file (robots/p3dx.yaml): the conversion
// factors between robot units and mm / deg that ARIA keeps per robot type
// (params/p3dx-sh.p for a P3-DX with ARCOS), the firmware's identity and its
// sonar ring. Sources of every value: docs/arcos_protocol.md.
struct ArcosParams {
  double angle_conv_factor = 0.001534;  // rad per angular unit (2 pi / 4096)
  double dist_conv_factor = 1.0;        // mm per position unit
  double vel_conv_factor = 1.0;         // mm/s per wheel velocity unit
  double range_conv_factor = 1.0;       // mm per sonar unit
  double diff_conv_factor = 0.0056;     // rad/s per mm/s of wheel speed difference / 2
  double vel2_divisor = 20.0;           // mm/s per VEL2 unit
  std::string robot_class = "Pioneer";  // SYNC2 reply of the emulator
  std::string subclass = "p3dx-sh";
  std::vector<SonarPose> sonars;        // index = transducer number
};

// A robot file whose arcos block cannot be read; what() is "FILE:LINE: FIELD:
// message" (the core's one input error, FileLineError).
class ArcosParamsError : public FileLineError {
 public:
  using FileLineError::FileLineError;
  explicit ArcosParamsError(const FileLineError& e) : FileLineError(e) {}
};

// Reads the `arcos:` block of a robot file strictly (every key required,
// unknown keys are errors, ranges checked); throws ArcosParamsError naming
// the file, line and key. A file without the block is an error too.
ArcosParams LoadArcosParams(const std::string& robot_file);

}  // namespace arcos
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_ARCOS_ARCOS_PARAMS_H_
