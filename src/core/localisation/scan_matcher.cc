#include "bayes_imitation/core/localisation/scan_matcher.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/Eigenvalues>
#include <ceres/ceres.h>
#include <nanoflann.hpp>

#include "bayes_imitation/core/localisation/pose_math.h"

namespace bayes_imitation {
namespace localisation {
namespace {

// nanoflann's dataset adaptor over the target points.
struct Cloud {
  const std::vector<Eigen::Vector2d>* points;
  size_t kdtree_get_point_count() const { return points->size(); }
  double kdtree_get_pt(size_t i, size_t d) const { return (*points)[i][static_cast<Eigen::Index>(d)]; }
  template <class Box>
  bool kdtree_get_bbox(Box& /*box*/) const {
    return false;
  }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 2, size_t>;

// One source point's distance to the target's wall through its nearest
// point (or to the point itself where no wall fits), in mm.
struct PointToLine {
  PointToLine(Eigen::Vector2d p, Eigen::Vector2d q, Eigen::Vector2d n) : p(std::move(p)), q(std::move(q)), n(std::move(n)) {}
  template <typename T>
  bool operator()(const T* const pose, T* residual) const {
    const T c = ceres::cos(pose[2]), s = ceres::sin(pose[2]);
    const T x = c * p.x() - s * p.y() + pose[0] - q.x();
    const T y = s * p.x() + c * p.y() + pose[1] - q.y();
    residual[0] = n.x() * x + n.y() * y;
    return true;
  }
  Eigen::Vector2d p, q, n;
};

struct PointToPoint {
  PointToPoint(Eigen::Vector2d p, Eigen::Vector2d q) : p(std::move(p)), q(std::move(q)) {}
  template <typename T>
  bool operator()(const T* const pose, T* residual) const {
    const T c = ceres::cos(pose[2]), s = ceres::sin(pose[2]);
    residual[0] = c * p.x() - s * p.y() + pose[0] - q.x();
    residual[1] = s * p.x() + c * p.y() + pose[1] - q.y();
    return true;
  }
  Eigen::Vector2d p, q;
};

Eigen::Vector2d Apply(const double* pose, const Eigen::Vector2d& p) {
  const double c = std::cos(pose[2]), s = std::sin(pose[2]);
  return {c * p.x() - s * p.y() + pose[0], s * p.x() + c * p.y() + pose[1]};
}

}  // namespace

struct ScanMatcher::Tree {
  explicit Tree(const std::vector<Eigen::Vector2d>* points)
      : cloud{points}, index(2, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {}
  // The nearest target point to `q`: its index and squared distance; false without points.
  bool Nearest(const Eigen::Vector2d& q, size_t* i, double* d2) const {
    if (cloud.points->empty()) return false;
    const double query[2] = {q.x(), q.y()};
    return index.knnSearch(query, 1, i, d2) == 1;
  }
  Cloud cloud;
  KdTree index;
};

std::vector<Eigen::Vector2d> ScanEndPoints(const Scan& scan, double laser_x_mm) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(kScanBeams);
  for (int b = 0; b < kScanBeams; ++b) {
    const double r = scan.ranges_mm[static_cast<size_t>(b)];
    if (!std::isfinite(r) || r < kMinValidRangeMm || r >= kMaxRangeMm) continue;
    const double a = DegToRad(BeamAngleDeg(b));
    points.emplace_back(laser_x_mm + r * std::cos(a), r * std::sin(a));
  }
  return points;
}

ScanMatcher::ScanMatcher(std::vector<Eigen::Vector2d> target, MatchOptions options)
    : target_(std::move(target)), options_(std::move(options)) {
  tree_ = std::make_unique<Tree>(&target_);
  // Each target point's wall normal: the least principal axis of its 6
  // nearest neighbours within 200 mm, where they lie on a line.
  normals_.assign(target_.size(), Eigen::Vector2d::Zero());
  constexpr size_t kNeighbours = 6;
  for (size_t i = 0; i < target_.size() && target_.size() >= kNeighbours; ++i) {
    size_t idx[kNeighbours];
    double d2[kNeighbours];
    const double query[2] = {target_[i].x(), target_[i].y()};
    const size_t found = tree_->index.knnSearch(query, kNeighbours, idx, d2);
    if (found < kNeighbours || d2[found - 1] > 200.0 * 200.0) continue;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (size_t k = 0; k < found; ++k) mean += target_[idx[k]];
    mean /= static_cast<double>(found);
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    for (size_t k = 0; k < found; ++k) cov += (target_[idx[k]] - mean) * (target_[idx[k]] - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
    if (eig.eigenvalues()(0) > 0.05 * eig.eigenvalues()(1)) continue;  // a corner or clutter, not a wall
    normals_[i] = eig.eigenvectors().col(0);
  }
}

ScanMatcher::~ScanMatcher() = default;

MatchResult ScanMatcher::Align(const std::vector<Eigen::Vector2d>& source, const Pose2D& guess) const {
  double pose[3] = {guess.x_mm, guess.y_mm, DegToRad(guess.theta_deg)};
  MatchResult result;
  if (source.empty() || target_.empty()) {
    result.relative = guess;
    result.rejected_why = "no points";
    return result;
  }
  ceres::Solver::Options solver;
  // Eigen, not LAPACK: Debian's OpenBLAS spins threads on a 3 x 3 system.
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.dense_linear_algebra_library_type = ceres::EIGEN;
  solver.num_threads = 1;
  solver.max_num_iterations = 3;  // Gauss-Newton on fixed pairs: nearly linear
  solver.logging_type = ceres::SILENT;
  solver.minimizer_progress_to_stdout = false;
  for (const double max_mm : options_.max_correspondence_mm) {
    for (int it = 0; it < options_.iterations_per_stage; ++it) {
      ceres::Problem::Options problem_options;
      problem_options.disable_all_safety_checks = true;  // the blocks are built right here
      ceres::Problem problem(problem_options);
      int residuals = 0;
      for (const Eigen::Vector2d& p : source) {
        size_t i;
        double d2;
        if (!tree_->Nearest(Apply(pose, p), &i, &d2) || d2 > max_mm * max_mm) continue;
        ceres::LossFunction* loss = new ceres::HuberLoss(options_.point_sd_mm);
        if (normals_[i].squaredNorm() > 0.5) {
          problem.AddResidualBlock(
              new ceres::AutoDiffCostFunction<PointToLine, 1, 3>(new PointToLine(p, target_[i], normals_[i])), loss,
              pose);
        } else {
          problem.AddResidualBlock(
              new ceres::AutoDiffCostFunction<PointToPoint, 2, 3>(new PointToPoint(p, target_[i])), loss, pose);
        }
        ++residuals;
      }
      if (residuals < 3) break;
      const double before[3] = {pose[0], pose[1], pose[2]};
      ceres::Solver::Summary summary;
      ceres::Solve(solver, &problem, &summary);
      if (std::hypot(pose[0] - before[0], pose[1] - before[1]) < 0.5 && std::fabs(pose[2] - before[2]) < 1e-4) break;
    }
  }
  // The fit at the converged pose and the information it carries.
  int inliers = 0;
  double sum2 = 0.0;
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  const double c = std::cos(pose[2]), s = std::sin(pose[2]);
  for (const Eigen::Vector2d& p : source) {
    size_t i;
    double d2;
    const Eigen::Vector2d q = Apply(pose, p);
    if (!tree_->Nearest(q, &i, &d2) || d2 > options_.inlier_mm * options_.inlier_mm) continue;
    ++inliers;
    const Eigen::Vector2d dq(-s * p.x() - c * p.y(), c * p.x() - s * p.y());  // d(R p) / d theta
    if (normals_[i].squaredNorm() > 0.5) {
      const Eigen::Vector2d& n = normals_[i];
      const double e = n.dot(q - target_[i]);
      sum2 += e * e;
      const Eigen::Vector3d j(n.x(), n.y(), n.dot(dq));
      h += j * j.transpose();
    } else {
      sum2 += d2;
      const Eigen::Vector3d jx(1.0, 0.0, dq.x()), jy(0.0, 1.0, dq.y());
      h += jx * jx.transpose() + jy * jy.transpose();
    }
  }
  result.relative = {pose[0], pose[1], NormalizeDeg(RadToDeg(pose[2]))};
  result.inlier_share = static_cast<double>(inliers) / static_cast<double>(source.size());
  result.rms_mm = inliers ? std::sqrt(sum2 / inliers) : 0.0;
  result.information = h / (options_.point_sd_mm * options_.point_sd_mm * options_.correlated_points);
  return result;
}

MatchResult ScanMatcher::Match(const std::vector<Eigen::Vector2d>& source, const Pose2D& guess,
                               bool check_ambiguity) const {
  MatchResult best = Align(source, guess);
  if (!best.rejected_why.empty()) return best;
  if (best.inlier_share < options_.min_inlier_share) {
    best.rejected_why = "too few inliers";
    return best;
  }
  if (best.rms_mm > options_.max_rms_mm) {
    best.rejected_why = "poor fit";
    return best;
  }
  const Pose2D correction = Between(guess, best.relative);
  if (std::hypot(correction.x_mm, correction.y_mm) > options_.max_correction_mm ||
      std::fabs(correction.theta_deg) > options_.max_correction_deg) {
    best.rejected_why = "too far from the guess";
    return best;
  }
  if (check_ambiguity) {
    // Restarts: shifted both ways along both axes of the target frame, and
    // the guess turned by 180 degrees about the target points' centroid.
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2d& q : target_) centre += q;
    centre /= static_cast<double>(target_.size());
    const double d = options_.ambiguity_shift_mm;
    std::vector<Pose2D> restarts = {{guess.x_mm + d, guess.y_mm, guess.theta_deg},
                                    {guess.x_mm - d, guess.y_mm, guess.theta_deg},
                                    {guess.x_mm, guess.y_mm + d, guess.theta_deg},
                                    {guess.x_mm, guess.y_mm - d, guess.theta_deg},
                                    {2.0 * centre.x() - guess.x_mm, 2.0 * centre.y() - guess.y_mm,
                                     NormalizeDeg(guess.theta_deg + 180.0)}};
    for (const Pose2D& start : restarts) {
      const MatchResult other = Align(source, start);
      const Pose2D apart = Between(best.relative, other.relative);
      const Eigen::Vector3d delta(other.relative.x_mm - best.relative.x_mm, other.relative.y_mm - best.relative.y_mm,
                                  DegToRad(NormalizeDeg(other.relative.theta_deg - best.relative.theta_deg)));
      // Distinct in the plane and in what the scans pin (a corridor's
      // length, which they do not pin, makes no second answer).
      const bool distinct = (std::hypot(apart.x_mm, apart.y_mm) > options_.distinct_mm ||
                             std::fabs(apart.theta_deg) > options_.distinct_deg) &&
                            delta.dot(best.information * delta) > 16.0;
      if (distinct && other.inlier_share >= options_.ambiguous_share * best.inlier_share &&
          other.rms_mm <= options_.max_rms_mm) {
        best.rejected_why = other.inlier_share > best.inlier_share + 0.02 ? "a better fit elsewhere" : "ambiguous";
        return best;
      }
    }
  }
  best.accepted = true;
  return best;
}

}  // namespace localisation
}  // namespace bayes_imitation
