#include "bayes_imitation/core/localisation/place_mapper.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "bayes_imitation/core/localisation/pose_math.h"
#include "bayes_imitation/core/localisation/scan_matcher.h"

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

// Marks a scan's end points at `pose` in `field`; true when a cell was new.
bool InsertScan(const std::vector<float>& ranges_mm, const Pose2D& pose, double laser_x_mm, LikelihoodField* field) {
  const double c = std::cos(DegToRad(pose.theta_deg)), s = std::sin(DegToRad(pose.theta_deg));
  bool changed = false;
  for (int b = 0; b < kScanBeams; ++b) {
    const double r = ranges_mm[static_cast<size_t>(b)];
    if (!std::isfinite(r) || r < kMinValidRangeMm || r >= kMaxRangeMm) continue;
    const double a = DegToRad(BeamAngleDeg(b));
    const double bx = laser_x_mm + r * std::cos(a), by = r * std::sin(a);
    changed |= field->AddHit(pose.x_mm + c * bx - s * by, pose.y_mm + s * bx + c * by);
  }
  return changed;
}

}  // namespace

PlaceMapper::PlaceMapper(PlaceMap initial, double laser_x_mm, uint64_t seed, bool register_runs)
    : map_(std::make_unique<PlaceMap>(std::move(initial))),
      filter_(&map_->field, MapperFilterOptions(laser_x_mm), seed),
      laser_x_mm_(laser_x_mm),
      register_runs_(register_runs),
      initial_field_(map_->field) {
  node_at_.resize(map_->nodes.size());
  start_at_.resize(map_->starts.size());
}

PlaceMapper::Attachment PlaceMapper::AttachToKeyframe(const Pose2D& pose) const {
  if (segment_keyframe_ < 0) return Attachment();
  return {segment_keyframe_, Between(graph_.poses()[static_cast<size_t>(segment_keyframe_)], pose)};
}

void PlaceMapper::MaybeAddKeyframe(const Scan& scan, const Pose2D& odometry, const Pose2D& pose) {
  keyframe_last_ = false;
  if (segment_keyframe_ >= 0) {
    const Pose2D moved = Between(graph_.poses()[static_cast<size_t>(segment_keyframe_)], pose);
    if (std::hypot(moved.x_mm, moved.y_mm) < kKeyframeMm && std::fabs(moved.theta_deg) < kKeyframeDeg) return;
  }
  Keyframe kf;
  kf.run = run_;
  kf.placed = pose;
  kf.odometry = odometry;
  kf.points = ScanEndPoints(scan, laser_x_mm_);
  const int k = graph_.AddNode(pose);
  // Tied to the run's previous keyframe by the odometry and, where the
  // scans agree, by a match started from the odometry's increment. Across a
  // re-localisation the odometry goes on, but one of the two placements may
  // be wrong (a twin, a corner turned by 90 degrees): plain constraints
  // there dragged a rightly placed stretch 1.3 m away. So there they go in
  // only when the placements agree with the odometry, the odometry with the
  // robust loss. (Without registration the keyframes are kept for
  // Keyframes() alone.)
  if (register_runs_ && run_keyframe_ >= 0) {
    const Keyframe& prev = keyframes_[static_cast<size_t>(run_keyframe_)];
    PoseConstraint odo;
    odo.from = run_keyframe_;
    odo.to = k;
    odo.relative = Between(prev.odometry, odometry);
    odo.information = OdometryInformation(odo.relative, kOdometryBaseMm, kOdometryShare, kOdometryBaseDeg,
                                          kOdometryDegPerM);
    const bool same_segment = segment_keyframe_ == run_keyframe_;
    const Pose2D disagree = Between(Between(graph_.poses()[static_cast<size_t>(run_keyframe_)], pose), odo.relative);
    const bool agrees = std::hypot(disagree.x_mm, disagree.y_mm) < kSegmentAgreeMm &&
                        std::fabs(disagree.theta_deg) < kSegmentAgreeDeg;
    if (same_segment || agrees) {
      odo.robust = !same_segment;
      graph_.AddConstraint(odo);
      const MatchResult m = ScanMatcher(prev.points).Match(kf.points, odo.relative, false);
      if (m.accepted) graph_.AddConstraint({run_keyframe_, k, m.relative, m.information, true});
    }
  }
  // Loop closures: the nearest keyframes of other runs (or long ago in this
  // one) that overlap, each match verified against the twins and repeats.
  std::vector<std::pair<double, int>> near;
  for (size_t j = 0; j < keyframes_.size() && register_runs_; ++j) {
    const Keyframe& other = keyframes_[j];
    if (other.run == run_ && static_cast<int>(j) > run_keyframe_ - kLoopSkipKeyframes) continue;
    const Pose2D rel = Between(graph_.poses()[j], pose);
    const double d = std::hypot(rel.x_mm, rel.y_mm);
    if (d < kLoopRadiusMm && std::fabs(rel.theta_deg) < kLoopHeadingDeg) near.push_back({d, static_cast<int>(j)});
  }
  std::sort(near.begin(), near.end());
  for (size_t n = 0; n < near.size() && static_cast<int>(n) < kMaxLoopMatches; ++n) {
    const int j = near[n].second;
    const Pose2D guess = Between(graph_.poses()[static_cast<size_t>(j)], pose);
    const MatchResult m = ScanMatcher(keyframes_[static_cast<size_t>(j)].points).Match(kf.points, guess, true);
    if (m.accepted) graph_.AddConstraint({j, k, m.relative, m.information, true});
  }
  keyframes_.push_back(std::move(kf));
  if (register_runs_) ++version_;  // the learned map (OptimisedMap) changes with the graph
  run_keyframe_ = k;
  segment_keyframe_ = k;
  keyframe_last_ = true;
}

