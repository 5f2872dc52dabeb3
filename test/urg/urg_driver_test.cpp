// The reconnecting driver against the emulator on a pseudo-terminal: scans,
// the HAL scan, every injected fault, unplug and replug.

#include "bayes_imitation/urg/urg_driver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <mutex>

#include "bayes_imitation/urg/urg_emulator.h"
#include "urg_test_util.h"

namespace bayes_imitation {
namespace urg {
namespace {

constexpr double kPi = 3.14159265358979323846;

class UrgDriverTest : public ::testing::Test {
 protected:
  // A 3 s read timeout keeps a stalled test machine from looking like a
  // silent sensor; the silence test stays quiet longer than that.
  void StartAll(bool scip1 = true, bool quirks = false, int error_limit = 4,
                double angle_limit_rad = 3.15, int cluster = 1) {
    UrgEmulatorOptions emulator_options;
    emulator_options.link_path = dir_.path() + "/ttyACM0";
    emulator_options.boot_in_scip1 = scip1;
    emulator_options.vv_quirks = quirks;
    emulator_ = std::make_unique<UrgEmulator>(emulator_options);
    std::string error;
    ASSERT_TRUE(emulator_->Start(&error)) << error;
    UrgDriverOptions options;
    options.serial_port = emulator_options.link_path;
    options.error_limit = error_limit;
    options.angle_min_rad = -angle_limit_rad;
    options.angle_max_rad = angle_limit_rad;
    options.cluster = cluster;
    options.read_timeout_s = 3.0;
    options.reconnect_initial_s = 0.1;
    options.reconnect_max_s = 0.5;
    driver_ = std::make_unique<UrgDriver>(options, [this](const FullScan& scan) {
      std::lock_guard<std::mutex> lock(mutex_);
      last_full_ = scan;
      ++full_scans_;
    });
    driver_->Start();
  }

  void TearDown() override {
    if (driver_) driver_->Stop();
    if (emulator_) emulator_->Stop();
  }

  // Waits for `n` more scans than now.
  bool MoreScans(int64_t n) {
    const int64_t target = driver_->Diagnostics().scans + n;
    return WaitUntil([&] { return driver_->Diagnostics().scans >= target; });
  }

  TempDir dir_;
  std::unique_ptr<UrgEmulator> emulator_;
  std::unique_ptr<UrgDriver> driver_;
  std::mutex mutex_;
  FullScan last_full_;
  int64_t full_scans_ = 0;
};

TEST_F(UrgDriverTest, StreamsFullAndPaperScans) {
  StartAll(/*scip1=*/true);
  ASSERT_TRUE(MoreScans(10));
  const UrgDiagnostics d = driver_->Diagnostics();
  EXPECT_EQ(d.state, UrgDriverState::kStreaming);
  EXPECT_TRUE(d.switched_from_scip1);
  EXPECT_EQ(d.version.product, "SOKUIKI Sensor URG-04LX");
  EXPECT_EQ(d.parameters.ares, 1024);
  EXPECT_EQ(d.connects, 1);
  EXPECT_EQ(d.dropped_checksum + d.dropped_malformed, 0);
  EXPECT_GT(d.scan_rate_hz, 0.0);

  FullScan full;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    full = last_full_;
  }
  ASSERT_EQ(full.ranges_mm.size(), 682u);
  EXPECT_NEAR(full.angle_min_rad, -119.53125 * kPi / 180, 1e-9);  // step 44
  EXPECT_NEAR(full.angle_increment_rad, 2 * kPi / 1024, 1e-12);
  EXPECT_NEAR(full.angle_max_rad, (725 - 384) * 2 * kPi / 1024, 1e-9);
  EXPECT_NEAR(full.scan_time_s, 0.1, 1e-12);          // 600 rpm
  EXPECT_NEAR(full.time_increment_s, 0.1 / 1024, 1e-12);
  EXPECT_DOUBLE_EQ(full.range_min_m, 0.02);
  EXPECT_DOUBLE_EQ(full.range_max_m, 5.6);
  EXPECT_EQ(full.ranges_mm[340], 2000u);  // step 384
  EXPECT_GT(full.stamp_s, 1e9);            // system clock

