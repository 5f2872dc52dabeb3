#include "bayes_imitation/core/localisation/place_mapper.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "bayes_imitation/core/localisation/pose_math.h"

namespace bayes_imitation {
namespace localisation {
namespace {

FilterOptions MapperFilterOptions(double laser_x_mm) {
  FilterOptions o;
  o.laser_x_mm = laser_x_mm;
  // Recovery only while localising a new run: Observe passes no priors when tracking.
  o.recovery = true;
  return o;
}

}  // namespace

PlaceMapper::PlaceMapper(PlaceMap initial, double laser_x_mm, uint64_t seed)
    : map_(std::make_unique<PlaceMap>(std::move(initial))),
      filter_(&map_->field, MapperFilterOptions(laser_x_mm), seed),
      laser_x_mm_(laser_x_mm) {}

void PlaceMapper::StartLocalising(const Scan& scan, const Pose2D& odometry, bool run_start) {
  localising_run_start_ = run_start;
  run_first_odometry_ = odometry;
  // A third of the particles per prior; the priors that exist share them.
  std::vector<std::vector<Pose2D>> sources;
  std::vector<std::pair<double, double>> spreads;  // sd mm, sd deg
  if (last_place_ && last_odometry_) {
    const Pose2D step = Between(*last_odometry_, odometry);
    const double l = std::hypot(step.x_mm, step.y_mm);
    const Pose2D continued = Compose(*last_place_, step);
    // Only when the scan agrees: a new run's odometry may start anywhere
    // (at zero, as RosAria's), and a wrong seed that happens to match a
    // look-alike place (the 180-degree twin) would win.
    if (filter_.PoseLikelihood(continued, scan) > kContinueLikelihood) {
      sources.push_back({continued});
      spreads.push_back({50.0 + 0.1 * l, 5.0 + 0.005 * l});
    }
  }
  if (!map_->starts.empty()) {
    sources.push_back(map_->starts);
    spreads.push_back({300.0, 30.0});
  }
  if (!map_->nodes.empty()) {
    sources.push_back(map_->nodes);
    spreads.push_back({150.0, 15.0});
  }
  const int n = filter_.options().particles;
  std::vector<Pose2D> poses;
  for (int i = 0; i < n; ++i) {
    const size_t s = static_cast<size_t>(i) % sources.size();
    const std::vector<Pose2D>& from = sources[s];
    poses.push_back(filter_.Jitter(from[(static_cast<size_t>(i) / sources.size()) % from.size()], spreads[s].first,
                                   spreads[s].second));
  }
  filter_.Reset(poses, false);
  tracking_ = false;
  localising_steps_ = 0;
  converged_steps_ = 0;
}

void PlaceMapper::Insert(const Scan& scan, const Pose2D& pose) {
  const double c = std::cos(DegToRad(pose.theta_deg)), s = std::sin(DegToRad(pose.theta_deg));
  bool changed = false;
  for (int b = 0; b < kScanBeams; ++b) {
    const double r = scan.ranges_mm[static_cast<size_t>(b)];
    if (!std::isfinite(r) || r < kMinValidRangeMm || r >= kMaxRangeMm) continue;
    const double a = DegToRad(BeamAngleDeg(b));
    const double bx = laser_x_mm_ + r * std::cos(a), by = r * std::sin(a);
    changed |= map_->field.AddHit(pose.x_mm + c * bx - s * by, pose.y_mm + s * bx + c * by);
  }
  if (changed) ++version_;
}

std::optional<Pose2D> PlaceMapper::Observe(const Scan& scan, const StepContext& context) {
  placed_last_ = false;
  if (!context.odometry) return std::nullopt;
  const Pose2D odometry = *context.odometry;
  // A new run: its clock starts again, or jumps (the taught steps of an
  // operator's takeover after the robot drove alone: its odometry may not
  // continue the last taught step's, e.g. a new run's starts at zero).
  const bool new_run = !last_run_time_s_ || context.run_time_s <= *last_run_time_s_ ||
                       context.run_time_s > *last_run_time_s_ + kRunGapS;
  last_run_time_s_ = context.run_time_s;

  if (map_->field.empty() && map_->nodes.empty()) {
    // The first taught step: the taught frame is its odometry frame.
    filter_.Reset({odometry}, false);
    tracking_ = true;
    first_run_ = true;
    last_odometry_ = odometry;
    last_place_ = odometry;
    Insert(scan, odometry);
    map_->MaybeAddNode(odometry);
    map_->MaybeAddStart(odometry);
    ++version_;
    placed_last_ = true;
    return odometry;
  }
  if (new_run || !last_odometry_) {
    first_run_ = false;
    // Only a run whose first taught step is its real start (a demonstration,
    // not an operator's takeover in the middle of a run) is a taught start.
    StartLocalising(scan, odometry, context.run_time_s < kStartWithinS);
  } else {
    filter_.Predict(Between(*last_odometry_, odometry));
    if (!tracking_) {  // by a quarter of the cloud's spread: wide while searching, fine when nearly there
      const FilterEstimate before = filter_.Estimate();
      filter_.Roughen(std::clamp(0.25 * before.spread_mm, 2.0, kRoughenMm),
                      std::clamp(0.25 * before.spread_deg, 0.2, kRoughenDeg));
    }
  }
  last_odometry_ = odometry;
  // While localising, amcl's recovery may re-seed from the priors.
  std::vector<Pose2D> priors;
  if (!tracking_) {
    priors = map_->starts;
    priors.insert(priors.end(), map_->nodes.begin(), map_->nodes.end());
  }
  filter_.Correct(scan, priors);
  const FilterEstimate e = filter_.Estimate();
  if (!tracking_) {
    ++localising_steps_;
    const int min_steps = localising_run_start_ ? kStartMinLocalisingSteps : kMinLocalisingSteps;
    const int held_steps = localising_run_start_ ? kStartConvergedSteps : kConvergedSteps;
    const bool converged = localising_steps_ >= min_steps && e.spread_mm < kConvergedMm &&
                           e.spread_deg < kConvergedDeg && e.cluster_weight > kConvergedWeight &&
                           filter_.PoseLikelihood(e.pose, scan) > kConvergedLikelihood;
    // Held while the cloud is still roughened: a direction the scans do not
    // pin (along a corridor) spreads out again and breaks it.
    converged_steps_ = converged ? converged_steps_ + 1 : 0;
    if (converged_steps_ < held_steps) return std::nullopt;
    tracking_ = true;
    // A run found from its start prior, or not against the taught way where
    // it converged, may grow the map; any other (a takeover placed against
    // the taught direction of travel: in a point-symmetric world perhaps the
    // 180-degree twin of where it is) keys its steps but adds no scans and no
    // nodes, so a wrong place never writes itself into the map and the
    // recovery's priors.
    growing_ = localising_run_start_ || !map_->AgainstTaughtWay(e.pose);
    tracked_steps_ = 0;
    bad_steps_ = 0;
    // The start is where the run began, not where its place converged:
    // carried back by the odometry increment since (a second or two).
    if (localising_run_start_) map_->MaybeAddStart(Compose(e.pose, Between(odometry, run_first_odometry_)));
  }
  bad_steps_ = filter_.last_likelihood() < kLostLikelihood ? bad_steps_ + 1 : 0;
  if (bad_steps_ >= kLostSteps) {  // lost: localise again from here
    StartLocalising(scan, odometry, false);
    return std::nullopt;
  }
  ++tracked_steps_;
  const bool settled = first_run_ || (tracked_steps_ > kSettleSteps && filter_.last_likelihood() > kInsertLikelihood);
  const bool tight = first_run_ ? e.spread_mm < 1.25 * kConvergedMm && e.spread_deg < 1.25 * kConvergedDeg
                                : e.spread_mm < kInsertSpreadMm && e.spread_deg < kInsertSpreadDeg;
  if (settled && tight && growing_) Insert(scan, e.pose);
  if (growing_ && map_->MaybeAddNode(e.pose)) ++version_;
  last_place_ = e.pose;
  placed_last_ = true;
  return e.pose;
}

void PlaceMapper::ObserveTruth(const Pose2D& world_pose) {
  if (map_->anchor || !placed_last_ || !last_place_) return;
  map_->anchor = Compose(world_pose, Inverse(*last_place_));
  ++version_;
}

}  // namespace localisation
}  // namespace bayes_imitation
