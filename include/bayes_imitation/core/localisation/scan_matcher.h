#ifndef BAYES_IMITATION_CORE_LOCALISATION_SCAN_MATCHER_H_
#define BAYES_IMITATION_CORE_LOCALISATION_SCAN_MATCHER_H_

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bayes_imitation/core/features/pose.h"
#include "bayes_imitation/core/features/scan.h"

namespace bayes_imitation {
namespace localisation {

// A scan's end points (mm) in the robot's frame: valid readings below the
// laser's maximum range, the laser `laser_x_mm` forward of the base's centre.
std::vector<Eigen::Vector2d> ScanEndPoints(const Scan& scan, double laser_x_mm);

struct MatchOptions {
  // Correspondences farther apart than this are dropped; the stages shrink it.
  std::vector<double> max_correspondence_mm = {300.0, 100.0};
  int iterations_per_stage = 6;
  // A source point is an inlier when its nearest target point lies this near.
  double inlier_mm = 60.0;
  // Verification: this share of the source points inliers, this RMS
  // point-to-line distance, and no farther than this from the guess.
  double min_inlier_share = 0.5;
  double max_rms_mm = 30.0;
  double max_correction_mm = 300.0;
  double max_correction_deg = 12.0;
  // Ambiguity (the 180-degree twins and a corridor's repeats): the match
  // is rejected when ICP started from the guess shifted this far (each way
  // along both axes) or turned by 180 degrees converges somewhere else
  // (farther than `distinct_mm` / `distinct_deg`) and fits at least
  // `ambiguous_share` as well.
  double ambiguity_shift_mm = 400.0;
  double distinct_mm = 150.0;
  double distinct_deg = 10.0;
  double ambiguous_share = 0.9;
  // The sd of one point-to-line residual and how many points one
  // independent measurement is worth (neighbouring beams see the same
  // wall): the constraint's information is J^T J / (sd^2 x this).
  double point_sd_mm = 20.0;
  double correlated_points = 8.0;
};

struct MatchResult {
  bool accepted = false;
  std::string rejected_why;  // empty when accepted
  // The source frame's pose in the target frame.
  Pose2D relative;
  // Its information (inverse covariance) in (x mm, y mm, theta rad):
  // small along a direction the scans do not pin (a corridor's length).
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  double inlier_share = 0.0;
  double rms_mm = 0.0;
};

// Point-to-line ICP of one scan's end points (source) against another's
// (target): nearest neighbours from a nanoflann k-d tree, each iteration's
// least squares solved by Ceres with a Huber loss; then verified (fit,
// correction, ambiguity) before it may become a constraint.
class ScanMatcher {
 public:
  explicit ScanMatcher(std::vector<Eigen::Vector2d> target, MatchOptions options = MatchOptions());
  ~ScanMatcher();
  ScanMatcher(const ScanMatcher&) = delete;
  ScanMatcher& operator=(const ScanMatcher&) = delete;

  // Aligns `source` starting from `guess` (the source frame in the target
  // frame) and verifies the result; `check_ambiguity` adds the restarts.
  MatchResult Match(const std::vector<Eigen::Vector2d>& source, const Pose2D& guess, bool check_ambiguity) const;
  // ICP alone, unverified: the converged pose, its inlier share and RMS.
  MatchResult Align(const std::vector<Eigen::Vector2d>& source, const Pose2D& guess) const;

  const MatchOptions& options() const { return options_; }

 private:
  struct Tree;
  std::vector<Eigen::Vector2d> target_;
  std::vector<Eigen::Vector2d> normals_;  // per target point; zero where no line fits
  std::unique_ptr<Tree> tree_;
  MatchOptions options_;
};

}  // namespace localisation
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_LOCALISATION_SCAN_MATCHER_H_
