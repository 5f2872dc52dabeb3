#include "bayes_imitation/core/io/robot_params.h"

#include <string>

#include <gtest/gtest.h>

namespace bayes_imitation {
namespace {

const std::string kSource = BAYES_IMITATION_SOURCE_DIR;

TEST(RobotParamsTest, PaperRobotHasMobileSimLimits) {
  const RobotParams p = LoadRobotParams(kSource + "/robots/p3dx.yaml");
  EXPECT_EQ(p.name, "p3dx");
  EXPECT_EQ(p.length_mm, 300);  // paper: 30 x 30 cm
  EXPECT_EQ(p.width_mm, 300);
  EXPECT_EQ(p.max_trans_mm_s, 1000);  // MobileSim p3dx: 1.0 m/s
  EXPECT_EQ(p.max_rot_deg_s, 100);
  EXPECT_EQ(p.trans_accel_mm_s2, 300);
  EXPECT_EQ(p.trans_decel_mm_s2, 600);
  EXPECT_EQ(p.rot_accel_deg_s2, 100);
  EXPECT_EQ(p.rot_decel_deg_s2, 100);
  // URG as in the paper: 161 beams over 160 deg from -80, 20..3995 mm, 10 Hz.
  EXPECT_EQ(p.laser.beams, 161);
  EXPECT_EQ(p.laser.first_beam_deg, -80);
  EXPECT_EQ(p.laser.beam_step_deg, 1);
  EXPECT_EQ(p.laser.min_range_mm, 20);
  EXPECT_EQ(p.laser.max_range_mm, 3995);
  EXPECT_EQ(p.laser.rate_hz, 10);
  EXPECT_EQ(p.laser.noise_stddev_mm, 0);
  EXPECT_EQ(p.laser.frame, "laser");
  EXPECT_EQ(p.base_frame, "base_link");
  EXPECT_EQ(p.urdf, kSource + "/robots/../urdf/p3dx.urdf");
}

TEST(RobotParamsTest, AriaRobotHasP3dxPSize) {
  const RobotParams p = LoadRobotParams(kSource + "/robots/p3dx_aria.yaml");
  EXPECT_EQ(p.length_mm, 511);  // ARIA params/p3dx.p
  EXPECT_EQ(p.width_mm, 425);
}

void ExpectError(const std::string& file, const std::string& expected) {
  const std::string path = kSource + "/test/sim/invalid_robots/" + file;
  try {
    LoadRobotParams(path);
    FAIL() << "expected RobotParamsError for " << path;
  } catch (const RobotParamsError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ":", 0), 0u) << what;
    EXPECT_NE(what.find(expected), std::string::npos) << what;
  }
}

// The one input error of the core: one catch (FileLineError) handles robot,
// model and log files, and the parts of the message are there to read.
TEST(RobotParamsTest, ErrorsAreFileLineErrors) {
  const std::string path = kSource + "/test/sim/invalid_robots/too_fast.yaml";
  try {
    LoadRobotParams(path);
    FAIL() << "expected an error for " << path;
  } catch (const FileLineError& e) {
    EXPECT_NE(dynamic_cast<const RobotParamsError*>(&e), nullptr);
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 5);
    EXPECT_EQ(e.field(), "limits.max_trans_mm_s");
  }
  try {
    LoadRobotParams(kSource + "/test/sim/invalid_robots/duplicate_key.yaml");
    FAIL() << "expected an error";
  } catch (const RobotParamsError& e) {
    EXPECT_EQ(e.line(), 7);
    EXPECT_EQ(e.field(), "(yaml)");
  }
}

TEST(RobotParamsTest, ErrorsNameFileLineAndKey) {
  ExpectError("unknown_limit.yaml", ":11: limits.jerk_mm_s3: unknown key");
  ExpectError("missing_rate.yaml", ":14: laser.rate_hz: missing");
  ExpectError("too_fast.yaml", ":5: limits.max_trans_mm_s: must be in [1, 2200], got 3000");
  ExpectError("no_such_file.yaml", ":0: (file): cannot open");
  // yaml-cpp would keep one of the two silently (issue 15).
  ExpectError("duplicate_key.yaml", ":7: (yaml): duplicate key 'max_rot_deg_s'");
  ExpectError("", ":0: (file): is a directory, not a file");
}

}  // namespace
}  // namespace bayes_imitation
