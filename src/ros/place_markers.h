#ifndef BAYES_IMITATION_SRC_ROS_PLACE_MARKERS_H_
#define BAYES_IMITATION_SRC_ROS_PLACE_MARKERS_H_

#include <string>

#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include "bayes_imitation/core/features/place_estimate.h"

namespace bayes_imitation {

constexpr char kPlaceNamespace[] = "place";

// What a localising model believes (PlaceEstimate), drawn in `frame`: id 0 an
// arrow at the estimated pose (0.4 m long, along its heading), id 1 a flat
// disc whose radius is the position spread, id 2 a fan of +-spread_deg
// around the heading (0.5 m radius), id 3 a text "place x y theta +- mm deg".
// The pose drawn is `place.world` when the model knows its taught frame in the
// world (simulator teaching; `frame` is then the world's frame, e.g. map),
// else `place.pose` (the taught frame; on a robot switched on where teaching
// began that is the odometry's first frame).
visualization_msgs::MarkerArray BuildPlaceMarkers(const PlaceEstimate& place, const ros::Time& stamp,
                                                   const std::string& frame);

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_SRC_ROS_PLACE_MARKERS_H_
