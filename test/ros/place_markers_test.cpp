// The rviz view of a localising model's belief; expected geometry by hand.
#include "src/ros/place_markers.h"

#include <cmath>

#include <gtest/gtest.h>

namespace bayes_imitation {
namespace {

PlaceEstimate Estimate() {
  PlaceEstimate place;
  place.pose = {1000.0, 2000.0, 90.0};  // taught frame: facing +y
  place.spread_mm = 150.0;
  place.spread_deg = 30.0;
  return place;
}

TEST(PlaceMarkersTest, ArrowFromTheEstimatedPositionAlongItsHeading) {
  const auto array = BuildPlaceMarkers(Estimate(), ros::Time(5.0), "map");
  ASSERT_EQ(array.markers.size(), 4u);
  const auto& arrow = array.markers[0];
  EXPECT_EQ(arrow.ns, kPlaceNamespace);
  EXPECT_EQ(arrow.header.frame_id, "map");
  EXPECT_EQ(arrow.type, visualization_msgs::Marker::ARROW);
  ASSERT_EQ(arrow.points.size(), 2u);
  EXPECT_DOUBLE_EQ(arrow.points[0].x, 1.0);
  EXPECT_DOUBLE_EQ(arrow.points[0].y, 2.0);
  EXPECT_NEAR(arrow.points[1].x, 1.0, 1e-12);  // 90 deg: 0.4 m along +y
  EXPECT_NEAR(arrow.points[1].y, 2.4, 1e-12);
}

TEST(PlaceMarkersTest, DiscDiameterIsTwiceThePositionSpread) {
  const auto array = BuildPlaceMarkers(Estimate(), ros::Time(5.0), "map");
  const auto& disc = array.markers[1];
  EXPECT_EQ(disc.type, visualization_msgs::Marker::CYLINDER);
  EXPECT_DOUBLE_EQ(disc.scale.x, 0.3);
  EXPECT_DOUBLE_EQ(disc.scale.y, 0.3);
  EXPECT_DOUBLE_EQ(disc.pose.position.x, 1.0);
}

TEST(PlaceMarkersTest, FanSpansPlusMinusTheHeadingSpread) {
  const auto array = BuildPlaceMarkers(Estimate(), ros::Time(5.0), "map");
  const auto& fan = array.markers[2];
  ASSERT_EQ(fan.points.size(), 36u) << "12 triangles";
  // First rim point at 90 - 30 = 60 deg, last at 90 + 30 = 120 deg, 0.5 m out.
  const auto& first = fan.points[1];
  const auto& last = fan.points[35];
  EXPECT_NEAR(std::atan2(first.y - 2.0, first.x - 1.0), 60.0 * M_PI / 180.0, 1e-9);
  EXPECT_NEAR(std::atan2(last.y - 2.0, last.x - 1.0), 120.0 * M_PI / 180.0, 1e-9);
  EXPECT_NEAR(std::hypot(first.x - 1.0, first.y - 2.0), 0.5, 1e-9);
}

TEST(PlaceMarkersTest, DrawsTheWorldPoseWhenTheModelKnowsIt) {
  PlaceEstimate place = Estimate();
  place.world = Pose2D{3000.0, 500.0, 0.0};
  const auto array = BuildPlaceMarkers(place, ros::Time(5.0), "map");
  EXPECT_DOUBLE_EQ(array.markers[0].points[0].x, 3.0);
  EXPECT_NEAR(array.markers[0].points[1].x, 3.4, 1e-12);
  EXPECT_EQ(array.markers[3].text, "place 3000 500 mm 0 deg +-150 mm 30 deg");
}

TEST(PlaceMarkersTest, ASharpBeliefStillShowsADisc) {
  PlaceEstimate place = Estimate();
  place.spread_mm = 0.0;
  const auto array = BuildPlaceMarkers(place, ros::Time(5.0), "map");
  EXPECT_GT(array.markers[1].scale.x, 0.0);
}

}  // namespace
}  // namespace bayes_imitation