void PlaceMapper::Rebuild(const std::vector<Pose2D>& keyframe_poses, PlaceMap* map) const {
  map->field = initial_field_;
  for (const MapScan& m : map_scans_) {
    InsertScan(m.ranges_mm, Compose(keyframe_poses[static_cast<size_t>(m.at.keyframe)], m.at.relative), laser_x_mm_,
               &map->field);
  }
  for (size_t i = 0; i < node_at_.size() && i < map->nodes.size(); ++i) {
    const Attachment& a = node_at_[i];
    if (a.keyframe >= 0) map->nodes[i] = Compose(keyframe_poses[static_cast<size_t>(a.keyframe)], a.relative);
  }
  for (size_t i = 0; i < start_at_.size() && i < map->starts.size(); ++i) {
    const Attachment& a = start_at_[i];
    if (a.keyframe >= 0) map->starts[i] = Compose(keyframe_poses[static_cast<size_t>(a.keyframe)], a.relative);
  }
}

void PlaceMapper::Optimise() {
  // Not for a handful of new keyframes: each solve covers the whole graph.
  if (!register_runs_ || graph_.poses().size() < optimised_keyframes_ + kOptimiseEveryKeyframes) return;
  optimised_keyframes_ = graph_.poses().size();
  std::optional<Pose2D> last_rel;
  if (last_place_ && run_keyframe_ >= 0) last_rel = Between(graph_.poses()[static_cast<size_t>(run_keyframe_)], *last_place_);
  if (!graph_.Optimise(0)) return;
  Rebuild(graph_.poses(), map_.get());
  if (last_rel) last_place_ = Compose(graph_.poses()[static_cast<size_t>(run_keyframe_)], *last_rel);
  ++version_;
}

PlaceMap PlaceMapper::OptimisedMap() const {
  PlaceMap out = *map_;
  if (!register_runs_ || graph_.poses().size() == optimised_keyframes_) return out;
  PoseGraph graph = graph_;
  if (graph.Optimise(0)) Rebuild(graph.poses(), &out);
  return out;
}

