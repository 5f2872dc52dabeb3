#ifndef BAYES_IMITATION_URG_WORLD_SCENE_H_
#define BAYES_IMITATION_URG_WORLD_SCENE_H_

#include <cstdint>
#include <string>
#include <vector>

namespace bayes_imitation {
namespace urg {

// What the emulated URG sees from a simulator world: the robot of the world
// file at one of its start poses, the laser at its URDF mount, one Box2D ray
// per URG-04LX step (0..768; steps outside AMIN..AMAX read error code 0,
// nothing within 5600 mm reads 5600). Throws (the simulator's errors name the
// file, line and field) if the world or the start pose is bad.
std::vector<uint32_t> WorldSceneRangesMm(const std::string& world_path,
                                         const std::string& start_pose = "");

}  // namespace urg
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_URG_WORLD_SCENE_H_
