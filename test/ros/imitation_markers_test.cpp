// The rviz view of one scan; expected geometry and text by hand from the
// spec's worked example r[80] = 250 mm (cell 75: D = 3, a = 3, b = 0).
#include "src/ros/imitation_markers.h"
#include "src/ros/place_markers.h"

#include <cmath>

#include <gtest/gtest.h>

#include "bayes_imitation/core/features/scan.h"

namespace bayes_imitation {
namespace {

constexpr double kRadPerDeg = M_PI / 180.0;

ImitationMarkerInput Cell75Input() {
  Scan scan;
  scan.ranges_mm.fill(kMaxRangeMm);
  scan.ranges_mm[80] = 250.0;
  ImitationMarkerInput input;
  input.features = PaperFeatureModel().Compute(scan);
  input.cell = 75;
  input.cell_description = PaperFeatureModel().DescribeCell(75);
  CellStats stats;
  for (double v : {-110.0, -90.0}) stats.translation_mm_s.Add(v);  // mean -100, sd 10
  for (double w : {30.0, 30.0}) stats.rotation_deg_s.Add(w);
  input.stats = stats;
  PolicyDecision decision;
  decision.source = PolicyDecision::Source::kCell;
  decision.scan_cell = 75;
  decision.used_cell = 75;
  input.decision = decision;
  input.driver = Driver::kRobot;
  input.command_trans_mm_s = -100.0;
  input.command_rot_deg_s = 30.0;
  return input;
}

const visualization_msgs::Marker* Find(const visualization_msgs::MarkerArray& array,
                                       const std::string& ns, int id) {
  for (const auto& m : array.markers) {
    if (m.ns == ns && m.id == id && m.action == visualization_msgs::Marker::ADD) return &m;
  }
  return nullptr;
}

TEST(ImitationMarkersTest, StartsWithDeleteAll) {
  const auto array = BuildImitationMarkers(Cell75Input());
  ASSERT_FALSE(array.markers.empty());
  EXPECT_EQ(array.markers[0].action, visualization_msgs::Marker::DELETEALL);
}

TEST(ImitationMarkersTest, SixConesColouredByTheirNearestReading) {
  const auto array = BuildImitationMarkers(Cell75Input());
  for (int k = 0; k < 6; ++k) {
    const auto* cone = Find(array, kConeNamespace, k);
    ASSERT_NE(cone, nullptr) << k;
    EXPECT_EQ(cone->header.frame_id, "laser");
    EXPECT_EQ(cone->type, visualization_msgs::Marker::TRIANGLE_LIST);
    EXPECT_EQ(cone->points.size(), 24u) << "8 triangles";
    const bool chosen = k == 3 || k == 0;
    EXPECT_FLOAT_EQ(cone->color.a, chosen ? 0.6f : 0.2f) << k;
    if (k == 3) {  // 250 mm: at or below 300 mm is pure red
      EXPECT_FLOAT_EQ(cone->color.r, 1.0f);
      EXPECT_FLOAT_EQ(cone->color.g, 0.0f);
    } else {  // 3995 mm: beyond 1500 mm is pure green
      EXPECT_FLOAT_EQ(cone->color.r, 0.0f);
      EXPECT_FLOAT_EQ(cone->color.g, 1.0f);
    }
  }
  // Cone 3 spans beams 80..106, i.e. -0.5 .. 26.5 deg, out to 0.25 m.
  const auto* cone3 = Find(array, kConeNamespace, 3);
  const auto& first = cone3->points[1];
  EXPECT_NEAR(std::hypot(first.x, first.y), 0.25, 1e-9);
  EXPECT_NEAR(std::atan2(first.y, first.x), -0.5 * kRadPerDeg, 1e-9);
  const auto& last = cone3->points[23];
  EXPECT_NEAR(std::atan2(last.y, last.x), 26.5 * kRadPerDeg, 1e-9);
}

TEST(ImitationMarkersTest, OutlinesTheTwoChosenCones) {
  const auto array = BuildImitationMarkers(Cell75Input());
  const auto* a = Find(array, kChosenConeNamespace, 0);
  const auto* b = Find(array, kChosenConeNamespace, 1);
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  EXPECT_GT(a->scale.x, b->scale.x) << "the nearest cone is drawn thicker";
  // a = cone 3 at 0.25 m, b = cone 0 (beams 0..26: -80.5 .. -53.5 deg) at 3.995 m.
  EXPECT_NEAR(std::hypot(a->points[1].x, a->points[1].y), 0.25, 1e-9);
  EXPECT_NEAR(std::atan2(b->points[1].y, b->points[1].x), -80.5 * kRadPerDeg, 1e-9);
  EXPECT_NEAR(std::hypot(b->points[1].x, b->points[1].y), 3.995, 1e-9);
}

TEST(ImitationMarkersTest, TextNamesCellStatisticsFallbackAndDriver) {
  const std::string text = CellText(Cell75Input());
  EXPECT_NE(text.find("cell 75: D=3 A=15 (cones 3,0)"), std::string::npos) << text;
  EXPECT_NE(text.find("n=2"), std::string::npos) << text;
  EXPECT_NE(text.find("v -100 +- 10 mm/s"), std::string::npos) << text;
  EXPECT_NE(text.find("w 30 +- 0 deg/s"), std::string::npos) << text;
  EXPECT_NE(text.find("fallback: no"), std::string::npos) << text;
  EXPECT_NE(text.find("driver: robot"), std::string::npos) << text;
  const auto array = BuildImitationMarkers(Cell75Input());
  const auto* marker = Find(array, kCellTextNamespace, 0);
  ASSERT_NE(marker, nullptr);
  EXPECT_EQ(marker->text, text);
}

// Run mode: who taught the cell, on its own line after the statistics; no
// line when nothing is given (learn mode).
TEST(ImitationMarkersTest, TextSaysWhoTaughtTheCell) {
  ImitationMarkerInput input = Cell75Input();
  EXPECT_EQ(CellText(input).find("taught by"), std::string::npos);
  input.taught_by = "taught by session 3 at 02:15-02:40 (100%)";
  const std::string text = CellText(input);
  EXPECT_NE(text.find("w 30 +- 0 deg/s\ntaught by session 3 at 02:15-02:40 (100%)\nfallback: no"),
            std::string::npos)
      << text;
}

TEST(ImitationMarkersTest, TextStandsWhereItIsPut) {
  ImitationMarkerInput input = Cell75Input();
  input.text_frame = "map";
  input.text_x_m = 2.55;
  input.text_y_m = -0.5;
  input.text_z_m = 0.3;
  const auto array = BuildImitationMarkers(input);
  const auto* marker = Find(array, kCellTextNamespace, 0);
  ASSERT_NE(marker, nullptr);
  EXPECT_EQ(marker->header.frame_id, "map");
  EXPECT_DOUBLE_EQ(marker->pose.position.x, 2.55);
  EXPECT_DOUBLE_EQ(marker->pose.position.y, -0.5);
  EXPECT_DOUBLE_EQ(marker->pose.position.z, 0.3);
}

TEST(ImitationMarkersTest, FallbackAndOperatorAreShown) {
  ImitationMarkerInput input = Cell75Input();
  input.decision->source = PolicyDecision::Source::kNearestCell;
  input.decision->used_cell = 45;
  input.driver = Driver::kOperator;
  const std::string text = CellText(input);
  EXPECT_NE(text.find("fallback: yes (nearest_cell, cell 45)"), std::string::npos) << text;
  EXPECT_NE(text.find("driver: operator"), std::string::npos) << text;
}

TEST(ImitationMarkersTest, ArrowIsTheChordOfOneSecond) {
  const auto array = BuildImitationMarkers(Cell75Input());
  const auto* arrow = Find(array, kCommandNamespace, 0);
  ASSERT_NE(arrow, nullptr);
  ASSERT_EQ(arrow->points.size(), 2u);
  // -0.1 m/s backwards, heading w * 1 s / 2 = 15 deg.
  EXPECT_NEAR(arrow->points[1].x, -0.1 * std::cos(15.0 * kRadPerDeg), 1e-9);
  EXPECT_NEAR(arrow->points[1].y, -0.1 * std::sin(15.0 * kRadPerDeg), 1e-9);
  EXPECT_EQ(arrow->header.frame_id, "base_link");
}

TEST(ImitationMarkersTest, NoCellDrawsNoConesAndSaysSo) {
  ImitationMarkerInput input;
  input.driver = Driver::kRobot;
  const auto array = BuildImitationMarkers(input);
  EXPECT_EQ(Find(array, kConeNamespace, 0), nullptr);
  EXPECT_EQ(Find(array, kChosenConeNamespace, 0), nullptr);
  const std::string text = CellText(input);
  EXPECT_NE(text.find("no cell"), std::string::npos) << text;
  EXPECT_NE(text.find("n=0"), std::string::npos) << text;
}

TEST(ImitationMarkersTest, ALocalisingModelsBeliefIsDrawnInThePlaceFrame) {
  ImitationMarkerInput input = Cell75Input();
  EXPECT_EQ(Find(BuildImitationMarkers(input), kPlaceNamespace, 0), nullptr) << "no place, no marker";
  PlaceEstimate place;
  place.pose = {500.0, -250.0, 180.0};
  place.spread_mm = 100.0;
  input.place = place;
  input.place_frame = "map";
  const auto array = BuildImitationMarkers(input);
  const auto* arrow = Find(array, kPlaceNamespace, 0);
  ASSERT_NE(arrow, nullptr);
  EXPECT_EQ(arrow->header.frame_id, "map");
  EXPECT_DOUBLE_EQ(arrow->points[0].x, 0.5);
  EXPECT_NEAR(arrow->points[1].x, 0.1, 1e-12) << "180 deg: 0.4 m along -x";
  EXPECT_EQ(array.markers[0].action, visualization_msgs::Marker::DELETEALL) << "still cleared first";
}

}  // namespace
}  // namespace bayes_imitation
