#include "bayes_imitation/arcos/odometry.h"

#include <cmath>

namespace bayes_imitation {
namespace arcos {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kPositionBits = 15;  // ARIA: bufToUByte2() & 0x7fff
constexpr int kHeadingBits = 12;   // 4096 angular units a turn

double NormalizeDeg(double deg) {
  double d = std::fmod(deg, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d <= -180.0) d += 360.0;
  return d;
}

}  // namespace

int OdometryIntegrator::WrappedDelta(int from, int to, int bits) {
  const int range = 1 << bits;
  int d = (to - from) % range;
  if (d < 0) d += range;
  if (d >= range / 2) d -= range;
  return d;
}

void OdometryIntegrator::Reset() {
  pose_ = Pose2D{};
  heading_rad_ = 0.0;
  have_baseline_ = false;
}

void OdometryIntegrator::Update(uint16_t x, uint16_t y, int16_t th) {
  const int th12 = th & ((1 << kHeadingBits) - 1);
  if (!have_baseline_) {
    last_x_ = x;
    last_y_ = y;
    last_th_ = th12;
    have_baseline_ = true;
    return;
  }
  const double dx = params_.dist_conv_factor * WrappedDelta(last_x_, x, kPositionBits);
  const double dy = params_.dist_conv_factor * WrappedDelta(last_y_, y, kPositionBits);
  const double dth = params_.angle_conv_factor * WrappedDelta(last_th_, th12, kHeadingBits);
  // The robot's frame turned against ours by (our heading - the robot's).
  const double offset = heading_rad_ - params_.angle_conv_factor * last_th_;
  const double c = std::cos(offset), s = std::sin(offset);
  pose_.x_mm += c * dx - s * dy;
  pose_.y_mm += s * dx + c * dy;
  heading_rad_ += dth;
  pose_.theta_deg = NormalizeDeg(heading_rad_ * 180.0 / kPi);
  last_x_ = x;
  last_y_ = y;
  last_th_ = th12;
}

}  // namespace arcos
}  // namespace bayes_imitation
