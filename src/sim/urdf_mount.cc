#include "bayes_imitation/sim/urdf_mount.h"

#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <tuple>

#include <Eigen/Geometry>
#include <urdf_parser/urdf_parser.h>

#include "bayes_imitation/sim/yaml_block.h"

namespace bayes_imitation {
namespace sim {

namespace {

Pose2D ParseMount(const std::string& urdf_path, const std::string& urdf_text, const std::string& base_link,
                  const std::string& child_link) {
  const auto fail = [&](const std::string& message) -> WorldError {
    return WorldError(urdf_path, 0, "urdf", message);
  };
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_text);
  if (!model) throw fail("not a valid URDF");
  if (!model->getLink(base_link)) throw fail("no link '" + base_link + "'");
  urdf::LinkConstSharedPtr link = model->getLink(child_link);
  if (!link) throw fail("no link '" + child_link + "'");

  // Walk up from the child to the base, composing parent-to-child transforms.
  Eigen::Isometry3d base_to_child = Eigen::Isometry3d::Identity();
  while (link->name != base_link) {
    const urdf::JointConstSharedPtr joint = link->parent_joint;
    if (!joint) throw fail("link '" + child_link + "' is not below '" + base_link + "'");
    const urdf::Pose& origin = joint->parent_to_joint_origin_transform;
    double x, y, z, w;
    origin.rotation.getQuaternion(x, y, z, w);
    Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
    step.translate(Eigen::Vector3d(origin.position.x, origin.position.y, origin.position.z));
    step.rotate(Eigen::Quaterniond(w, x, y, z));
    base_to_child = step * base_to_child;
    link = model->getLink(joint->parent_link_name);
    if (!link) throw fail("broken chain at joint '" + joint->name + "'");
  }

  const Eigen::Matrix3d r = base_to_child.rotation();
  // A tilted or upside-down laser would not scan the floor plane the 2D world models.
  if (r(2, 2) < std::cos(M_PI / 36)) throw fail("'" + child_link + "' is not mounted upright");
  Pose2D mount;
  mount.x_mm = 1000.0 * base_to_child.translation().x();
  mount.y_mm = 1000.0 * base_to_child.translation().y();
  mount.theta_deg = std::atan2(r(1, 0), r(0, 0)) * 180.0 / M_PI;
  return mount;
}

}  // namespace

Pose2D MountFromUrdf(const std::string& urdf_path, const std::string& base_link,
                     const std::string& child_link) {
  std::ifstream in(urdf_path);
  if (!in) throw WorldError(urdf_path, 0, "urdf", "cannot open");
  std::stringstream text;
  text << in.rdbuf();
  // Every simulator (each trial and teaching episode) asks for its mount:
  // parsing the URDF once per text instead of each time saves 2 % of a sweep.
  // Keyed by the file's text, so an edited file is parsed again.
  static std::mutex mutex;
  static std::map<std::tuple<std::string, std::string, std::string>, Pose2D> parsed;
  auto key = std::make_tuple(text.str(), base_link, child_link);
  {
    std::lock_guard<std::mutex> lock(mutex);
    const auto found = parsed.find(key);
    if (found != parsed.end()) return found->second;
  }
  const Pose2D mount = ParseMount(urdf_path, std::get<0>(key), base_link, child_link);  // throws on a bad file
  std::lock_guard<std::mutex> lock(mutex);
  parsed.emplace(std::move(key), mount);
  return mount;
}

}  // namespace sim
}  // namespace bayes_imitation
