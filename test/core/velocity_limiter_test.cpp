// Speed clamping and acceleration ramps; expected values are rate * dt by hand.
#include "bayes_imitation/core/runtime/velocity_limiter.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace bayes_imitation {
namespace {

VelocityLimits P3dxLimits() {
  VelocityLimits limits;
  limits.max_trans_mm_s = 1000.0;
  limits.max_rot_deg_s = 100.0;
  limits.trans_accel_mm_s2 = 300.0;
  limits.trans_decel_mm_s2 = 600.0;
  limits.rot_accel_deg_s2 = 100.0;
  limits.rot_decel_deg_s2 = 50.0;
  return limits;
}

TEST(VelocityLimiterTest, AcceleratesAtTheAccelerationLimit) {
  VelocityLimiter limiter(P3dxLimits());
  double v = 0, w = 0;
  limiter.Limit(500.0, 40.0, 0.1, &v, &w);
  EXPECT_DOUBLE_EQ(v, 30.0);  // 300 mm/s^2 * 0.1 s
  EXPECT_DOUBLE_EQ(w, 10.0);  // 100 deg/s^2 * 0.1 s
  limiter.Limit(500.0, 40.0, 0.1, &v, &w);
  EXPECT_DOUBLE_EQ(v, 60.0);
  EXPECT_DOUBLE_EQ(w, 20.0);
}

TEST(VelocityLimiterTest, DeceleratesAtTheDecelerationLimit) {
  VelocityLimiter limiter(P3dxLimits());
  double v = 0, w = 0;
  limiter.Clamp(500.0, 40.0, &v, &w);
  limiter.Limit(0.0, 0.0, 0.1, &v, &w);
  EXPECT_DOUBLE_EQ(v, 440.0);  // 600 mm/s^2 * 0.1 s
  EXPECT_DOUBLE_EQ(w, 35.0);   // 50 deg/s^2 * 0.1 s
}

TEST(VelocityLimiterTest, SignChangeUsesTheDeceleration) {
  VelocityLimiter limiter(P3dxLimits());
  double v = 0, w = 0;
  limiter.Clamp(30.0, 0.0, &v, &w);
  limiter.Limit(-500.0, 0.0, 0.1, &v, &w);
  EXPECT_DOUBLE_EQ(v, -30.0);  // 30 - 600 * 0.1
}

TEST(VelocityLimiterTest, ReachesASmallTargetExactly) {
  VelocityLimiter limiter(P3dxLimits());
  double v = 0, w = 0;
  limiter.Limit(10.0, -5.0, 0.1, &v, &w);
  EXPECT_DOUBLE_EQ(v, 10.0);
  EXPECT_DOUBLE_EQ(w, -5.0);
}

TEST(VelocityLimiterTest, ClampsToTheMaximumSpeeds) {
  VelocityLimiter limiter(P3dxLimits());
  double v = 0, w = 0;
  limiter.Clamp(2500.0, -300.0, &v, &w);
  EXPECT_DOUBLE_EQ(v, 1000.0);
  EXPECT_DOUBLE_EQ(w, -100.0);
  EXPECT_DOUBLE_EQ(limiter.last_trans_mm_s(), 1000.0);
}

TEST(VelocityLimiterTest, NoAccelerationLimitJumpsToTheTarget) {
  VelocityLimits limits = P3dxLimits();
  limits.trans_accel_mm_s2 = 0.0;
  limits.rot_accel_deg_s2 = -1.0;
  VelocityLimiter limiter(limits);
  double v = 0, w = 0;
  limiter.Limit(700.0, 80.0, 0.01, &v, &w);
  EXPECT_DOUBLE_EQ(v, 700.0);
  EXPECT_DOUBLE_EQ(w, 80.0);
}

TEST(VelocityLimiterTest, NonFiniteInputsStopAndNeverPoisonTheState) {
  VelocityLimiter limiter(P3dxLimits());
  double v = 0, w = 0;
  limiter.Clamp(std::numeric_limits<double>::quiet_NaN(),
                std::numeric_limits<double>::infinity(), &v, &w);
  EXPECT_EQ(v, 0.0);
  EXPECT_EQ(w, 0.0);
  limiter.Limit(500.0, 0.0, std::numeric_limits<double>::quiet_NaN(), &v, &w);
  EXPECT_EQ(v, 0.0) << "a NaN dt must not move the command";
  limiter.Limit(500.0, 0.0, -1.0, &v, &w);
  EXPECT_EQ(v, 0.0);
}

TEST(VelocityLimiterTest, ResetForgetsTheLastCommand) {
  VelocityLimiter limiter(P3dxLimits());
  double v = 0, w = 0;
  limiter.Clamp(500.0, 50.0, &v, &w);
  limiter.Reset();
  limiter.Limit(500.0, 50.0, 0.1, &v, &w);
  EXPECT_DOUBLE_EQ(v, 30.0);
  EXPECT_DOUBLE_EQ(w, 10.0);
}

}  // namespace
}  // namespace bayes_imitation
