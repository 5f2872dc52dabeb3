#ifndef BAYES_IMITATION_EXPERIMENTS_TRIAL_MONITOR_H_
#define BAYES_IMITATION_EXPERIMENTS_TRIAL_MONITOR_H_

#include <deque>
#include <limits>
#include <utility>
#include <optional>
#include <string>

#include "bayes_imitation/core/features/pose.h"
#include "bayes_imitation/experiments/route.h"
#include "bayes_imitation/sim/world.h"

namespace bayes_imitation {
namespace experiments {

// Follows a robot along a route: arc length (windowed projection, so it does
// not jump between parallel legs), distance off the route, best progress.
class RouteTracker {
 public:
  RouteTracker(const Route& route, const Pose2D& start);
  void Update(const Pose2D& pose);
  double s_mm() const { return s_mm_; }
  double lateral_mm() const { return lateral_mm_; }
  double best_s_mm() const { return best_s_mm_; }

 private:
  const Route& route_;
  double s_mm_ = 0.0, lateral_mm_ = 0.0, best_s_mm_ = 0.0;
};

// What made the teaching operator take over.
enum class LostReason { kNone, kNoProgress, kOffRoute, kAboutToTouch };
std::string ToString(LostReason reason);

// The objective "robot is lost" test of the teaching protocol.
struct LostOptions {
  double no_progress_s = 8.0;      // best arc length has not grown by min_progress_mm for this long
  double min_progress_mm = 150.0;
  double off_route_mm = 450.0;     // farther than this from the route
  double about_to_touch_mm = 60.0; // footprint closer than this to a wall or obstacle
};

// Decides, sample by sample, when the robot under the learned model is lost.
class LostDetector {
 public:
  LostDetector(const LostOptions& options, double start_time_s, double start_s_mm);
  // `s_mm` and `lateral_mm` from a RouteTracker, `clearance_mm` from a ClearanceMap.
  LostReason Update(double time_s, double s_mm, double lateral_mm, double clearance_mm);

 private:
  LostOptions options_;
  double progress_mark_s_mm_;
  double progress_mark_time_s_;
};

// How an evaluation trial ended.
enum class TrialOutcome { kRunning, kGoalReached, kStoppedAway, kLost, kBumped, kCompleted };
// "running", "goal_reached", "stopped_away", "lost", "bumped", "completed".
std::string ToString(TrialOutcome outcome);

// Evaluation rules (goal worlds: goal reached = within the goal's position
// and heading tolerance and stopped, before the time limit, no bump).
// "Stopped" is judged on the ground-truth pose, not on the commanded
// velocities (which jitter: the policy samples a Gaussian each scan): the
// robot stayed within stop_radius_mm and stop_turn_deg of where it is now for
// the whole window.
struct ClassifierOptions {
  double time_limit_s = 120.0;
  double stop_radius_mm = 50.0;
  double stop_turn_deg = 10.0;
  double goal_stopped_s = 2.0;       // stopped this long inside the goal: reached
  double away_stopped_s = 4.0;       // stopped this long elsewhere: stopped away
  double no_progress_s = 20.0;       // neither route progress nor the distance to the goal
  double min_progress_mm = 100.0;    //   improved by this much for this long: lost
  bool loop = false;                 // wall following: no goal; the time limit ends it as completed
};

// One sample of a trial as the classifier sees it (ground truth).
struct TrialSample {
  double time_s = 0.0;
  Pose2D pose;
  double trans_mm_s = 0.0;
  double rot_deg_s = 0.0;
  bool bumped = false;
  double travelled_mm = 0.0;
  double route_s_mm = 0.0;  // best progress along the route
};

// Classifies a trial from its samples; the first decided outcome sticks.
class TrialClassifier {
 public:
  TrialClassifier(const sim::Goal& goal, const ClassifierOptions& options);
  TrialOutcome Update(const TrialSample& sample);
  TrialOutcome outcome() const { return outcome_; }
  // Forgets the progress mark (the robot was lifted and put back at the start).
  void ResetProgress() { have_mark_ = false; }
  // Why and when, for the CSV ("time limit", "no progress for 20 s", ...).
  const std::string& detail() const { return detail_; }
  double decided_time_s() const { return decided_time_s_; }

 private:
  sim::Goal goal_;
  ClassifierOptions options_;
  TrialOutcome outcome_ = TrialOutcome::kRunning;
  std::string detail_;
  double decided_time_s_ = 0.0;
  // How long the robot has been within the stop radius and turn of its
  // current pose, from the recent samples.
  double StillFor(const TrialSample& sample) const;

  std::deque<std::pair<double, Pose2D>> recent_;  // the last away_stopped_s of poses
  bool have_mark_ = false;
  double mark_time_s_ = 0.0, mark_route_s_ = 0.0, mark_goal_dist_ = 0.0;
};

}  // namespace experiments
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_EXPERIMENTS_TRIAL_MONITOR_H_
