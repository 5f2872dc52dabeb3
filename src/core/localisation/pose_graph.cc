#include "bayes_imitation/core/localisation/pose_graph.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <ceres/ceres.h>

#include "bayes_imitation/core/localisation/pose_math.h"

namespace bayes_imitation {
namespace localisation {
namespace {

template <typename T>
T WrapAngle(const T& a) {
  const T two_pi(2.0 * kPi);
  return a - two_pi * ceres::floor((a + T(kPi)) / two_pi);
}

// The error of one constraint, whitened by the square root of its
// information: [R_i^T (t_j - t_i) - t_ij; wrap(theta_j - theta_i - theta_ij)].
struct RelativePoseError {
  RelativePoseError(const Pose2D& z, const Eigen::Matrix3d& sqrt_information)
      : x(z.x_mm), y(z.y_mm), theta(DegToRad(z.theta_deg)), sqrt_info(sqrt_information) {}
  template <typename T>
  bool operator()(const T* const a, const T* const b, T* residual) const {
    const T c = ceres::cos(a[2]), s = ceres::sin(a[2]);
    const T dx = b[0] - a[0], dy = b[1] - a[1];
    Eigen::Matrix<T, 3, 1> e;
    e(0) = c * dx + s * dy - T(x);
    e(1) = -s * dx + c * dy - T(y);
    e(2) = WrapAngle(b[2] - a[2] - T(theta));
    const Eigen::Matrix<T, 3, 1> w = sqrt_info.cast<T>() * e;
    residual[0] = w(0);
    residual[1] = w(1);
    residual[2] = w(2);
    return true;
  }
  double x, y, theta;
  Eigen::Matrix3d sqrt_info;
};

// An upper-triangular U with U^T U = information (regularised so a
// degenerate scan match, e.g. along a corridor, still factors).
Eigen::Matrix3d SqrtInformation(const Eigen::Matrix3d& information) {
  const Eigen::Matrix3d regular = information + 1e-9 * Eigen::Matrix3d::Identity();
  const Eigen::LLT<Eigen::Matrix3d> llt(regular);
  if (llt.info() != Eigen::Success) throw std::invalid_argument("pose constraint: information is not positive");
  return llt.matrixU();
}

}  // namespace

Eigen::Matrix3d OdometryInformation(const Pose2D& increment, double base_mm, double share, double base_deg,
                                    double deg_per_m) {
  const double l = std::hypot(increment.x_mm, increment.y_mm);
  const double sd_mm = base_mm + share * l;
  const double sd_rad = DegToRad(base_deg + deg_per_m * l / 1000.0);
  return Eigen::Vector3d(1.0 / (sd_mm * sd_mm), 1.0 / (sd_mm * sd_mm), 1.0 / (sd_rad * sd_rad)).asDiagonal();
}

int PoseGraph::AddNode(const Pose2D& pose) {
  poses_.push_back(pose);
  return static_cast<int>(poses_.size()) - 1;
}

void PoseGraph::AddConstraint(const PoseConstraint& constraint) {
  const int n = static_cast<int>(poses_.size());
  if (constraint.from < 0 || constraint.from >= n || constraint.to < 0 || constraint.to >= n ||
      constraint.from == constraint.to) {
    throw std::invalid_argument("pose constraint: nodes out of range");
  }
  constraints_.push_back(constraint);
}

bool PoseGraph::Optimise(int fixed, int max_iterations) {
  if (poses_.size() < 2 || constraints_.empty()) return true;
  std::vector<double> x(poses_.size() * 3);
  for (size_t i = 0; i < poses_.size(); ++i) {
    x[3 * i] = poses_[i].x_mm;
    x[3 * i + 1] = poses_[i].y_mm;
    x[3 * i + 2] = DegToRad(poses_[i].theta_deg);
  }
  ceres::Problem problem;
  for (const PoseConstraint& c : constraints_) {
    auto* cost = new ceres::AutoDiffCostFunction<RelativePoseError, 3, 3, 3>(
        new RelativePoseError(c.relative, SqrtInformation(c.information)));
    problem.AddResidualBlock(cost, c.robust ? new ceres::CauchyLoss(1.0) : nullptr, &x[3 * static_cast<size_t>(c.from)],
                             &x[3 * static_cast<size_t>(c.to)]);
  }
  const size_t f = static_cast<size_t>(fixed);
  if (f < poses_.size() && problem.HasParameterBlock(&x[3 * f])) problem.SetParameterBlockConstant(&x[3 * f]);
  ceres::Solver::Options options;
  // Eigen's sparse Cholesky: SuiteSparse's goes through OpenBLAS, whose
  // threads spin (sched_yield) on the shared cores.
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
  // Started from the last solution: a few iterations to a millimetre.
  options.function_tolerance = 1e-5;
  options.max_num_iterations = max_iterations;
  options.logging_type = ceres::SILENT;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  if (!summary.IsSolutionUsable()) return false;
  for (size_t i = 0; i < poses_.size(); ++i) {
    poses_[i] = {x[3 * i], x[3 * i + 1], NormalizeDeg(RadToDeg(x[3 * i + 2]))};
  }
  return true;
}

double PoseGraph::Residual(const PoseConstraint& c) const {
  const Pose2D& a = poses_[static_cast<size_t>(c.from)];
  const Pose2D& b = poses_[static_cast<size_t>(c.to)];
  const double pa[3] = {a.x_mm, a.y_mm, DegToRad(a.theta_deg)};
  const double pb[3] = {b.x_mm, b.y_mm, DegToRad(b.theta_deg)};
  double r[3];
  RelativePoseError(c.relative, SqrtInformation(c.information))(pa, pb, r);
  return std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
}

}  // namespace localisation
}  // namespace bayes_imitation
