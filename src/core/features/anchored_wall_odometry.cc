#include "bayes_imitation/core/features/anchored_wall_odometry.h"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <utility>

#include "bayes_imitation/core/localisation/pose_math.h"

namespace bayes_imitation {

using localisation::Between;
using localisation::Compose;
using localisation::FilterEstimate;
using localisation::Inverse;
using localisation::NormalizeDeg;

AnchoredWallOdometry::AnchoredWallOdometry(std::shared_ptr<const localisation::PlaceMap> map,
                                           const localisation::FilterOptions& options, uint64_t seed,
                                           TaughtWay taught_way)
    : map_(std::move(map)), options_(options), seed_(seed), taught_way_(std::move(taught_way)) {
  if (!taught_way_) taught_way_ = [](const Pose2D&) { return true; };
}

bool AnchoredWallOdometry::Confident(const FilterEstimate& e) {
  // Written so that a NaN is never confident.
  return e.spread_mm <= kConfidentMm && e.spread_deg <= kConfidentDeg && e.cluster_weight >= kConfidentWeight;
}

bool AnchoredWallOdometry::Within(const Pose2D& a, const Pose2D& b, double mm, double deg) {
  return std::hypot(a.x_mm - b.x_mm, a.y_mm - b.y_mm) <= mm && std::abs(NormalizeDeg(a.theta_deg - b.theta_deg)) <= deg;
}

Pose2D AnchoredWallOdometry::Blend(const Pose2D& a, const Pose2D& b, double gain) {
  return {a.x_mm + gain * (b.x_mm - a.x_mm), a.y_mm + gain * (b.y_mm - a.y_mm),
          NormalizeDeg(a.theta_deg + gain * NormalizeDeg(b.theta_deg - a.theta_deg))};
}

void AnchoredWallOdometry::StartRun() {
  // A new filter per run (its start prior is the taught starts), seeded
  // apart per run so runs of one tracker do not repeat their draws.
  localiser_ = std::make_unique<localisation::PlaceLocaliser>(map_, options_, seed_ + static_cast<uint64_t>(runs_++));
  estimate_.reset();
  anchor_.reset();
  onset_w_.reset();
  recovery_.reset();
  last_odometry_.reset();
  scans_ = confident_steps_ = surprise_steps_ = start_steps_ = onset_steps_ = recovery_steps_ = 0;
}

std::optional<Pose2D> AnchoredWallOdometry::Update(const Scan& scan, const StepContext& context) {
  // The same new-run rule as WallAlignedOdometry's (the run clock does not increase).
  const bool new_run = !last_run_time_s_ || context.run_time_s <= *last_run_time_s_;
  last_run_time_s_ = context.run_time_s;
  if (new_run && map_ && !map_->nodes.empty()) StartRun();
  const std::optional<Pose2D> w = frame_.Update(scan, context);
  if (!w || !localiser_) return w;
  if (scans_ == 0) start_w_ = *w;
  // The recovery filter moves by the same increments as the first one.
  if (recovery_ && last_odometry_) recovery_->Predict(Between(*last_odometry_, *context.odometry));
  last_odometry_ = context.odometry;
  estimate_ = localiser_->Update(scan, context.odometry);
  if (!estimate_) return w;
  // While the filter still draws from the taught starts its estimate may
  // sit on a start that is not this run's: no anchor from it yet.
  if (++scans_ <= localisation::PlaceLocaliser::kStartScans) return w;
  const localisation::ParticleFilter& filter = localiser_->filter();
  const Pose2D& m = estimate_->pose;
  const double m_likelihood = filter.PoseLikelihood(m, scan);  // used up to three times below
  const bool explained = Confident(*estimate_) && m_likelihood >= kFilterLikelihood;
  confident_steps_ = explained ? confident_steps_ + 1 : 0;
  if (!anchor_) {
    if (confident_steps_ >= kAnchorSteps) {
      anchor_ = Compose(m, Inverse(*w));
      reference_likelihood_ = m_likelihood;
    }
    return w;
  }
  const Pose2D odometry_in_map = Compose(*anchor_, *w);
  const double odometry_likelihood = filter.PoseLikelihood(odometry_in_map, scan);
  // The onset of a surprise: the odometry's pose explains the scan much
  // worse than it did so far (the robot was moved between the last step and
  // this one, or something blocks the laser); over when it fits again.
  if (odometry_likelihood >= kOnsetRatio * reference_likelihood_) {
    reference_likelihood_ += kReferenceGain * (odometry_likelihood - reference_likelihood_);
    onset_w_.reset();
    start_steps_ = onset_steps_ = recovery_steps_ = 0;
    recovery_.reset();
  } else if (!onset_w_) {
    onset_w_ = *w;
  }
  if (onset_w_) ++onset_steps_;
  // Lifted and put back where the run began: the run's start moved on by
  // the odometry since the onset explains the scan (no filter needed). One
  // pose given by the start prior, so it needs less evidence than the
  // filter's anywhere (kOnsetRatio, not kSurpriseRatio).
  if (onset_w_) {
    const Pose2D back = Compose(start_w_, Between(*onset_w_, *w));
    const double back_likelihood = filter.PoseLikelihood(Compose(*anchor_, back), scan);
    const bool at_start = back_likelihood >= kFilterLikelihood &&
                          odometry_likelihood < kOnsetRatio * back_likelihood &&
                          !Within(back, *w, kSurpriseMm, kSurpriseDeg);
    start_steps_ = at_start ? start_steps_ + 1 : 0;
    if (start_steps_ >= kSurpriseSteps) return Reanchor(back);
  }
  // The anchor follows the filter while both agree and the odometry fits
  // (a filter moved with the odometry by a kidnap agrees with it too).
  if (!onset_w_ && explained && Within(odometry_in_map, m, kAgreeMm, kAgreeDeg)) {
    anchor_ = Blend(*anchor_, Compose(m, Inverse(*w)), kFollowGain);
    surprise_steps_ = 0;
    return w;
  }
  if (Contradicts(*estimate_, m_likelihood, odometry_in_map, odometry_likelihood)) {
    ++surprise_steps_;
  } else {
    surprise_steps_ = 0;
  }
  // The laser says the robot is at m; where that lies from this run's start.
  if (surprise_steps_ >= kSurpriseSteps) return Reanchor(Between(*anchor_, m));
  // The second filter, from the taught way, when the surprise lasts.
  if (onset_w_ && !recovery_ && onset_steps_ >= kSurpriseSteps) StartRecovery(scan);
  if (!recovery_) return w;
  if (onset_steps_ > kSurpriseSteps) recovery_->Correct(scan, recovery_priors_);
  const FilterEstimate r = recovery_->Estimate();
  const bool recovered = Confident(r) && Contradicts(r, recovery_->PoseLikelihood(r.pose, scan), odometry_in_map,
                                                     odometry_likelihood);
  recovery_steps_ = recovered ? recovery_steps_ + 1 : 0;
  if (recovery_steps_ >= kSurpriseSteps) return Reanchor(Between(*anchor_, r.pose));
  return w;
}

bool AnchoredWallOdometry::Contradicts(const FilterEstimate& e, double likelihood, const Pose2D& odometry_in_map,
                                       double odometry_likelihood) const {
  // In a corridor a pose displaced along it still explains the side walls,
  // so the odometry's pose is judged against the filter's, not alone. Only
  // where the map knows what the odometry's pose should see (a taught pose
  // near it, driven the taught way), and only onto such a place, on the
  // taught way of this run's frame: a robot that strays off what was taught
  // sees walls the map lacks, and a filter may explain that scan better at
  // a look-alike or at the twin.
  return Confident(e) && likelihood >= kFilterLikelihood && !Within(odometry_in_map, e.pose, kSurpriseMm, kSurpriseDeg) &&
         odometry_likelihood < kSurpriseRatio * likelihood && map_->HasNodeNear(odometry_in_map) &&
         map_->HasNodeNear(e.pose) && taught_way_(Between(*anchor_, e.pose));
}

void AnchoredWallOdometry::StartRecovery(const Scan& scan) {
  // The taught poses that lie on the taught way in this run's frame (all of
  // them when none does), each spread by the filter's prior sd.
  recovery_priors_.clear();
  for (const Pose2D& node : map_->nodes) {
    if (taught_way_(Between(*anchor_, node))) recovery_priors_.push_back(node);
  }
  if (recovery_priors_.empty()) recovery_priors_ = map_->nodes;
  recovery_ = std::make_unique<localisation::ParticleFilter>(&map_->field, options_,
                                                             seed_ ^ (0x7265636f76ULL + static_cast<uint64_t>(runs_)));
  recovery_->Reset(recovery_priors_, true);
  recovery_->Correct(scan, recovery_priors_);
  recovery_steps_ = 0;
}

Pose2D AnchoredWallOdometry::Reanchor(const Pose2D& pose) {
  surprise_steps_ = start_steps_ = onset_steps_ = recovery_steps_ = 0;
  onset_w_.reset();
  recovery_.reset();
  ++reanchors_;
  return frame_.Reanchor(pose);
}

std::optional<PlaceEstimate> AnchoredWallOdometry::Place() const {
  if (!estimate_ || !map_) return std::nullopt;
  return localisation::PlaceEstimateOf(*estimate_, *map_);
}

std::string AnchoredWallOdometry::Describe() const {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << "wall frame: odometry heading "
      << (frame_.correction_deg() >= 0 ? "+" : "") << frame_.correction_deg() << " deg";
  if (!frame_.aligned()) out << " (no wall seen yet)";
  if (!localiser_) return out.str();
  out << " | " << (anchor_ ? "anchored" : "not anchored yet") << ", " << reanchors_
      << (reanchors_ == 1 ? " re-anchor" : " re-anchors");
  if (estimate_) {
    out << std::setprecision(0) << ", place (" << estimate_->pose.x_mm << ", " << estimate_->pose.y_mm << " mm, "
        << estimate_->pose.theta_deg << " deg) +-" << estimate_->spread_mm << " mm " << estimate_->spread_deg
        << " deg";
  }
  return out.str();
}

}  // namespace bayes_imitation
