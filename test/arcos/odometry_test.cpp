// Odometry from the SIP's wrapping counters, against hand-computed poses.

#include <gtest/gtest.h>

#include <cmath>

#include "bayes_imitation/arcos/arcos_params.h"
#include "bayes_imitation/arcos/odometry.h"

namespace bayes_imitation {
namespace arcos {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(OdometryWrap, ShorterWayRound) {
  // 15-bit x: 32760 -> 5 is 5 + 32768 - 32760 = +13, not -32755.
  EXPECT_EQ(OdometryIntegrator::WrappedDelta(32760, 5, 15), 13);
  EXPECT_EQ(OdometryIntegrator::WrappedDelta(5, 32760, 15), -13);
  EXPECT_EQ(OdometryIntegrator::WrappedDelta(100, 160, 15), 60);
  // 12-bit heading: 4090 -> 6 is +12 units.
  EXPECT_EQ(OdometryIntegrator::WrappedDelta(4090, 6, 12), 12);
  EXPECT_EQ(OdometryIntegrator::WrappedDelta(6, 4090, 12), -12);
}

TEST(Odometry, ContinuousAcrossTheCounterWrap) {
  ArcosParams p;  // dist 1.0 mm, angle 0.001534 rad per unit
  OdometryIntegrator odo(p);
  odo.Update(32700, 0, 0);  // baseline: the pose starts at 0, 0, 0
  EXPECT_DOUBLE_EQ(odo.pose().x_mm, 0.0);
  odo.Update(32767, 0, 0);  // +67 mm
  odo.Update(40, 0, 0);     // +41 mm across the wrap (32768 - 32767 + 40)
  EXPECT_DOUBLE_EQ(odo.pose().x_mm, 108.0);
  EXPECT_DOUBLE_EQ(odo.pose().y_mm, 0.0);
}

TEST(Odometry, HeadingWrapsAndRotatesTheFrame) {
  ArcosParams p;
  OdometryIntegrator odo(p);
  odo.Update(0, 0, 4090);
  odo.Update(0, 0, 6);  // +12 units = 12 * 0.001534 rad = 1.05469 deg
  EXPECT_NEAR(odo.pose().theta_deg, 12 * 0.001534 * 180 / kPi, 1e-9);
  // The pose's frame has the robot's heading at the first SIP as its x axis.
  // A robot at 1024 units (1024 * 0.001534 = 1.570816 rad in its own frame)
  // that moves 100 mm along its own y moves straight ahead: in our frame the
  // change (0, 100) turns by -1.570816 rad: x = 100 sin(1.570816),
  // y = 100 cos(1.570816).
  OdometryIntegrator odo2(p);
  odo2.Update(0, 0, 1024);
  odo2.Update(0, 100, 1024);
  EXPECT_NEAR(odo2.pose().x_mm, 100.0 * std::sin(1.570816), 1e-9);
  EXPECT_NEAR(odo2.pose().y_mm, 100.0 * std::cos(1.570816), 1e-9);
  EXPECT_NEAR(odo2.pose().theta_deg, 0.0, 1e-12);
}

TEST(Odometry, RebaseKeepsThePoseAcrossAReconnect) {
  ArcosParams p;
  OdometryIntegrator odo(p);
  odo.Update(1000, 1000, 0);
  odo.Update(1500, 1000, 0);  // 500 mm ahead
  odo.Update(1500, 1000, 1024);  // turned left: 1024 units = 89.99 deg
  const double heading = 1024 * 0.001534 * 180 / kPi;
  EXPECT_NEAR(odo.pose().theta_deg, heading, 1e-9);
  // The robot restarts: counters back to zero; a new connection.
  odo.Rebase();
  odo.Update(0, 0, 0);
  EXPECT_DOUBLE_EQ(odo.pose().x_mm, 500.0);
  EXPECT_NEAR(odo.pose().theta_deg, heading, 1e-9);
  // 200 mm along the restarted robot's x: in our frame, along our heading.
  odo.Update(200, 0, 0);
  const double h = heading * kPi / 180;
  EXPECT_NEAR(odo.pose().x_mm, 500.0 + 200 * std::cos(h), 1e-9);
  EXPECT_NEAR(odo.pose().y_mm, 200 * std::sin(h), 1e-9);
  odo.Reset();
  EXPECT_DOUBLE_EQ(odo.pose().x_mm, 0.0);
}

TEST(Odometry, DistConvFactorScales) {
  ArcosParams p;
  p.dist_conv_factor = 0.485;  // ARIA's p3dx.p for the older P2OS controller
  OdometryIntegrator odo(p);
  odo.Update(0, 0, 0);
  odo.Update(1000, 0, 0);
  EXPECT_DOUBLE_EQ(odo.pose().x_mm, 485.0);
}

TEST(ArcosParamsFile, P3dxBlockAsAriasP3dxSh) {
  const ArcosParams p = LoadArcosParams(std::string(BAYES_IMITATION_SOURCE_DIR) + "/robots/p3dx.yaml");
  EXPECT_DOUBLE_EQ(p.angle_conv_factor, 0.001534);
  EXPECT_DOUBLE_EQ(p.dist_conv_factor, 1.0);
  EXPECT_DOUBLE_EQ(p.vel_conv_factor, 1.0);
  EXPECT_DOUBLE_EQ(p.diff_conv_factor, 0.0056);
  EXPECT_DOUBLE_EQ(p.vel2_divisor, 20.0);
  EXPECT_EQ(p.subclass, "p3dx-sh");
  ASSERT_EQ(p.sonars.size(), 16u);
  EXPECT_DOUBLE_EQ(p.sonars[3].x_mm, 166);
  EXPECT_DOUBLE_EQ(p.sonars[11].heading_deg, -170);
}

TEST(ArcosParamsFile, ErrorsNameFileLineAndKey) {
  const std::string dir = ::testing::TempDir();
  auto write = [&](const std::string& name, const std::string& text) {
    const std::string path = dir + "/" + name;
    FILE* f = std::fopen(path.c_str(), "w");
    std::fputs(text.c_str(), f);
    std::fclose(f);
    return path;
  };
  const std::string good =
      "arcos:\n  angle_conv_factor: 0.001534\n  dist_conv_factor: 1\n  vel_conv_factor: 1\n"
      "  range_conv_factor: 1\n  diff_conv_factor: 0.0056\n  vel2_divisor: 20\n"
      "  class: Pioneer\n  subclass: p3dx-sh\n  sonars: []\n";
  EXPECT_NO_THROW(LoadArcosParams(write("good.yaml", good)));
  try {
    LoadArcosParams(write("extra.yaml", good + "  colour: red\n"));
    FAIL();
  } catch (const ArcosParamsError& e) {
    EXPECT_NE(std::string(e.what()).find("extra.yaml:11: arcos.colour: unknown key"), std::string::npos)
        << e.what();
  }
  std::string bad = good;
  bad.replace(bad.find("20"), 2, "-3");
  try {
    LoadArcosParams(write("bad.yaml", bad));
    FAIL();
  } catch (const ArcosParamsError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:7: arcos.vel2_divisor: must be in"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(LoadArcosParams(write("none.yaml", "name: x\n")), ArcosParamsError);
  EXPECT_THROW(LoadArcosParams(dir + "/missing.yaml"), ArcosParamsError);
}

}  // namespace
}  // namespace arcos
}  // namespace bayes_imitation
