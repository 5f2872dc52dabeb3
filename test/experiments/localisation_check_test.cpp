#include "bayes_imitation/experiments/localisation_check.h"

#include <gtest/gtest.h>

namespace bayes_imitation {
namespace experiments {
namespace {

// The bounds of issue 17: 150 mm and 10 degrees, inclusive, the heading
// difference taken across +-180.
TEST(LocalisationCheckTest, BoundsByHand) {
  const LocalisationBounds bounds;
  const Pose2D truth{1000, 1000, 175};
  EXPECT_TRUE(WithinLocalisationBounds({1090, 1120, 175}, truth, bounds));   // 3-4-5: 150 mm exactly
  EXPECT_FALSE(WithinLocalisationBounds({1091, 1120, 175}, truth, bounds));  // 150.6 mm
  EXPECT_TRUE(WithinLocalisationBounds({1000, 1000, -175}, truth, bounds));  // 10 deg across +-180
  EXPECT_FALSE(WithinLocalisationBounds({1000, 1000, -174}, truth, bounds)); // 11 deg
}

// Ten steps: 2 without an estimate (not counted), 8 with, 6 of them within
// the bounds: a share of 6 / 8 = 0.75.
TEST(LocalisationCheckTest, ShareCountsOnlyStepsWithAnEstimate) {
  LocalisationCounter counter;
  EXPECT_FALSE(counter.Share().has_value());
  const Pose2D truth{0, 0, 0};
  const Pose2D good{100, 0, 5}, far{200, 0, 0}, turned{0, 0, 20};
  const std::optional<Pose2D> steps[] = {good, good, std::nullopt, far, good, turned, std::nullopt, good, good, good};
  for (int i = 0; i < 10; ++i) counter.Add(0.1 * i, steps[i], truth);
  EXPECT_EQ(counter.steps(), 8);
  EXPECT_EQ(counter.within(), 6);
  ASSERT_TRUE(counter.Share().has_value());
  EXPECT_DOUBLE_EQ(*counter.Share(), 0.75);
  EXPECT_FALSE(counter.moved());
  EXPECT_FALSE(counter.recovery_s().has_value());
}

// Moved at 10 s; the estimate is wrong at 10.0 .. 12.4 s and right from
// 12.5 s: recovered after 2.5 s (the first step back within the bounds).
TEST(LocalisationCheckTest, RecoveryIsTheTimeFromTheMoveToTheFirstGoodStep) {
  LocalisationCounter counter;
  const Pose2D truth{500, 500, 90};
  for (int i = 0; i < 100; ++i) counter.Add(0.1 * i, truth, truth);  // good before the move
  counter.Moved(10.0);
  EXPECT_TRUE(counter.moved());
  EXPECT_FALSE(counter.recovery_s().has_value());
  for (int i = 100; i < 125; ++i) counter.Add(0.1 * i, Pose2D{2000, 500, 90}, truth);
  EXPECT_FALSE(counter.recovery_s().has_value());
  for (int i = 125; i < 140; ++i) counter.Add(0.1 * i, truth, truth);
  ASSERT_TRUE(counter.recovery_s().has_value());
  EXPECT_NEAR(*counter.recovery_s(), 2.5, 1e-9);
  EXPECT_EQ(counter.steps(), 140);
  EXPECT_EQ(counter.within(), 115);
}

}  // namespace
}  // namespace experiments
}  // namespace bayes_imitation
