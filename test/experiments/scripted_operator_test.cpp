#include "bayes_imitation/experiments/scripted_operator.h"

#include <random>
#include <string>

#include <gtest/gtest.h>

#include "bayes_imitation/experiments/operator_drive.h"
#include "bayes_imitation/sim/simulator.h"

namespace bayes_imitation {
namespace experiments {
namespace {

const std::string kSource = BAYES_IMITATION_SOURCE_DIR;

sim::WorldSpec World(const std::string& name) { return sim::LoadWorld(kSource + "/worlds/" + name + ".yaml"); }

void ExpectReachesGoal(const sim::WorldSpec& world, const OperatorDriveResult& r) {
  EXPECT_TRUE(r.finished);
  EXPECT_EQ(r.bumps, 0);
  EXPECT_GT(r.min_clearance_mm, 0.0);
  EXPECT_TRUE(sim::WithinGoal(world.goal, r.end)) << r.end.x_mm << " " << r.end.y_mm << " " << r.end.theta_deg;
  // A careful operator stays close to its route.
  EXPECT_LT(r.max_lateral_mm, 450.0);
}

// The teacher must not fail: from q0 and from varied starts of each goal
// world it stops at qf facing the wall, with noise and reaction delay on.
TEST(ScriptedOperatorTest, ReachesTheGoalFromQ0AndVariedStarts) {
  for (const std::string name : {"scenario1", "scenario2"}) {
    SCOPED_TRACE(name);
    const sim::WorldSpec world = World(name);
    OperatorOptions options;
    options.seed = 7;
    ExpectReachesGoal(world, DriveWithOperator(world, options));
    sim::Simulator sampler(world, sim::SimOptions());
    std::mt19937_64 rng(11);
    for (int k = 0; k < 8; ++k) {
      SCOPED_TRACE(k);
      const std::optional<Pose2D> start = sampler.SampleStartPose(world.start_regions.front(), &rng);
      ASSERT_TRUE(start.has_value());
      options.seed = 100 + k;
      ExpectReachesGoal(world, DriveWithOperator(world, options, start, k));
    }
  }
}

TEST(ScriptedOperatorTest, FollowsTheLeftWallForLaps) {
  const sim::WorldSpec world = World("scenario3");
  sim::Simulator sampler(world, sim::SimOptions());
  std::mt19937_64 rng(5);
  for (int k = 0; k < 4; ++k) {
    SCOPED_TRACE(k);
    std::optional<Pose2D> start;
    if (k > 0) start = sampler.SampleStartPose(world.start_regions.front(), &rng);
    OperatorOptions options;
    options.seed = k;
    const OperatorDriveResult r = DriveWithOperator(world, options, start, k, 2);
    EXPECT_TRUE(r.finished);
    EXPECT_EQ(r.bumps, 0);
    EXPECT_LT(r.max_lateral_mm, 300.0);
    // Two laps of about 10.8 m at 300 mm/s with slower corners.
    EXPECT_GT(r.time_s, 2 * 10800.0 / 300.0);
    EXPECT_LT(r.time_s, 120.0);
  }
}

// Taking over a robot that drifted against the central obstacle of scenario
// 2, nearly parallel to it and closing in (footprint 51 mm from its lower
// edge at y = 700: 480 + 150 cos 8 + 150 sin 8 = 649), the operator backs off
// turning back to the route, briefly, instead of a loop of straight back-ups
// along the edge (that once made a fifth of scenario 2's teaching data).
TEST(ScriptedOperatorTest, BacksOffAnEdgeBrieflyAndDrivesOn) {
  const sim::WorldSpec world = World("scenario2");
  OperatorOptions options;
  options.seed = 3;
  const OperatorDriveResult r = DriveWithOperator(world, options, Pose2D{2000, 480, 8});
  ExpectReachesGoal(world, r);
  EXPECT_GT(r.reversing_s, 0.0);
  EXPECT_LT(r.reversing_s, 2.0);
}

TEST(ScriptedOperatorTest, ReactionDelayKeepsWhatTheRobotDidThenActs) {
  const sim::WorldSpec world = World("box");
  const ClearanceMap clearance(world);
  const Route route({{1000, 1500}, {3000, 1500}}, false);
  sim::Goal goal = world.goal;
  goal.pose = {3000, 1500, 0};
  OperatorOptions options;
  options.reaction_delay_s = 0.3;
  options.hand_lag_s = 0.0;
  options.trans_noise_mm_s = 0.0;
  options.rot_noise_deg_s = 0.0;
  ScriptedOperator op(route, goal, &clearance, options);
  const Pose2D pose{1000, 1500, 0};
  op.TakeOver(0.0, pose, {50.0, 5.0});
  for (double t : {0.0, 0.1, 0.2}) {
    const sim::Twist2D c = op.Command(t, pose);
    EXPECT_EQ(c.trans_mm_s, 50.0) << t;
    EXPECT_EQ(c.rot_deg_s, 5.0) << t;
    EXPECT_FALSE(op.InControl(t));
  }
  // At 0.3 s the intention of t = 0 acts: straight on at cruise speed (the
  // goal is 2 m away, so the approach limit sqrt(2 * 150 * 2000) > 300).
  const sim::Twist2D c = op.Command(0.3, pose);
  EXPECT_TRUE(op.InControl(0.3));
  EXPECT_DOUBLE_EQ(c.trans_mm_s, 300.0);
  EXPECT_DOUBLE_EQ(c.rot_deg_s, 0.0);
}

}  // namespace
}  // namespace experiments
}  // namespace bayes_imitation
