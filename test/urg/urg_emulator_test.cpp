#include "bayes_imitation/urg/urg_emulator.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <string>

#include "urg_test_util.h"

namespace bayes_imitation {
namespace urg {
namespace {

TEST(UrgEmulatorTest, SceneIsTheRoom) {
  EXPECT_EQ(UrgEmulator::SceneRangeMm(384), 2000u);
  EXPECT_EQ(UrgEmulator::SceneRangeMm(640), 1500u);
  EXPECT_EQ(UrgEmulator::SceneRangeMm(128), 1200u);
  EXPECT_EQ(UrgEmulator::SceneRangeMm(252), 1u);  // black patch
  EXPECT_EQ(UrgEmulator::SceneRangeMm(43), 0u);   // before AMIN
  EXPECT_EQ(UrgEmulator::SceneRangeMm(726), 0u);  // after AMAX
}

TEST(UrgEmulatorTest, ControlCommands) {
  UrgEmulator emulator({});
  std::string message;
  EXPECT_TRUE(emulator.ApplyControlCommand("bad_checksum 3", &message)) << message;
  EXPECT_TRUE(emulator.ApplyControlCommand("truncate", &message)) << message;
  EXPECT_TRUE(emulator.ApplyControlCommand("garbage 2", &message)) << message;
  EXPECT_TRUE(emulator.ApplyControlCommand("silence 0.5", &message)) << message;
  EXPECT_TRUE(emulator.ApplyControlCommand("disconnect 1", &message)) << message;
  EXPECT_FALSE(emulator.ApplyControlCommand("explode", &message));
  EXPECT_NE(message.find("unknown command 'explode'"), std::string::npos) << message;
  EXPECT_FALSE(emulator.ApplyControlCommand("silence soon", &message));
  EXPECT_FALSE(emulator.ApplyControlCommand("silence -1", &message));
  EXPECT_FALSE(emulator.ApplyControlCommand("silence 1 2", &message));
  EXPECT_FALSE(emulator.ApplyControlCommand("", &message));
}

TEST(UrgEmulatorTest, LinkFollowsTheDeviceAcrossAReplug) {
  TempDir dir;
  UrgEmulatorOptions options;
  options.link_path = dir.path() + "/urg";
  UrgEmulator emulator(options);
  std::string error;
  ASSERT_TRUE(emulator.Start(&error)) << error;
  const std::string first = emulator.SlavePath();
  EXPECT_EQ(first.rfind("/dev/pts/", 0), 0u) << first;
  char target[256] = {};
  ASSERT_GT(::readlink(options.link_path.c_str(), target, sizeof(target) - 1), 0);
  EXPECT_EQ(std::string(target), first);

  emulator.InjectFault(UrgFault::kDisconnect, 0.5);
  // While unplugged the link is gone; afterwards it names the new device.
  ASSERT_TRUE(WaitUntil([&] { return emulator.devices_created() == 2; }));
  const std::string second = emulator.SlavePath();
  char target2[256] = {};
  ASSERT_GT(::readlink(options.link_path.c_str(), target2, sizeof(target2) - 1), 0);
  EXPECT_EQ(std::string(target2), second);
  emulator.Stop();
  EXPECT_NE(::access(options.link_path.c_str(), F_OK), 0);  // removed at stop
}

}  // namespace
}  // namespace urg
}  // namespace bayes_imitation
