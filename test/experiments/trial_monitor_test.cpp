#include "bayes_imitation/experiments/trial_monitor.h"

#include <cmath>
#include <functional>

#include <gtest/gtest.h>

namespace bayes_imitation {
namespace experiments {
namespace {

// Goal at (1000, 0) facing south, 250 mm / 30 deg tolerance.
sim::Goal TestGoal() {
  sim::Goal goal;
  goal.pose = {1000, 0, -90};
  goal.position_tolerance_mm = 250;
  goal.heading_tolerance_deg = 30;
  return goal;
}

// Feeds a crafted trajectory (10 Hz) until decided or `until_s`.
TrialClassifier Classify(const ClassifierOptions& options, double until_s,
                    const std::function<TrialSample(double)>& at) {
  TrialClassifier classifier(TestGoal(), options);
  for (int i = 0; i <= std::lround(until_s * 10); ++i) {
    if (classifier.Update(at(i / 10.0)) != TrialOutcome::kRunning) break;
  }
  return classifier;
}

// Drives east at 100 mm/s from (0, 0) facing south (crafted), stopping at x_stop.
TrialSample Approach(double t, double x_stop, double theta = -90) {
  TrialSample s;
  s.time_s = t;
  s.pose = {std::min(100.0 * t, x_stop), 0.0, theta};
  s.route_s_mm = s.pose.x_mm;
  s.trans_mm_s = 100.0 * t < x_stop ? 100.0 : 0.0;
  return s;
}

TEST(TrialClassifierTest, StoppedInsideTheGoalIsReachedAfterTwoSeconds) {
  const TrialClassifier c = Classify({}, 60, [](double t) { return Approach(t, 1000); });
  EXPECT_EQ(c.outcome(), TrialOutcome::kGoalReached);
  // Within 50 mm of (1000, 0) from x = 950 at t = 9.5; still for 2 s at 11.5.
  EXPECT_NEAR(c.decided_time_s(), 11.5, 0.051);
}

TEST(TrialClassifierTest, JitterInPlaceStillCountsAsStopped) {
  // Sampled velocities jitter: +-20 mm and +-5 deg around the goal pose.
  const TrialClassifier c = Classify({}, 60, [](double t) {
    TrialSample s = Approach(t, 1000);
    if (t >= 10) {
      const int i = static_cast<int>(std::lround(t * 10));
      s.pose.x_mm += (i % 2 ? 20 : -20);
      s.pose.theta_deg += (i % 3 - 1) * 5.0;
      s.trans_mm_s = 150;  // jittering commands do not matter, the pose does
    }
    return s;
  });
  EXPECT_EQ(c.outcome(), TrialOutcome::kGoalReached);
}

TEST(TrialClassifierTest, PassingThroughTheGoalWithoutStoppingIsNotReached) {
  // Through the goal region at 100 mm/s (5 s inside), then stops at x = 2000.
  const TrialClassifier c = Classify({}, 60, [](double t) { return Approach(t, 2000); });
  EXPECT_EQ(c.outcome(), TrialOutcome::kStoppedAway);
  EXPECT_NEAR(c.decided_time_s(), 23.5, 0.051);  // within 50 mm of x = 2000 from t = 19.5, for 4 s
}

TEST(TrialClassifierTest, WrongHeadingAtTheGoalPositionIsStoppedAway) {
  const TrialClassifier c = Classify({}, 60, [](double t) { return Approach(t, 1000, 0.0); });
  EXPECT_EQ(c.outcome(), TrialOutcome::kStoppedAway);
}

TEST(TrialClassifierTest, BumpEndsTheTrialAndTheFirstOutcomeSticks) {
  TrialClassifier c(TestGoal(), {});
  for (int i = 0; i < 30; ++i) c.Update(Approach(i / 10.0, 1000));
  TrialSample bump = Approach(3.0, 1000);
  bump.bumped = true;
  EXPECT_EQ(c.Update(bump), TrialOutcome::kBumped);
  EXPECT_EQ(c.Update(Approach(20.0, 1000)), TrialOutcome::kBumped);
}

TEST(TrialClassifierTest, SpinningWithoutProgressIsLostAfterTwentySeconds) {
  const TrialClassifier c = Classify({}, 100, [](double t) {
    TrialSample s = Approach(t, 500);
    if (t >= 5) s.pose.theta_deg = std::remainder(30.0 * t, 360.0);  // never still
    return s;
  });
  EXPECT_EQ(c.outcome(), TrialOutcome::kLost);
  EXPECT_GT(c.decided_time_s(), 25.0);  // last progress at t = 5
  EXPECT_LT(c.decided_time_s(), 25.2);
}

TEST(TrialClassifierTest, TimeLimitIsLostForAGoalAndCompletedForALoop) {
  ClassifierOptions options;
  options.time_limit_s = 30;
  // Keeps progressing slowly (30 mm/s: 120 mm per 4 s, so not stopped) far
  // north of the goal: never reaches it.
  const auto crawl = [](double t) {
    TrialSample s;
    s.time_s = t;
    s.pose = {0.0, 10000.0 - 30.0 * t, 90};
    s.route_s_mm = 30.0 * t;
    return s;
  };
  const TrialClassifier goal = Classify(options, 100, crawl);
  EXPECT_EQ(goal.outcome(), TrialOutcome::kLost);
  EXPECT_NEAR(goal.decided_time_s(), 30.0, 1e-9);
  options.loop = true;
  const TrialClassifier loop = Classify(options, 100, crawl);
  EXPECT_EQ(loop.outcome(), TrialOutcome::kCompleted);
}

TEST(TrialClassifierTest, GoalNeedsTheMinimumTravel) {
  sim::Goal goal = TestGoal();
  goal.min_travel_mm = 5000;
  ClassifierOptions options;
  options.away_stopped_s = 100;
  options.no_progress_s = 100;
  options.time_limit_s = 30;
  TrialClassifier c(goal, options);
  for (int i = 0; i <= 300 && c.outcome() == TrialOutcome::kRunning; ++i) {
    TrialSample s = Approach(i / 10.0, 1000);
    s.travelled_mm = s.pose.x_mm;  // only 1000 mm driven
    c.Update(s);
  }
  EXPECT_EQ(c.outcome(), TrialOutcome::kLost);
}

TEST(LostDetectorTest, EachReasonByHand) {
  LostOptions options;  // 8 s, 150 mm, 450 mm, 60 mm
  LostDetector touch(options, 0.0, 0.0);
  EXPECT_EQ(touch.Update(0.1, 10, 0, 200), LostReason::kNone);
  EXPECT_EQ(touch.Update(0.2, 20, 0, 59), LostReason::kAboutToTouch);
  LostDetector off(options, 0.0, 0.0);
  EXPECT_EQ(off.Update(0.1, 10, 449, 200), LostReason::kNone);
  EXPECT_EQ(off.Update(0.2, 20, 451, 200), LostReason::kOffRoute);
  LostDetector stall(options, 0.0, 0.0);
  EXPECT_EQ(stall.Update(1.0, 200, 0, 200), LostReason::kNone);  // progress mark at t = 1
  EXPECT_EQ(stall.Update(8.9, 340, 0, 200), LostReason::kNone);  // +140 mm: not progress
  EXPECT_EQ(stall.Update(9.1, 340, 0, 200), LostReason::kNoProgress);
}

}  // namespace
}  // namespace experiments
}  // namespace bayes_imitation
