#ifndef BAYES_IMITATION_SIM_URDF_MOUNT_H_
#define BAYES_IMITATION_SIM_URDF_MOUNT_H_

#include <string>

#include "bayes_imitation/core/features/pose.h"

namespace bayes_imitation {
namespace sim {

// The planar pose (mm, deg) of `child_link` in `base_link`'s frame, composed
// from the URDF's joints (urdfdom), so the simulator mounts the laser where
// robot_state_publisher says it is. Throws WorldError naming the file when the
// file, a link or the chain is missing or the laser is not mounted upright.
Pose2D MountFromUrdf(const std::string& urdf_path, const std::string& base_link,
                     const std::string& child_link);

}  // namespace sim
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_SIM_URDF_MOUNT_H_