  const std::optional<Scan> scan = driver_->LatestScan();
  ASSERT_TRUE(scan.has_value());
  // Beam 80 (0 deg) is step 384; beam 0 (-80 deg) the nearest step 156
  // (1200 / sin 80.16 deg = 1217.9); beam 160 (+80 deg) step 612 (1522.4).
  EXPECT_DOUBLE_EQ(scan->ranges_mm[80], 2000.0);
  EXPECT_DOUBLE_EQ(scan->ranges_mm[0], 1218.0);
  EXPECT_DOUBLE_EQ(scan->ranges_mm[160], 1522.0);
  // -47 deg is step 250.3, in the black patch: the error code stays (invalid).
  EXPECT_DOUBLE_EQ(scan->ranges_mm[33], 1.0);
  EXPECT_GE(scan->time_s, 0.0);
}

TEST_F(UrgDriverTest, AngleLimitsAndClustersSelectSteps) {
  // +-80 deg are steps 156 and 612; clusters of 3 give ceil(457 / 3) = 153 readings,
  // each placed at the middle step of its cluster.
  StartAll(false, false, 4, 80 * kPi / 180, /*cluster=*/3);
  ASSERT_TRUE(MoreScans(3));
  FullScan full;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    full = last_full_;
  }
  ASSERT_EQ(full.ranges_mm.size(), 153u);
  EXPECT_NEAR(full.angle_min_rad, (157 - 384) * 2 * kPi / 1024, 1e-9);
  EXPECT_NEAR(full.angle_increment_rad, 3 * 2 * kPi / 1024, 1e-12);
  EXPECT_NEAR(full.time_increment_s, 3 * 0.1 / 1024, 1e-12);
  // Reading 76 covers steps 384..386: the smallest is 2000 mm straight ahead.
  EXPECT_EQ(full.ranges_mm[76], 2000u);
  const std::optional<Scan> scan = driver_->LatestScan();
  ASSERT_TRUE(scan.has_value());
  // Beam 80 (0 deg) is nearest to reading 76 (at +0.35 deg).
  EXPECT_DOUBLE_EQ(scan->ranges_mm[80], 2000.0);
  // Every paper beam lies within the +-80.16 deg view: none is out-of-view NaN.
  for (double r : scan->ranges_mm) EXPECT_FALSE(std::isnan(r));
}

TEST_F(UrgDriverTest, ToleratesTheVvQuirks) {
  StartAll(false, /*quirks=*/true);
  ASSERT_TRUE(MoreScans(3));
  const UrgDiagnostics d = driver_->Diagnostics();
  EXPECT_EQ(d.version.bad_checksum_lines, 1);
  EXPECT_EQ(d.version.unparsed_lines, 1);
  EXPECT_EQ(d.version.serial, "H0614967");
}

TEST_F(UrgDriverTest, BadChecksumDropsTheScanAndCountsIt) {
  StartAll();
  ASSERT_TRUE(MoreScans(3));
  emulator_->InjectFault(UrgFault::kBadChecksum, 2);
  ASSERT_TRUE(WaitUntil([&] { return driver_->Diagnostics().dropped_checksum == 2; }));
  ASSERT_TRUE(MoreScans(5));
  const UrgDiagnostics d = driver_->Diagnostics();
  EXPECT_EQ(d.connects, 1);  // within the error budget: no reconnect
  EXPECT_EQ(d.state, UrgDriverState::kStreaming);
  EXPECT_NE(d.last_error.find("checksum"), std::string::npos) << d.last_error;
}

TEST_F(UrgDriverTest, TruncatedLineAndGarbageAreDropped) {
  StartAll();
  ASSERT_TRUE(MoreScans(3));
  emulator_->InjectFault(UrgFault::kTruncated, 1);
  ASSERT_TRUE(WaitUntil([&] {
    const UrgDiagnostics d = driver_->Diagnostics();
    return d.dropped_checksum + d.dropped_malformed == 1;
  }));
  emulator_->InjectFault(UrgFault::kGarbage, 3);
  ASSERT_TRUE(WaitUntil([&] {
    const UrgDiagnostics d = driver_->Diagnostics();
    return d.dropped_checksum + d.dropped_malformed == 2;
  }));
  ASSERT_TRUE(MoreScans(5));
  EXPECT_EQ(driver_->Diagnostics().connects, 1);
  EXPECT_DOUBLE_EQ(driver_->LatestScan()->ranges_mm[80], 2000.0);
}

TEST_F(UrgDriverTest, ExceedingTheErrorBudgetReconnects) {
  StartAll(true, false, /*error_limit=*/2);
  ASSERT_TRUE(MoreScans(3));
  emulator_->InjectFault(UrgFault::kBadChecksum, 6);
  ASSERT_TRUE(WaitUntil([&] { return driver_->Diagnostics().connects >= 2; }));
  ASSERT_TRUE(MoreScans(5));
  EXPECT_DOUBLE_EQ(driver_->LatestScan()->ranges_mm[80], 2000.0);
}

TEST_F(UrgDriverTest, SilenceTimesOutAndReconnects) {
  StartAll();
  ASSERT_TRUE(MoreScans(3));
  emulator_->InjectFault(UrgFault::kSilence, 4.0);
  ASSERT_TRUE(WaitUntil([&] { return driver_->Diagnostics().timeouts >= 1; }));
  ASSERT_TRUE(WaitUntil([&] { return driver_->Diagnostics().connects >= 2; }));
  ASSERT_TRUE(MoreScans(5));
  EXPECT_EQ(driver_->Diagnostics().state, UrgDriverState::kStreaming);
}

TEST_F(UrgDriverTest, UnplugAndReplugResumesWithoutRestart) {
  StartAll(/*scip1=*/true);
  ASSERT_TRUE(MoreScans(3));
  emulator_->InjectFault(UrgFault::kDisconnect, 1.5);
  ASSERT_TRUE(WaitUntil([&] { return driver_->Diagnostics().io_errors >= 1; }));
  ASSERT_TRUE(WaitUntil([&] { return emulator_->devices_created() == 2; }));
  ASSERT_TRUE(WaitUntil([&] { return driver_->Diagnostics().connects >= 2; }));
  ASSERT_TRUE(MoreScans(5));
  const UrgDiagnostics d = driver_->Diagnostics();
  EXPECT_TRUE(d.switched_from_scip1);  // the new device booted in SCIP 1.1 again
  EXPECT_EQ(d.state, UrgDriverState::kStreaming);
  EXPECT_DOUBLE_EQ(driver_->LatestScan()->ranges_mm[80], 2000.0);
}

TEST_F(UrgDriverTest, RepeatedUnplugs) {
  StartAll();
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(MoreScans(2)) << "round " << i;
    const int64_t devices = emulator_->devices_created();
    emulator_->InjectFault(UrgFault::kDisconnect, 0.3);
    ASSERT_TRUE(WaitUntil([&] { return emulator_->devices_created() == devices + 1; }));
  }
  ASSERT_TRUE(MoreScans(3));
  EXPECT_GE(driver_->Diagnostics().connects, 4);
}

