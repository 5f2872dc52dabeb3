#ifndef BAYES_IMITATION_CORE_LOCALISATION_POSE_GRAPH_H_
#define BAYES_IMITATION_CORE_LOCALISATION_POSE_GRAPH_H_

#include <vector>

#include <Eigen/Core>

#include "bayes_imitation/core/features/pose.h"

namespace bayes_imitation {
namespace localisation {

// One measured relative pose: node `to`'s pose in node `from`'s frame,
// with its information (inverse covariance) in (x mm, y mm, theta rad).
struct PoseConstraint {
  int from = 0;
  int to = 0;
  Pose2D relative;
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();
  // A robust (Cauchy) loss: for scan matches between runs, any of which
  // may be wrong; odometry and matches within a run go in plainly.
  bool robust = false;
};

// The information of an odometry increment: sd = base + share of the
// distance travelled, heading sd = base + degrees per metre.
Eigen::Matrix3d OdometryInformation(const Pose2D& increment, double base_mm, double share, double base_deg,
                                    double deg_per_m);

// A 2-D pose graph (Ceres, as its pose_graph_2d example): nodes with poses,
// constraints between them, least squares over all with node `fixed` held.
class PoseGraph {
 public:
  int AddNode(const Pose2D& pose);
  void AddConstraint(const PoseConstraint& constraint);
  // Moves every node but `fixed` to the poses that best explain the
  // constraints; false when Ceres reports no usable solution.
  bool Optimise(int fixed = 0, int max_iterations = 50);

  const std::vector<Pose2D>& poses() const { return poses_; }
  const std::vector<PoseConstraint>& constraints() const { return constraints_; }
  // The whitened residual norm of one constraint at the current poses.
  double Residual(const PoseConstraint& c) const;

 private:
  std::vector<Pose2D> poses_;
  std::vector<PoseConstraint> constraints_;
};

}  // namespace localisation
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_LOCALISATION_POSE_GRAPH_H_
