#ifndef BAYES_IMITATION_ARCOS_ODOMETRY_H_
#define BAYES_IMITATION_ARCOS_ODOMETRY_H_

#include <cstdint>

#include "bayes_imitation/arcos/arcos_params.h"
#include "bayes_imitation/core/features/pose.h"

namespace bayes_imitation {
namespace arcos {

// Turns the SIP's wrapping counters into a continuous odometry pose (mm, deg).
// The robot's x and y counters are 15 bits (ARIA masks bit 15) and its heading
// 12 bits (4096 units a turn); each SIP's change is taken modulo the counter's
// range as the shorter way round (ARIA's processMotorPacket does the same for
// x and y), so the pose crosses a wrap without a jump. The pose lives in its
// own frame: after Rebase() (a new connection, a robot that was restarted or
// given SETO) the next SIP only sets the baseline and the pose goes on from
// where it was, with the robot's changes rotated into the pose's frame.
class OdometryIntegrator {
 public:
  explicit OdometryIntegrator(const ArcosParams& params) : params_(params) {}

  // One SIP's counters.
  void Update(uint16_t x, uint16_t y, int16_t th);
  // The next Update only sets the baseline.
  void Rebase() { have_baseline_ = false; }
  // Pose back to 0, 0, 0 (with SETO) and a new baseline.
  void Reset();

  const Pose2D& pose() const { return pose_; }

  // The shorter signed difference `to - from` of a counter of `bits` bits.
  static int WrappedDelta(int from, int to, int bits);

 private:
  const ArcosParams params_;
  bool have_baseline_ = false;
  int last_x_ = 0, last_y_ = 0, last_th_ = 0;
  double heading_rad_ = 0.0;  // the pose's heading, unwrapped
  Pose2D pose_;
};

}  // namespace arcos
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_ARCOS_ODOMETRY_H_