TEST_F(UrgDriverTest, StopWhileUnpluggedReturns) {
  StartAll();
  ASSERT_TRUE(MoreScans(2));
  emulator_->InjectFault(UrgFault::kDisconnect, 60.0);
  ASSERT_TRUE(WaitUntil([&] { return driver_->Diagnostics().io_errors >= 1; }));
  driver_->Stop();  // must not hang in the reconnect loop
  EXPECT_EQ(driver_->Diagnostics().state, UrgDriverState::kStopped);
}

TEST(UrgDriverNoDeviceTest, MissingPortKeepsRetrying) {
  TempDir dir;
  UrgDriverOptions options;
  options.serial_port = dir.path() + "/missing";
  options.reconnect_initial_s = 0.05;
  options.reconnect_max_s = 0.1;
  UrgDriver driver(options);
  driver.Start();
  ASSERT_TRUE(WaitUntil([&] { return driver.Diagnostics().connect_failures >= 2; }));
  const UrgDiagnostics d = driver.Diagnostics();
  EXPECT_NE(d.last_error.find(options.serial_port), std::string::npos) << d.last_error;
  EXPECT_FALSE(driver.LatestScan().has_value());
  driver.Stop();
}

TEST(UrgDriverOptionsTest, Validation) {
  UrgDriverOptions o;
  EXPECT_EQ(ValidateOptions(o), "");
  o.serial_baud = 9601;
  EXPECT_NE(ValidateOptions(o).find("serial_baud"), std::string::npos);
  o = {};
  o.cluster = 0;
  EXPECT_NE(ValidateOptions(o).find("cluster"), std::string::npos);
  o = {};
  o.skip = 10;
  EXPECT_NE(ValidateOptions(o).find("skip"), std::string::npos);
  o = {};
  o.angle_min_rad = 1.0;
  o.angle_max_rad = -1.0;
  EXPECT_NE(ValidateOptions(o).find("angle_min"), std::string::npos);
  o = {};
  o.error_limit = -1;
  EXPECT_NE(ValidateOptions(o).find("error_limit"), std::string::npos);
}

}  // namespace
}  // namespace urg
}  // namespace bayes_imitation
