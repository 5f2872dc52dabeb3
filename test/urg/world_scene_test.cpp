// The emulator's simulator-world scene: worlds/box.yaml is a 4000 x 3000 mm
// box; the robot stands at its centre (2000, 1500) facing +x, with the laser
// 100 mm ahead of base_link (urdf/p3dx.urdf), so at (2100, 1500).

#include "bayes_imitation/urg/world_scene.h"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

#include "bayes_imitation/urg/serial_port.h"
#include "bayes_imitation/urg/urg_emulator.h"
#include "bayes_imitation/urg/urg_session.h"

namespace bayes_imitation {
namespace urg {
namespace {

const std::string kBox = std::string(BAYES_IMITATION_SOURCE_DIR) + "/worlds/box.yaml";

TEST(WorldSceneTest, BoxSeenFromItsCentre) {
  const std::vector<uint32_t> ranges = WorldSceneRangesMm(kBox, "centre");
  ASSERT_EQ(ranges.size(), 769u);
  EXPECT_NEAR(ranges[384], 1900.0, 1.0);  // 4000 - 2100 ahead
  EXPECT_NEAR(ranges[640], 1500.0, 1.0);  // 3000 - 1500 to the left
  EXPECT_NEAR(ranges[128], 1500.0, 1.0);  // 1500 to the right
  EXPECT_NEAR(ranges[512], 2121.0, 1.0);  // +45 deg: 1500 * sqrt(2) = 2121.3 < 1900 * sqrt(2)
  EXPECT_EQ(ranges[43], 0u);              // before AMIN: error code 0
  EXPECT_EQ(ranges[726], 0u);             // after AMAX
}

TEST(WorldSceneTest, BadWorldThrowsNamingTheFile) {
  try {
    WorldSceneRangesMm("/nonexistent/world.yaml");
    FAIL() << "no exception";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/world.yaml"), std::string::npos)
        << e.what();
  }
}

TEST(WorldSceneTest, EmulatorAnswersWithTheWorld) {
  UrgEmulatorOptions options;
  options.scene_mm = WorldSceneRangesMm(kBox, "centre");
  UrgEmulator emulator(options);
  std::string error;
  ASSERT_TRUE(emulator.Start(&error)) << error;
  std::unique_ptr<SerialPort> port = SerialPort::Open(emulator.SlavePath(), 115200, &error);
  ASSERT_TRUE(port) << error;
  UrgSession session(port.get(), 5.0);
  ASSERT_TRUE(session.LaserOn().ok());
  ScanRequest request;
  request.continuous = false;
  request.start_step = 44;
  request.end_step = 725;
  RawScan scan;
  const UrgResult r = session.SingleScan(request, &scan);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_EQ(scan.values.values_mm.size(), 682u);
  EXPECT_EQ(scan.values.values_mm[384 - 44], options.scene_mm[384]);
  EXPECT_NEAR(scan.values.values_mm[384 - 44], 1900.0, 1.0);
}

TEST(WorldSceneTest, SceneOfTheWrongSizeIsRejected) {
  UrgEmulatorOptions options;
  options.scene_mm.assign(10, 1000);
  EXPECT_THROW(UrgEmulator emulator(options), std::invalid_argument);
}

}  // namespace
}  // namespace urg
}  // namespace bayes_imitation
