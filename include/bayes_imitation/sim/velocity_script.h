#ifndef BAYES_IMITATION_SIM_VELOCITY_SCRIPT_H_
#define BAYES_IMITATION_SIM_VELOCITY_SCRIPT_H_

#include <stdexcept>
#include <string>
#include <vector>

#include "bayes_imitation/sim/diff_drive.h"

namespace bayes_imitation {
namespace sim {

// A script that cannot be read; what() is "FILE:LINE: FIELD: message".
class VelocityScriptError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A piecewise-constant velocity command for scripted runs. Text file, one
// `time_s trans_mm_s rot_deg_s` line per change, times increasing, `#` starts
// a comment: from each time on, the robot is commanded that twist.
class VelocityScript {
 public:
  struct Entry {
    double time_s;
    Twist2D twist;
  };

  static VelocityScript Load(const std::string& path);
  explicit VelocityScript(std::vector<Entry> entries) : entries_(std::move(entries)) {}

  // The command in force at `time_s` (zero before the first entry).
  Twist2D At(double time_s) const;
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  std::vector<Entry> entries_;
};

}  // namespace sim
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_SIM_VELOCITY_SCRIPT_H_
