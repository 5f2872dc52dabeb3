// The emulated ARCOS spoken to byte by byte, as the protocol says a robot
// answers (so the driver tests below rest on a checked robot).

#include <gtest/gtest.h>

#include <cmath>

#include "arcos_test_util.h"
#include "bayes_imitation/arcos/arcos_codec.h"
#include "bayes_imitation/serial/serial_port.h"

namespace bayes_imitation {
namespace arcos {
namespace {

using Clock = std::chrono::steady_clock;

// A hand-driven client: writes packets, reads packets.
class RawClient {
 public:
  explicit RawClient(const std::string& path) {
    std::string error;
    port_ = serial::SerialPort::Open(path, 9600, &error);
    if (!port_) throw std::runtime_error(error);
  }
  void Send(const std::string& packet) {
    std::string error;
    ASSERT_TRUE(port_->Write(packet, &error)) << error;
  }
  // The next packet's data within `timeout_s`, or "" if none.
  std::string Next(double timeout_s = 2.0) {
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(timeout_s));
    std::string data;
    while (!framer_.Next(&data, Clock::now())) {
      std::string bytes, error;
      if (port_->ReadBytes(deadline, &bytes, &error) != serial::ReadStatus::kLine) return "";
      framer_.Feed(bytes, Clock::now());
    }
    return data;
  }
  // The next SIP (skipping anything else).
  StandardSip NextSip() {
    for (int i = 0; i < 50; ++i) {
      const std::string data = Next();
      std::string error;
      if (!data.empty() && IsStandardSip(static_cast<uint8_t>(data[0]))) {
        auto sip = DecodeSip(data, &error);
        if (sip) return *sip;
      }
    }
    ADD_FAILURE() << "no SIP";
    return {};
  }
  void Handshake() {
    Send(CommandPacket(cmd::kSync0));
    ASSERT_EQ(Next(), std::string(1, '\0'));
    Send(CommandPacket(cmd::kSync1));
    ASSERT_EQ(Next(), std::string(1, '\1'));
    Send(CommandPacket(cmd::kSync2));
    const std::string reply = Next();
    std::string error;
    const auto id = DecodeSync2Reply(reply, &error);
    ASSERT_TRUE(id) << error;
    EXPECT_EQ(id->robot_class, "Pioneer");
    EXPECT_EQ(id->subclass, "p3dx-sh");
    Send(CommandPacket(cmd::kOpen));
  }

 private:
  std::unique_ptr<serial::SerialPort> port_;
  PacketFramer framer_;
};

TEST(ArcosEmulator, SyncEchoesAndOpenStartsSips) {
  EmulatedRobot robot;
  RawClient client(robot.link());
  // Out of order (SYNC1 first) gets no echo.
  client.Send(CommandPacket(cmd::kSync1));
  EXPECT_EQ(client.Next(0.3), "");
  client.Handshake();
  const StandardSip sip = client.NextSip();
  EXPECT_FALSE(sip.motors_enabled());  // disabled after OPEN
  EXPECT_EQ(sip.type, kSipStopped);
  EXPECT_EQ(sip.battery, 125);
  EXPECT_EQ(sip.sonars.size(), 8u);
  EXPECT_EQ(robot.emulator().Counters().opens, 1);
}

TEST(ArcosEmulator, DrivesWithinTheLimitsAndItsWatchdogStops) {
  EmulatedRobot robot;
  RawClient client(robot.link());
  client.Handshake();
  client.Send(IntCommandPacket(cmd::kEnable, 1));
  client.Send(IntCommandPacket(cmd::kSetV, 300));
  client.Send(IntCommandPacket(cmd::kVel, 500));  // above SETV: 300
  const auto last_packet = Clock::now();
  ASSERT_TRUE(WaitUntil([&] { return client.NextSip().left_vel >= 295; }, 10));
  const StandardSip moving = client.NextSip();
  EXPECT_EQ(moving.type, kSipMoving);
  EXPECT_TRUE(moving.motors_enabled());
  EXPECT_NEAR(moving.left_vel, 300, 2);
  EXPECT_NEAR(moving.right_vel, 300, 2);
  EXPECT_NEAR(robot.emulator().Counters().max_vel_mm_s, 300, 1e-9);
  // No packet for 2 s: the firmware stops the robot by itself.
  ASSERT_TRUE(WaitUntil([&] { return robot.emulator().Counters().watchdog_stops == 1; }, 10));
  EXPECT_GE(std::chrono::duration<double>(Clock::now() - last_packet).count(), 1.9);
  ASSERT_TRUE(WaitUntil([&] { return client.NextSip().type == kSipStopped; }, 10));
}

TEST(ArcosEmulator, OdometryCountersWrapAt15Bits) {
  EmulatedRobot robot([](ArcosEmulatorOptions* o) { o->boot_x = 32700; });
  RawClient client(robot.link());
  client.Handshake();
  EXPECT_EQ(client.NextSip().x, 32700);
  client.Send(IntCommandPacket(cmd::kEnable, 1));
  client.Send(IntCommandPacket(cmd::kVel, 300));
  // 68 mm ahead the counter passes 32767 and goes on from 0.
  ASSERT_TRUE(WaitUntil([&] {
    client.Send(IntCommandPacket(cmd::kVel, 300));
    return client.NextSip().x < 1000;
  }, 10));
  client.Send(IntCommandPacket(cmd::kVel, 0));
}

TEST(ArcosEmulator, StallBitsOnABump) {
  // The box's east wall is 2 m ahead of the robot: drive into it.
  EmulatedRobot robot;
  RawClient client(robot.link());
  client.Handshake();
  client.Send(IntCommandPacket(cmd::kEnable, 1));
  StandardSip sip;
  ASSERT_TRUE(WaitUntil([&] {
    client.Send(IntCommandPacket(cmd::kVel, 600));
    sip = client.NextSip();
    return sip.left_stalled() && sip.right_stalled();
  }, 30));
  EXPECT_TRUE(robot.world().State().bumped);
  EXPECT_GT(robot.world().State().true_pose.x_mm, 3500);  // at the wall, x = 4000 less half the robot
  client.Send(IntCommandPacket(cmd::kVel, 0));
}

TEST(ArcosEmulator, FaultCommands) {
  EmulatedRobot robot;
  std::string message;
  EXPECT_TRUE(robot.emulator().ApplyControlCommand("bad_checksum 3", &message));
  EXPECT_TRUE(robot.emulator().ApplyControlCommand("disconnect 0.5", &message));
  EXPECT_FALSE(robot.emulator().ApplyControlCommand("explode", &message));
  EXPECT_NE(message.find("unknown command"), std::string::npos);
  EXPECT_FALSE(robot.emulator().ApplyControlCommand("silence -1", &message));
  EXPECT_FALSE(robot.emulator().ApplyControlCommand("truncate 1 2", &message));
  ASSERT_TRUE(WaitUntil([&] { return robot.emulator().Counters().devices == 2; }, 10));
}

}  // namespace
}  // namespace arcos
}  // namespace bayes_imitation
