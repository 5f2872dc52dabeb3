// The one runtime step (core/runtime): the run clock (RunClock), and the
// Session's takeover, pause, limits, watchdog and recording. Expected values
// by hand from the options.
#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/core/runtime/session.h"

#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "bayes_imitation/core/learning/cell_table.h"
#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/core/runtime/run_clock.h"
#include "core_test_util.h"
#include "../common/constant_policy.h"

namespace bayes_imitation {
namespace {

using testing_util::FarScan;

TEST(RunClockTest, ARunStartsAtTheFirstStepAGapOrTimeGoingBack) {
  RunClock clock(1.0);
  StepContext c = clock.Next(10.0, Pose2D{1.0, 2.0, 3.0});
  EXPECT_TRUE(clock.new_run());
  EXPECT_FALSE(c.previous);
  EXPECT_DOUBLE_EQ(c.run_time_s, 0.0);
  ASSERT_TRUE(c.odometry);
  EXPECT_DOUBLE_EQ(c.odometry->x_mm, 1.0);
  clock.Act({100.0, 5.0});
  clock.Act({120.0, 6.0});  // a command between steps: the later one is in force
  c = clock.Next(10.5);
  EXPECT_FALSE(clock.new_run());
  ASSERT_TRUE(c.previous);
  EXPECT_DOUBLE_EQ(c.previous->trans_mm_s, 120.0);
  EXPECT_DOUBLE_EQ(c.run_time_s, 0.5);
  EXPECT_FALSE(c.odometry);
  c = clock.Next(11.5);  // 1.0 s: not more than the gap
  EXPECT_FALSE(clock.new_run());
  EXPECT_TRUE(c.previous) << "no Act since: the same action is still in force";
  EXPECT_DOUBLE_EQ(c.run_time_s, 1.5);
  clock.Act({50.0, 0.0});
  c = clock.Next(12.6);  // 1.1 s: a new run
  EXPECT_TRUE(clock.new_run());
  EXPECT_FALSE(c.previous) << "the action before a gap is not this run's";
  EXPECT_DOUBLE_EQ(c.run_time_s, 0.0);
  EXPECT_DOUBLE_EQ(clock.run_start_s(), 12.6);
  c = clock.Next(12.0);  // time goes back: a new run
  EXPECT_TRUE(clock.new_run());
  EXPECT_DOUBLE_EQ(c.run_time_s, 0.0);
  EXPECT_DOUBLE_EQ(kRunGapS, 1.0);
}

using testing_util::ConstantPolicy;

SessionOptions Limited() {
  SessionOptions options;
  VelocityLimits limits;  // 1000 mm/s, 100 deg/s; 300 / 600 mm/s^2, 100 / 100 deg/s^2
  options.limits = limits;
  options.arbiter.scan_timeout_s = 0.5;
  options.arbiter.takeover_quiet_s = 2.0;
  return options;
}

class Keep : public StepRecorderInterface {
 public:
  void Record(const RecordedStep& step) override {
    times.push_back(step.time_s);
    velocities.push_back(step.velocities);
  }
  std::vector<double> times;
  std::vector<Velocities> velocities;
};

StepResult StepAt(Session* session, const Scan& scan, double time_s, std::optional<double> steady_s = std::nullopt) {
  StepInput input;
  input.scan = &scan;
  input.time_s = time_s;
  input.steady_s = steady_s;
  return session->Step(input);
}

TEST(SessionTest, RampsThePolicysCommandWithDtCappedAtTheScanTimeout) {
  Session session(ConstantPolicy(), Limited());
  const Scan scan = FarScan();
  StepResult r = StepAt(&session, scan, 0.0);
  EXPECT_EQ(r.driver, Driver::kRobot);
  ASSERT_TRUE(r.command);
  // No command before: dt = the 0.5 s cap; 300 mm/s^2 * 0.5 s = 150 mm/s, 100 deg/s^2 * 0.5 s > 10.
  EXPECT_DOUBLE_EQ(r.command->trans_mm_s, 150.0);
  EXPECT_DOUBLE_EQ(r.command->rot_deg_s, 10.0);
  r = StepAt(&session, scan, 0.1);  // + 300 * 0.1
  EXPECT_NEAR(r.command->trans_mm_s, 180.0, 1e-9);
  EXPECT_NEAR(session.in_force().trans_mm_s, 180.0, 1e-9);
  r = StepAt(&session, scan, 10.0);  // long pause: dt capped at 0.5 s, 180 + 150 > 300
  EXPECT_DOUBLE_EQ(r.command->trans_mm_s, 300.0);
}

TEST(SessionTest, ANoCellScanStopsAtOnceAndResetsTheRamp) {
  Session session(ConstantPolicy(), Limited());
  const Scan far = FarScan();
  StepAt(&session, far, 0.0);
  Scan no_cell;
  no_cell.ranges_mm.fill(0.0);  // every reading an URG error code
  StepResult r = StepAt(&session, no_cell, 0.1);
  EXPECT_EQ(r.decision->source, PolicyDecision::Source::kStopNoCell);
  EXPECT_DOUBLE_EQ(r.command->trans_mm_s, 0.0);
  r = StepAt(&session, far, 0.2);  // ramps again from 0: 300 * 0.1
  EXPECT_NEAR(r.command->trans_mm_s, 30.0, 1e-9);
}

TEST(SessionTest, OperatorCommandsAreClampedTakeOverAndAreRecorded) {
  Keep keep;
  Session session(ConstantPolicy(), Limited(), &keep);
  const Scan scan = FarScan();
  StepAt(&session, scan, 0.0);
  const Velocities sent = session.OnOperatorCommand({2000.0, -150.0}, 0.05);
  EXPECT_DOUBLE_EQ(sent.trans_mm_s, 1000.0);
  EXPECT_DOUBLE_EQ(sent.rot_deg_s, -100.0);
  StepResult r = StepAt(&session, scan, 0.1);
  EXPECT_EQ(r.driver, Driver::kOperator);
  EXPECT_FALSE(r.command) << "the operator's command stays in force";
  ASSERT_TRUE(r.context.previous);
  EXPECT_DOUBLE_EQ(r.context.previous->trans_mm_s, 1000.0);
  ASSERT_EQ(keep.times.size(), 1u) << "only the operator's steps are recorded";
  EXPECT_DOUBLE_EQ(keep.velocities[0].trans_mm_s, 1000.0) << "unset recorded velocities: the command in force";
  r = StepAt(&session, scan, 2.1);  // 2.05 s after the last operator command: autonomy resumes
  EXPECT_EQ(r.driver, Driver::kRobot);
  // The ramp goes on from the operator's 1000 mm/s: down at 600 mm/s^2 for 0.5 s (capped dt).
  EXPECT_DOUBLE_EQ(r.command->trans_mm_s, 700.0);
}

TEST(SessionTest, PausedSessionsStopOnEveryScanAndWithoutPolicyTheOperatorDrives) {
  SessionOptions options = Limited();
  options.arbiter.start_paused = true;
  Session paused(ConstantPolicy(), options);
  const Scan scan = FarScan();
  StepResult r = StepAt(&paused, scan, 0.0);
  EXPECT_EQ(r.driver, Driver::kPaused);
  EXPECT_DOUBLE_EQ(r.command->trans_mm_s, 0.0);
  paused.SetAutonomyEnabled(true);
  EXPECT_EQ(StepAt(&paused, scan, 0.1).driver, Driver::kRobot);

  Keep keep;
  options.record = RecordSteps::kAll;
  Session learn(nullptr, options, &keep);
  r = StepAt(&learn, scan, 0.0);
  EXPECT_EQ(r.driver, Driver::kOperator);
  EXPECT_FALSE(r.decision);
  EXPECT_FALSE(r.command);
  EXPECT_EQ(keep.times.size(), 1u);
}

TEST(SessionTest, TheWatchdogStopsOnTheSteadyClockWhenTheSessionClockFreezes) {
  Session session(ConstantPolicy(), Limited());
  const Scan scan = FarScan();
  StepAt(&session, scan, 10.0, 100.0);  // moving at 150 mm/s
  EXPECT_FALSE(session.WatchdogStop(10.0, 100.4));
  EXPECT_TRUE(session.WatchdogStop(10.0, 100.51)) << "0.51 s of wall time with /clock frozen";
  EXPECT_DOUBLE_EQ(session.in_force().trans_mm_s, 0.0);
  EXPECT_FALSE(session.WatchdogStop(10.0, 101.0)) << "already stopped: nothing more to send";
  StepAt(&session, scan, 10.1, 101.1);  // scans again
  EXPECT_FALSE(session.WatchdogStop(10.1, 101.2));
  EXPECT_TRUE(session.WatchdogStop(10.7, 101.2)) << "the session's own clock still counts";
}

}  // namespace
}  // namespace bayes_imitation
