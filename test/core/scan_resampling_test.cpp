// Resampling other laser geometries to the paper's 161 beams by nearest angle.
#include "bayes_imitation/core/features/scan_resampling.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "bayes_imitation/core/features/paper_feature_model.h"

namespace bayes_imitation {
namespace {

TEST(ScanResamplingTest, PaperGeometryIsIdentity) {
  std::vector<double> ranges(161);
  for (int i = 0; i < 161; ++i) ranges[static_cast<size_t>(i)] = 100.0 + i;
  const Scan scan = ResampleToPaperBeams(ranges, LaserGeometry{-80.0, 1.0}, 2.5);
  EXPECT_DOUBLE_EQ(scan.time_s, 2.5);
  for (int i = 0; i < 161; ++i) EXPECT_DOUBLE_EQ(scan.ranges_mm[static_cast<size_t>(i)], 100.0 + i);
}

// A 180-degree laser at 0.5 degrees: beam i at -80 + i is reading 20 + 2 i.
TEST(ScanResamplingTest, FinerLaserPicksExactAngles) {
  std::vector<double> ranges(361);
  for (size_t j = 0; j < ranges.size(); ++j) ranges[j] = static_cast<double>(j);
  const Scan scan = ResampleToPaperBeams(ranges, LaserGeometry{-90.0, 0.5}, 0.0);
  for (int i = 0; i < 161; ++i) EXPECT_DOUBLE_EQ(scan.ranges_mm[static_cast<size_t>(i)], 20.0 + 2 * i);
}

// Readings at -80.5, -79.5, ...: every paper beam is half-way between two;
// the tie goes to the lower index.
TEST(ScanResamplingTest, TieGoesToLowerIndex) {
  std::vector<double> ranges(162);
  for (size_t j = 0; j < ranges.size(); ++j) ranges[j] = static_cast<double>(j);
  const Scan scan = ResampleToPaperBeams(ranges, LaserGeometry{-80.5, 1.0}, 0.0);
  for (int i = 0; i < 161; ++i) EXPECT_DOUBLE_EQ(scan.ranges_mm[static_cast<size_t>(i)], i);
}

// A 90-degree laser (-45..45): beams outside its view are invalid.
TEST(ScanResamplingTest, BeamsOutsideViewAreInvalid) {
  std::vector<double> ranges(91, 1000.0);
  const Scan scan = ResampleToPaperBeams(ranges, LaserGeometry{-45.0, 1.0}, 0.0);
  for (int i = 0; i < 161; ++i) {
    const double angle = -80.0 + i;
    if (angle < -45.0 || angle > 45.0) {
      EXPECT_TRUE(std::isnan(scan.ranges_mm[static_cast<size_t>(i)])) << "beam " << i;
    } else {
      EXPECT_DOUBLE_EQ(scan.ranges_mm[static_cast<size_t>(i)], 1000.0) << "beam " << i;
    }
  }
  // 91 of 161 readings valid: more than half, so it still has a cell.
  EXPECT_TRUE(PaperFeatureModel().Cell(scan).has_value());
}

TEST(ScanResamplingTest, BadGeometryGivesInvalidScan) {
  const std::vector<double> ranges(161, 1000.0);
  for (double inc : {0.0, -1.0, std::nan("")}) {
    const Scan scan = ResampleToPaperBeams(ranges, LaserGeometry{-80.0, inc}, 0.0);
    for (double r : scan.ranges_mm) EXPECT_TRUE(std::isnan(r));
    EXPECT_FALSE(PaperFeatureModel().Cell(scan).has_value());
  }
  const Scan empty = ResampleToPaperBeams({}, LaserGeometry{}, 0.0);
  EXPECT_TRUE(std::isnan(empty.ranges_mm[80]));
}

// A coarse laser (2 degrees): beam at -79 is 0.5 increments from both -80 and
// -78, so it takes the lower one.
TEST(ScanResamplingTest, CoarseLaserNearestAngle) {
  std::vector<double> ranges(81);
  for (size_t j = 0; j < ranges.size(); ++j) ranges[j] = static_cast<double>(j);
  const Scan scan = ResampleToPaperBeams(ranges, LaserGeometry{-80.0, 2.0}, 0.0);
  EXPECT_DOUBLE_EQ(scan.ranges_mm[0], 0.0);
  EXPECT_DOUBLE_EQ(scan.ranges_mm[1], 0.0);
  EXPECT_DOUBLE_EQ(scan.ranges_mm[2], 1.0);
  EXPECT_DOUBLE_EQ(scan.ranges_mm[3], 1.0);
  EXPECT_DOUBLE_EQ(scan.ranges_mm[160], 80.0);
}

}  // namespace
}  // namespace bayes_imitation