std::vector<PlaceMapper::KeyframeView> PlaceMapper::Keyframes() const {
  PoseGraph graph = graph_;
  if (graph.poses().size() != optimised_keyframes_) graph.Optimise(0);
  std::vector<KeyframeView> out;
  for (size_t k = 0; k < keyframes_.size(); ++k) {
    out.push_back({keyframes_[k].run, keyframes_[k].placed, graph.poses()[k], keyframes_[k].truth});
  }
  return out;
}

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
  std::vector<float> ranges(scan.ranges_mm.begin(), scan.ranges_mm.end());
  const bool changed = InsertScan(ranges, pose, laser_x_mm_, &map_->field);
  // Kept on its keyframe so an optimisation can put it again.
  const Attachment at = AttachToKeyframe(pose);
  if (register_runs_ && at.keyframe >= 0) map_scans_.push_back({at, std::move(ranges)});
  if (changed) ++version_;
}

std::optional<Pose2D> PlaceMapper::Observe(const Scan& scan, const StepContext& context) {
  placed_last_ = false;
  keyframe_last_ = false;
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
    run_keyframe_ = segment_keyframe_ = -1;
    MaybeAddKeyframe(scan, odometry, odometry);  // keyframe 0: the graph's fixed node
    Insert(scan, odometry);
    if (map_->MaybeAddNode(odometry)) node_at_.push_back(AttachToKeyframe(odometry));
    const size_t starts = map_->starts.size();
    map_->MaybeAddStart(odometry);
    if (map_->starts.size() > starts) start_at_.push_back(AttachToKeyframe(odometry));
    ++version_;
    placed_last_ = true;
    return odometry;
  }
  if (new_run || !last_odometry_) {
    first_run_ = false;
    // What was taught so far registered, before the new run is localised in it.
    Optimise();
    ++run_;
    run_keyframe_ = segment_keyframe_ = -1;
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
    if (localising_run_start_) pending_start_ = Compose(e.pose, Between(odometry, run_first_odometry_));
  }
  bad_steps_ = filter_.last_likelihood() < kLostLikelihood ? bad_steps_ + 1 : 0;
  if (bad_steps_ >= kLostSteps) {  // lost: localise again from here
    Optimise();
    segment_keyframe_ = -1;
    pending_start_.reset();
    StartLocalising(scan, odometry, false);
    return std::nullopt;
  }
  ++tracked_steps_;
  const bool settled = first_run_ || (tracked_steps_ > kSettleSteps && filter_.last_likelihood() > kInsertLikelihood);
  const bool tight = first_run_ ? e.spread_mm < 1.25 * kConvergedMm && e.spread_deg < 1.25 * kConvergedDeg
                                : e.spread_mm < kInsertSpreadMm && e.spread_deg < kInsertSpreadDeg;
  if (growing_) MaybeAddKeyframe(scan, odometry, e.pose);
  if (pending_start_) {
    const size_t starts = map_->starts.size();
    map_->MaybeAddStart(*pending_start_);
    if (map_->starts.size() > starts) start_at_.push_back(AttachToKeyframe(*pending_start_));
    pending_start_.reset();
  }
  if (settled && tight && growing_) Insert(scan, e.pose);
  if (growing_ && map_->MaybeAddNode(e.pose)) {
    node_at_.push_back(AttachToKeyframe(e.pose));
    ++version_;
  }
  last_place_ = e.pose;
  placed_last_ = true;
  return e.pose;
}

void PlaceMapper::ObserveTruth(const Pose2D& world_pose) {
  if (keyframe_last_ && !keyframes_.empty()) keyframes_.back().truth = world_pose;
  if (map_->anchor || !placed_last_ || !last_place_) return;
  map_->anchor = Compose(world_pose, Inverse(*last_place_));
  ++version_;
}

}  // namespace localisation
}  // namespace bayes_imitation
