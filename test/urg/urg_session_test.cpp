// A full SCIP 2.0 session over a real pseudo-terminal against the emulator.

#include "bayes_imitation/urg/urg_session.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "bayes_imitation/urg/serial_port.h"
#include "bayes_imitation/urg/urg_emulator.h"
#include "urg_test_util.h"

namespace bayes_imitation {
namespace urg {
namespace {

constexpr double kTimeoutS = 5.0;  // generous: the machine is loaded

class UrgSessionTest : public ::testing::Test {
 protected:
  void Open(bool scip1) {
    UrgEmulatorOptions options;
    options.boot_in_scip1 = scip1;
    emulator_ = std::make_unique<UrgEmulator>(options);
    std::string error;
    ASSERT_TRUE(emulator_->Start(&error)) << error;
    port_ = SerialPort::Open(emulator_->SlavePath(), 115200, &error);
    ASSERT_TRUE(port_) << error;
    session_ = std::make_unique<UrgSession>(port_.get(), kTimeoutS);
  }

  std::unique_ptr<UrgEmulator> emulator_;
  std::unique_ptr<SerialPort> port_;
  std::unique_ptr<UrgSession> session_;
};

ScanRequest FullRequest(bool continuous) {
  ScanRequest r;
  r.continuous = continuous;
  r.start_step = 44;
  r.end_step = 725;
  r.cluster = 1;
  return r;
}

// Values of a full 44..725 scan at hand-calculated steps.
void ExpectRoom(const std::vector<uint32_t>& v) {
  ASSERT_EQ(v.size(), 682u);
  EXPECT_EQ(v[384 - 44], 2000u);  // straight ahead: front wall
  EXPECT_EQ(v[640 - 44], 1500u);  // +90 deg: left wall
  EXPECT_EQ(v[128 - 44], 1200u);  // -90 deg: right wall
  EXPECT_EQ(v[512 - 44], 2121u);  // +45 deg: 1500 * sqrt(2) = 2121.3
  EXPECT_EQ(v[156 - 44], 1218u);  // -80.16 deg: 1200 / sin(80.16 deg) = 1217.9
  EXPECT_EQ(v[250 - 44], 1u);     // black patch: error code 1 (low intensity)
  EXPECT_EQ(v[254 - 44], 1u);
  for (int step = 44; step <= 725; ++step) {
    if (step >= 250 && step <= 254) continue;
    EXPECT_NEAR(v[step - 44], RoomRangeMm(step), 0.5 + 1e-9) << "step " << step;
  }
}

TEST_F(UrgSessionTest, SwitchesFromScip11AndReadsTheDevice) {
  Open(/*scip1=*/true);
  bool switched = false;
  UrgResult r = session_->EnterScip2(&switched);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(switched);
  // A second probe finds SCIP 2.0 already active.
  r = session_->EnterScip2(&switched);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_FALSE(switched);

  VersionInfo version;
  r = session_->ReadVersion(&version);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(version.vendor, "Hokuyo Automatic Co.,Ltd.");
  EXPECT_EQ(version.product, "SOKUIKI Sensor URG-04LX");
  EXPECT_EQ(version.protocol, "SCIP 2.0");
  EXPECT_EQ(version.serial, "H0614967");
  EXPECT_EQ(version.bad_checksum_lines, 0);

  UrgParameters p;
  r = session_->ReadParameters(&p);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(p.ares, 1024);
  EXPECT_EQ(p.amin, 44);
  EXPECT_EQ(p.amax, 725);
  EXPECT_EQ(p.afrt, 384);
  EXPECT_EQ(p.dmin_mm, 20);
  EXPECT_EQ(p.dmax_mm, 5600);
  EXPECT_EQ(p.scan_rpm, 600);

  SensorState state;
  r = session_->ReadState(&state);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(state.laser, "OFF");
  EXPECT_EQ(state.status, "Sensor works well.");
}

TEST_F(UrgSessionTest, LeavesTimeAdjustMode) {
  Open(false);
  // An earlier user left the sensor in time-adjust mode (TM0): QT answers 0E.
  std::string error, line;
  ASSERT_TRUE(port_->Write("TM0\n", &error)) << error;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  std::vector<std::string> reply;
  while (port_->ReadLine(deadline, &line, &error) == ReadStatus::kLine && !line.empty()) {
    reply.push_back(line);
  }
  ASSERT_EQ(reply, (std::vector<std::string>{"TM0", "00P"}));
  bool switched = true;
  const UrgResult r = session_->EnterScip2(&switched);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_FALSE(switched);
  UrgParameters p;
  EXPECT_TRUE(session_->ReadParameters(&p).ok());
}

TEST_F(UrgSessionTest, SingleScanNeedsTheLaser) {
  Open(false);
  RawScan scan;
  UrgResult r = session_->SingleScan(FullRequest(false), &scan);
  EXPECT_EQ(r.code, UrgResult::Code::kDeviceError);
  EXPECT_NE(r.message.find("laser is off (10)"), std::string::npos) << r.message;
  ASSERT_TRUE(session_->LaserOn().ok());
  ASSERT_TRUE(session_->LaserOn().ok());  // "already on" (02) is fine
  r = session_->SingleScan(FullRequest(false), &scan);
  ASSERT_TRUE(r.ok()) << r.message;
  ExpectRoom(scan.values.values_mm);
  SensorState state;
  ASSERT_TRUE(session_->ReadState(&state).ok());
  EXPECT_EQ(state.laser, "ON");
}

TEST_F(UrgSessionTest, FiftyContinuousScansWithTheRightValues) {
  Open(false);
  bool switched;
  ASSERT_TRUE(session_->EnterScip2(&switched).ok());
  UrgResult r = session_->StartScanning(FullRequest(true));
  ASSERT_TRUE(r.ok()) << r.message;
  uint32_t first_stamp = 0, last_stamp = 0;
  for (int i = 0; i < 50; ++i) {
    RawScan scan;
    r = session_->ReadScan(&scan);
    ASSERT_TRUE(r.ok()) << "scan " << i << ": " << r.message;
    ExpectRoom(scan.values.values_mm);
    // Time stamps never go back (two late scans may share a millisecond).
    if (i > 0) {
      EXPECT_GE(scan.values.timestamp_ms, last_stamp);
    } else {
      first_stamp = scan.values.timestamp_ms;
    }
    last_stamp = scan.values.timestamp_ms;
  }
  EXPECT_GT(last_stamp, first_stamp);
  // QT stops the stream even with scans still in flight.
  r = session_->LaserOff();
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_TRUE(session_->Reset().ok());
}

TEST_F(UrgSessionTest, ClustersReportTheirSmallestValidValue) {
  Open(false);
  ScanRequest request = FullRequest(true);
  request.cluster = 3;
  ASSERT_TRUE(session_->StartScanning(request).ok());
  RawScan scan;
  UrgResult r = session_->ReadScan(&scan);
  ASSERT_TRUE(r.ok()) << r.message;
  const auto& v = scan.values.values_mm;
  ASSERT_EQ(v.size(), 228u);
  // Cluster 113 holds steps 383..385: the front wall, 2000 mm at 384.
  EXPECT_EQ(v[113], 2000u);
  // Cluster 69 holds steps 251..253, all in the black patch: error code 1.
  EXPECT_EQ(v[69], 1u);
  // Cluster 68 holds 248..250: 250 is an error, the smallest valid is at 248.
  EXPECT_EQ(v[68], static_cast<uint32_t>(std::lround(RoomRangeMm(248))));
}

TEST_F(UrgSessionTest, TwoCharacterStreamOfThreeScans) {
  Open(false);
  ScanRequest request = FullRequest(true);
  request.chars_per_value = 2;  // MS: 12-bit values, enough for a 2.5 m room
  request.scan_count = 3;
  ASSERT_TRUE(session_->StartScanning(request).ok());
  for (int i = 0; i < 3; ++i) {
    RawScan scan;
    const UrgResult r = session_->ReadScan(&scan);
    ASSERT_TRUE(r.ok()) << "scan " << i << ": " << r.message;
    ExpectRoom(scan.values.values_mm);
  }
  RawScan scan;
  EXPECT_EQ(session_->ReadScan(&scan).code, UrgResult::Code::kTimeout);  // only 3 requested
}

TEST_F(UrgSessionTest, ScanParametersOutOfRangeAreDeviceErrors) {
  Open(false);
  ScanRequest request = FullRequest(true);
  request.end_step = 800;
  UrgResult r = session_->StartScanning(request);
  EXPECT_EQ(r.code, UrgResult::Code::kDeviceError);
  EXPECT_NE(r.message.find("end step out of range (04)"), std::string::npos) << r.message;
}

TEST_F(UrgSessionTest, BadChecksumDropsOnlyThatScan) {
  Open(false);
  ASSERT_TRUE(session_->StartScanning(FullRequest(true)).ok());
  RawScan scan;
  ASSERT_TRUE(session_->ReadScan(&scan).ok());
  emulator_->InjectFault(UrgFault::kBadChecksum, 1);
  // Within a few scans exactly one is dropped, the rest decode.
  int dropped = 0;
  for (int i = 0; i < 5; ++i) {
    const UrgResult r = session_->ReadScan(&scan);
    if (r.code == UrgResult::Code::kChecksum) {
      ++dropped;
    } else {
      ASSERT_TRUE(r.ok()) << r.message;
      ExpectRoom(scan.values.values_mm);
    }
  }
  EXPECT_EQ(dropped, 1);
}

TEST_F(UrgSessionTest, TruncatedLineAndGarbageDropOneScanEach) {
  Open(false);
  ASSERT_TRUE(session_->StartScanning(FullRequest(true)).ok());
  RawScan scan;
  ASSERT_TRUE(session_->ReadScan(&scan).ok());
  emulator_->InjectFault(UrgFault::kTruncated, 1);
  emulator_->InjectFault(UrgFault::kGarbage, 2);
  int dropped = 0;
  for (int i = 0; i < 6; ++i) {
    const UrgResult r = session_->ReadScan(&scan);
    if (r.code == UrgResult::Code::kChecksum || r.code == UrgResult::Code::kMalformed) {
      ++dropped;
    } else {
      ASSERT_TRUE(r.ok()) << r.message;
      ExpectRoom(scan.values.values_mm);
    }
  }
  EXPECT_EQ(dropped, 2);  // the garbage block and the truncated scan
}

TEST_F(UrgSessionTest, SilenceIsATimeout) {
  Open(false);
  UrgSession quick(port_.get(), 0.3);
  emulator_->InjectFault(UrgFault::kSilence, 3.0);
  bool switched;
  // The emulator may need a moment to start its silence; it then lasts 3 s.
  ASSERT_TRUE(WaitUntil([&] {
    return quick.EnterScip2(&switched).code == UrgResult::Code::kTimeout;
  }, 3.0));
}

TEST_F(UrgSessionTest, UnplugIsAnIoError) {
  Open(false);
  ASSERT_TRUE(session_->StartScanning(FullRequest(true)).ok());
  emulator_->InjectFault(UrgFault::kDisconnect, 1.0);
  RawScan scan;
  UrgResult r;
  for (int i = 0; i < 20; ++i) {
    r = session_->ReadScan(&scan);
    if (!r.ok()) break;
  }
  EXPECT_EQ(r.code, UrgResult::Code::kIoError) << r.message;
}

}  // namespace
}  // namespace urg
}  // namespace bayes_imitation
