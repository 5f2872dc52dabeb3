#include "src/ros/place_markers.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bayes_imitation/ros/msg_conversion.h"

namespace bayes_imitation {
namespace {

constexpr double kArrowLengthM = 0.4;
constexpr double kFanRadiusM = 0.5;
constexpr int kFanSegments = 12;
// rviz draws nothing for a zero-sized disc: a belief sharper than 1 cm shows as 1 cm.
constexpr double kMinDiscDiameterM = 0.01;

visualization_msgs::Marker Base(const ros::Time& stamp, const std::string& frame, int id, int type) {
  visualization_msgs::Marker m;
  m.header.stamp = stamp;
  m.header.frame_id = frame;
  m.ns = kPlaceNamespace;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.color.r = 0.2f;
  m.color.g = 0.4f;
  m.color.b = 1.0f;
  m.color.a = 0.8f;
  return m;
}

}  // namespace

visualization_msgs::MarkerArray BuildPlaceMarkers(const PlaceEstimate& place, const ros::Time& stamp,
                                                   const std::string& frame) {
  const Pose2D& pose = place.world ? *place.world : place.pose;
  const geometry_msgs::Point centre = PointFromMm(pose.x_mm, pose.y_mm);
  const double yaw_rad = RadiansFromDeg(pose.theta_deg);
  visualization_msgs::MarkerArray array;

  auto arrow = Base(stamp, frame, 0, visualization_msgs::Marker::ARROW);
  geometry_msgs::Point tip = centre;
  tip.x += kArrowLengthM * std::cos(yaw_rad);
  tip.y += kArrowLengthM * std::sin(yaw_rad);
  arrow.points = {centre, tip};
  arrow.scale.x = 0.04;  // shaft diameter
  arrow.scale.y = 0.08;  // head diameter
  arrow.scale.z = 0.1;   // head length
  array.markers.push_back(arrow);

  auto disc = Base(stamp, frame, 1, visualization_msgs::Marker::CYLINDER);
  disc.pose.position = centre;
  disc.scale.x = disc.scale.y = std::max(kMinDiscDiameterM, MetresFromMm(2.0 * place.spread_mm));
  disc.scale.z = 0.005;
  disc.color.a = 0.3f;
  array.markers.push_back(disc);

  // A triangle fan from the estimated position over +-spread_deg of heading.
  auto fan = Base(stamp, frame, 2, visualization_msgs::Marker::TRIANGLE_LIST);
  fan.scale.x = fan.scale.y = fan.scale.z = 1.0;
  fan.color.a = 0.3f;
  const double half_rad = RadiansFromDeg(place.spread_deg);
  auto rim = [&](int k) {
    const double a = yaw_rad - half_rad + 2.0 * half_rad * k / kFanSegments;
    geometry_msgs::Point p = centre;
    p.x += kFanRadiusM * std::cos(a);
    p.y += kFanRadiusM * std::sin(a);
    return p;
  };
  for (int k = 0; k < kFanSegments; ++k) {
    fan.points.push_back(centre);
    fan.points.push_back(rim(k));
    fan.points.push_back(rim(k + 1));
  }
  array.markers.push_back(fan);

  auto text = Base(stamp, frame, 3, visualization_msgs::Marker::TEXT_VIEW_FACING);
  text.pose.position = centre;
  text.pose.position.z = 0.5;
  text.scale.z = 0.12;
  text.color.r = text.color.g = text.color.b = text.color.a = 1.0f;
  char line[128];
  std::snprintf(line, sizeof line, "place %.0f %.0f mm %.0f deg +-%.0f mm %.0f deg", pose.x_mm, pose.y_mm,
                pose.theta_deg, place.spread_mm, place.spread_deg);
  text.text = line;
  array.markers.push_back(text);
  return array;
}

}  // namespace bayes_imitation
