// PolicyLoop drives the real-robot path exactly as it drives the simulator:
// the URG driver and the ARCOS base driver over pseudo-terminals, both
// devices emulated in one world (as arcos_emulator --urg-link).

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "arcos_test_util.h"
#include "../common/constant_policy.h"
#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/arcos/arcos_driver.h"
#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/core/inference/policy.h"
#include "bayes_imitation/core/learning/cell_table.h"
#include "bayes_imitation/core/runtime/session.h"
#include "bayes_imitation/hal/policy_loop.h"
#include "bayes_imitation/urg/urg_driver.h"
#include "bayes_imitation/urg/urg_emulator.h"

namespace bayes_imitation {
namespace arcos {
namespace {

using testing_util::ConstantPolicy;

TEST(PolicyLoopOnTheRobotPath, DrivesTheEmulatedP3dxFromUrgScans) {
  EmulatedRobot robot;
  const std::string urg_link = robot.link() + "_urg";
  urg::UrgEmulatorOptions urg_options;
  urg_options.link_path = urg_link;
  RobotWorld* world = &robot.world();
  urg_options.scene_source = [world] { return world->UrgRangesMm(); };
  urg::UrgEmulator laser_device(urg_options);
  std::string error;
  ASSERT_TRUE(laser_device.Start(&error)) << error;

  urg::UrgDriverOptions urg_driver_options;
  urg_driver_options.serial_port = urg_link;
  urg::UrgDriver laser(urg_driver_options);
  laser.Start();
  ArcosDriverOptions base_options = WithRobotLimits(ArcosDriverOptions{}, robot.options().robot);
  base_options.port = robot.link();
  ArcosDriver base(base_options, robot.params());
  base.Start();
  ASSERT_TRUE(WaitUntil([&] { return base.Status().motors_enabled && laser.LatestScan(); }));

  // The scan the policy sees is the world's: 2000 mm to the wall ahead, less
  // the laser's mount ahead of the centre.
  const std::optional<Scan> first = laser.LatestScan();
  ASSERT_TRUE(first);
  const double ahead = first->ranges_mm[80];  // beam 80 of 161: straight ahead
  EXPECT_GT(ahead, 1700);
  EXPECT_LT(ahead, 2000);

  Session session(ConstantPolicy(), SessionOptions());
  PolicyLoop loop(&session, &laser, &base);
  const Pose2D start = robot.world().State().true_pose;
  int decisions = 0;
  ASSERT_TRUE(WaitUntil([&] {
    if (const auto step = loop.Step()) {
      ++decisions;
      EXPECT_TRUE(step->decision);
      EXPECT_TRUE(step->command);
      if (step->command) {
        EXPECT_EQ(step->command->trans_mm_s, 300);
        EXPECT_EQ(step->command->rot_deg_s, 10);
      }
    }
    return std::abs(base.GetVel() - 300) < 1.0 && std::abs(base.GetRotVel() - 10) < 0.2;
  }));
  EXPECT_GE(decisions, 8);  // one per scan at 10 Hz, over the second of acceleration
  const Pose2D now = robot.world().State().true_pose;
  EXPECT_GT(std::hypot(now.x_mm - start.x_mm, now.y_mm - start.y_mm), 100);
  base.SetVelocities(0, 0);
  laser.Stop();
  base.Stop();
  laser_device.Stop();
}

}  // namespace
}  // namespace arcos
}  // namespace bayes_imitation
