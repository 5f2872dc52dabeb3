#include "bayes_imitation/experiments/trial_monitor.h"

#include <cmath>
#include <sstream>

namespace bayes_imitation {
namespace experiments {

RouteTracker::RouteTracker(const Route& route, const Pose2D& start) : route_(route) {
  const RouteProjection p = route_.Project({start.x_mm, start.y_mm});
  s_mm_ = best_s_mm_ = p.s_mm;
  lateral_mm_ = p.lateral_mm;
}

void RouteTracker::Update(const Pose2D& pose) {
  // A robot moves at most ~100 mm between samples: a window of 600 mm back
  // and ahead keeps it on its own leg.
  const RouteProjection p = route_.ProjectNear({pose.x_mm, pose.y_mm}, s_mm_, 600.0, 600.0);
  s_mm_ = p.s_mm;
  lateral_mm_ = p.lateral_mm;
  best_s_mm_ = std::max(best_s_mm_, s_mm_);
}

std::string ToString(LostReason reason) {
  switch (reason) {
    case LostReason::kNone: return "none";
    case LostReason::kNoProgress: return "no_progress";
    case LostReason::kOffRoute: return "off_route";
    case LostReason::kAboutToTouch: return "about_to_touch";
  }
  return "?";
}

LostDetector::LostDetector(const LostOptions& options, double start_time_s, double start_s_mm)
    : options_(options), progress_mark_s_mm_(start_s_mm), progress_mark_time_s_(start_time_s) {}

LostReason LostDetector::Update(double time_s, double s_mm, double lateral_mm, double clearance_mm) {
  if (clearance_mm < options_.about_to_touch_mm) return LostReason::kAboutToTouch;
  if (lateral_mm > options_.off_route_mm) return LostReason::kOffRoute;
  if (s_mm >= progress_mark_s_mm_ + options_.min_progress_mm) {
    progress_mark_s_mm_ = s_mm;
    progress_mark_time_s_ = time_s;
  }
  if (time_s - progress_mark_time_s_ > options_.no_progress_s) return LostReason::kNoProgress;
  return LostReason::kNone;
}

double TrialClassifier::StillFor(const TrialSample& sample) const {
  // Walk back from the newest sample while the pose stays close to now.
  double since = sample.time_s;
  for (auto it = recent_.rbegin(); it != recent_.rend(); ++it) {
    const double d = std::hypot(it->second.x_mm - sample.pose.x_mm, it->second.y_mm - sample.pose.y_mm);
    const double turn = std::abs(sim::AngleDiffDeg(it->second.theta_deg, sample.pose.theta_deg));
    if (d > options_.stop_radius_mm || turn > options_.stop_turn_deg) break;
    since = it->first;
  }
  return sample.time_s - since;
}

std::string ToString(TrialOutcome outcome) {
  switch (outcome) {
    case TrialOutcome::kRunning: return "running";
    case TrialOutcome::kGoalReached: return "goal_reached";
    case TrialOutcome::kStoppedAway: return "stopped_away";
    case TrialOutcome::kLost: return "lost";
    case TrialOutcome::kBumped: return "bumped";
    case TrialOutcome::kCompleted: return "completed";
  }
  return "?";
}

TrialClassifier::TrialClassifier(const sim::Goal& goal, const ClassifierOptions& options)
    : goal_(goal), options_(options) {}

TrialOutcome TrialClassifier::Update(const TrialSample& sample) {
  if (outcome_ != TrialOutcome::kRunning) return outcome_;
  std::ostringstream detail;
  const auto decide = [&](TrialOutcome outcome) {
    outcome_ = outcome;
    detail_ = detail.str();
    decided_time_s_ = sample.time_s;
    return outcome_;
  };
  if (sample.bumped) {
    detail << "bump at t=" << sample.time_s;
    return decide(TrialOutcome::kBumped);
  }
  recent_.emplace_back(sample.time_s, sample.pose);
  const double window = std::max(options_.goal_stopped_s, options_.away_stopped_s);
  while (recent_.size() > 1 && recent_[1].first <= sample.time_s - window) recent_.pop_front();
  const double still_for = StillFor(sample);
  const bool in_goal = !options_.loop && sample.travelled_mm >= goal_.min_travel_mm &&
                       sim::WithinGoal(goal_, sample.pose);
  if (in_goal && still_for >= options_.goal_stopped_s) {
    detail << "stopped in the goal at t=" << sample.time_s;
    return decide(TrialOutcome::kGoalReached);
  }
  if (!in_goal && still_for >= options_.away_stopped_s) {
    detail << "stopped " << std::lround(std::hypot(goal_.pose.x_mm - sample.pose.x_mm, goal_.pose.y_mm - sample.pose.y_mm))
           << " mm from the goal";
    return decide(TrialOutcome::kStoppedAway);
  }
  const double goal_dist = std::hypot(goal_.pose.x_mm - sample.pose.x_mm, goal_.pose.y_mm - sample.pose.y_mm);
  if (!have_mark_) {
    have_mark_ = true;
    mark_time_s_ = sample.time_s;
    mark_route_s_ = sample.route_s_mm;
    mark_goal_dist_ = goal_dist;
  }
  const bool progressed = sample.route_s_mm >= mark_route_s_ + options_.min_progress_mm ||
                          (!options_.loop && goal_dist <= mark_goal_dist_ - options_.min_progress_mm);
  // In the goal the robot has nothing left to progress to.
  if (progressed || in_goal) {
    mark_time_s_ = sample.time_s;
    mark_route_s_ = std::max(mark_route_s_, sample.route_s_mm);
    mark_goal_dist_ = std::min(mark_goal_dist_, goal_dist);
  }
  if (sample.time_s - mark_time_s_ > options_.no_progress_s) {
    detail << "no progress for " << options_.no_progress_s << " s";
    return decide(TrialOutcome::kLost);
  }
  if (sample.time_s >= options_.time_limit_s) {
    detail << "time limit " << options_.time_limit_s << " s";
    return decide(options_.loop ? TrialOutcome::kCompleted : TrialOutcome::kLost);
  }
  return outcome_;
}

}  // namespace experiments
}  // namespace bayes_imitation
