#ifndef BAYES_IMITATION_SRC_ROS_SIM_MARKERS_H_
#define BAYES_IMITATION_SRC_ROS_SIM_MARKERS_H_

#include <string>

#include <visualization_msgs/MarkerArray.h>

#include "bayes_imitation/sim/world.h"

namespace bayes_imitation {

// Draws a world for rviz: walls and obstacles as grey prisms, start poses as
// blue arrows, start regions as yellow outlines, the goal as a green arrow
// inside its tolerance circle, each with a label. Frame `frame` (metres).
visualization_msgs::MarkerArray WorldMarkers(const sim::WorldSpec& world, const std::string& frame);

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_SRC_ROS_SIM_MARKERS_H_
