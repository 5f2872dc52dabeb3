#include "bayes_imitation/urg/clock_sync.h"

#include <gtest/gtest.h>

namespace bayes_imitation {
namespace urg {
namespace {

TEST(ClockSyncTest, FirstScanIsStampedAtReceipt) {
  ClockSync sync;
  EXPECT_DOUBLE_EQ(sync.Update(5000, 100.0), 100.0);
}

TEST(ClockSyncTest, KeepsTheLeastDelayedSample) {
  ClockSync sync(1e-3);
  sync.Update(0, 10.0);  // offset 10.0
  // Received 30 ms late: offset would be 10.03; the min keeps 10.0 plus the
  // allowed creep of 1e-3 * 0.13 s.
  EXPECT_NEAR(sync.Update(100, 10.130), 10.10013, 1e-9);
  // Received with less delay than the first: the offset drops to 10.19 - 0.2.
  EXPECT_NEAR(sync.Update(200, 10.190), 10.190, 1e-9);
}

TEST(ClockSyncTest, UnwrapsThe24BitTimer) {
  ClockSync sync(0.0);
  sync.Update(16777200, 1000.0);  // 16 ms before the wrap at 2^24
  // 10 ms after the wrap: 26 ms later on the sensor.
  EXPECT_NEAR(sync.Update(10, 1000.026), 1000.026, 1e-9);
}

TEST(ClockSyncTest, RestartsAfterATimerReset) {
  ClockSync sync(0.0);
  sync.Update(50000, 1000.0);
  sync.Update(50100, 1000.1);
  // The timer went back to 20 ms (RS): start over from this receipt.
  EXPECT_DOUBLE_EQ(sync.Update(20, 1000.5), 1000.5);
  EXPECT_NEAR(sync.Update(120, 1000.6), 1000.6, 1e-9);
}

}  // namespace
}  // namespace urg
}  // namespace bayes_imitation
