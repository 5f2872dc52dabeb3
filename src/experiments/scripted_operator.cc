#include "bayes_imitation/experiments/scripted_operator.h"

#include <algorithm>
#include <cmath>

namespace bayes_imitation {
namespace experiments {
namespace {

double Clamp(double v, double lo, double hi) { return std::max(lo, std::min(hi, v)); }

Pose2D Ahead(const Pose2D& pose, double mm) {
  const double a = pose.theta_deg * M_PI / 180.0;
  return {pose.x_mm + mm * std::cos(a), pose.y_mm + mm * std::sin(a), pose.theta_deg};
}

}  // namespace

ScriptedOperator::ScriptedOperator(const Route& route, const sim::Goal& goal, const ClearanceMap* clearance,
                                   const OperatorOptions& options)
    : route_(route), goal_(goal), clearance_(clearance), options_(options), rng_(options.seed) {}

void ScriptedOperator::TakeOver(double time_s, const Pose2D& pose, const sim::Twist2D& current,
                                std::optional<double> s_hint_mm) {
  const sim::PointMm p{pose.x_mm, pose.y_mm};
  s_mm_ = s_hint_mm ? route_.ProjectNear(p, *s_hint_mm, 1500.0, 1500.0).s_mm : route_.Project(p).s_mm;
  phase_ = OperatorPhase::kFollow;
  takeover_s_ = time_s;
  last_time_s_ = time_s;
  before_ = current;
  hand_ = current;
  acting_ = current;
  pending_.clear();
}

sim::Twist2D ScriptedOperator::Intended(double time_s, const Pose2D& pose) {
  const sim::PointMm p{pose.x_mm, pose.y_mm};
  s_mm_ = route_.ProjectNear(p, s_mm_, 300.0, 800.0).s_mm;
  const double c = clearance_->FootprintClearanceMm(pose);

  // Backing away from something in front, a person also turns the robot
  // back towards the route, so that driving on does not close in again
  // (backing straight along a wall it is nearly parallel to gains little
  // clearance and ends in a loop of short back-ups). The back-up ends with
  // enough clearance, or once the route lies ahead and driving on opens the gap.
  const auto back_up = [&]() -> sim::Twist2D {
    const sim::PointMm carrot = route_.PointAt(route_.loop() ? s_mm_ + options_.lookahead_mm
                                                             : std::min(s_mm_ + options_.lookahead_mm, route_.Length()));
    const double bearing = std::atan2(carrot.y_mm - p.y_mm, carrot.x_mm - p.x_mm) * 180.0 / M_PI;
    const double err = sim::AngleDiffDeg(bearing, pose.theta_deg);
    return {-100.0, Clamp(options_.turn_gain * err, -options_.max_rot_deg_s / 2, options_.max_rot_deg_s / 2)};
  };
  const bool closing_in = clearance_->FootprintClearanceMm(Ahead(pose, 30.0)) < c;
  if (phase_ == OperatorPhase::kBackUp) {
    if (c >= 2.0 * options_.backup_clearance_mm || !closing_in) phase_ = OperatorPhase::kFollow;
    else return back_up();
  }
  if (phase_ == OperatorPhase::kFollow && c < options_.backup_clearance_mm && closing_in) {
    phase_ = OperatorPhase::kBackUp;
    return back_up();
  }

  const double dist_goal = std::hypot(goal_.pose.x_mm - p.x_mm, goal_.pose.y_mm - p.y_mm);
  if (phase_ == OperatorPhase::kFollow && !route_.loop() &&
      (dist_goal < options_.goal_reach_mm ||
       (route_.Length() - s_mm_ < options_.goal_reach_mm && dist_goal < 3.0 * options_.goal_reach_mm))) {
    phase_ = OperatorPhase::kAlign;
  }
  if (phase_ == OperatorPhase::kAlign) {
    const double err = sim::AngleDiffDeg(goal_.pose.theta_deg, pose.theta_deg);
    if (std::abs(err) < options_.goal_heading_deg) {
      phase_ = OperatorPhase::kHold;
      hold_since_s_ = time_s;
    } else {
      const double rot = Clamp(options_.turn_gain * err, -options_.max_rot_deg_s / 2, options_.max_rot_deg_s / 2);
      return {0.0, std::copysign(std::max(std::abs(rot), 6.0), err)};
    }
  }
  if (phase_ == OperatorPhase::kHold || phase_ == OperatorPhase::kDone) {
    if (time_s - hold_since_s_ >= options_.hold_at_goal_s + options_.reaction_delay_s) phase_ = OperatorPhase::kDone;
    return {0.0, 0.0};
  }

  // Pure pursuit towards the route point one lookahead ahead.
  const double carrot_s = route_.loop() ? s_mm_ + options_.lookahead_mm
                                        : std::min(s_mm_ + options_.lookahead_mm, route_.Length());
  const sim::PointMm carrot = route_.PointAt(carrot_s);
  const double bearing = std::atan2(carrot.y_mm - p.y_mm, carrot.x_mm - p.x_mm) * 180.0 / M_PI;
  const double err = sim::AngleDiffDeg(bearing, pose.theta_deg);
  const double rot = Clamp(options_.turn_gain * err, -options_.max_rot_deg_s, options_.max_rot_deg_s);
  double trans = options_.cruise_mm_s * Clamp(1.0 - std::abs(err) / options_.in_place_turn_deg, 0.0, 1.0);
  if (!route_.loop()) {
    // Slow down for the goal so the stop is gentle: v <= sqrt(2 a d).
    trans = std::min(trans, std::max(40.0, std::sqrt(2.0 * options_.approach_decel_mm_s2 * dist_goal)));
  }
  return {trans, rot};
}

sim::Twist2D ScriptedOperator::Command(double time_s, const Pose2D& pose) {
  const double dt = std::max(0.0, time_s - last_time_s_);
  last_time_s_ = time_s;
  pending_.emplace_back(time_s, Intended(time_s, pose));
  if (!InControl(time_s)) return before_;
  // The newest intention old enough to act now.
  while (!pending_.empty() && pending_.front().first <= time_s - options_.reaction_delay_s + 1e-9) {
    acting_ = pending_.front().second;
    pending_.pop_front();
  }
  const sim::Twist2D target = acting_;
  const double k = options_.hand_lag_s > 0 ? std::min(1.0, dt / options_.hand_lag_s) : 1.0;
  hand_.trans_mm_s += k * (target.trans_mm_s - hand_.trans_mm_s);
  hand_.rot_deg_s += k * (target.rot_deg_s - hand_.rot_deg_s);
  // A still hand on the stick sends exactly zero; a moving one wobbles.
  if (target.trans_mm_s == 0.0 && target.rot_deg_s == 0.0 && std::abs(hand_.trans_mm_s) < 5.0 &&
      std::abs(hand_.rot_deg_s) < 1.0) {
    hand_ = {0.0, 0.0};
    return hand_;
  }
  return {hand_.trans_mm_s + options_.trans_noise_mm_s * normal_(rng_),
          hand_.rot_deg_s + options_.rot_noise_deg_s * normal_(rng_)};
}

}  // namespace experiments
}  // namespace bayes_imitation
