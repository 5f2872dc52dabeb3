#ifndef BAYES_IMITATION_EXPERIMENTS_SCRIPTED_OPERATOR_H_
#define BAYES_IMITATION_EXPERIMENTS_SCRIPTED_OPERATOR_H_

#include <cstdint>
#include <deque>
#include <optional>
#include <random>

#include "bayes_imitation/core/features/pose.h"
#include "bayes_imitation/experiments/clearance.h"
#include "bayes_imitation/experiments/route.h"
#include "bayes_imitation/sim/diff_drive.h"
#include "bayes_imitation/sim/world.h"

namespace bayes_imitation {
namespace experiments {

// How the scripted operator drives: numbers of a careful person with a
// remote, not the robot's maxima (1000 mm/s, 100 deg/s).
struct OperatorOptions {
  double cruise_mm_s = 300.0;      // straight-line speed
  double max_rot_deg_s = 40.0;     // fastest turn
  double turn_gain = 1.5;          // deg/s of rotation per degree of heading error
  double lookahead_mm = 450.0;     // how far ahead on the route it steers to
  double in_place_turn_deg = 60.0; // heading errors above this: turn on the spot
  double approach_decel_mm_s2 = 150.0;  // slows down for the goal at this rate
  double reaction_delay_s = 0.3;   // a command acts this long after what prompted it
  double hand_lag_s = 0.25;        // first-order lag of the thumb on the stick
  double trans_noise_mm_s = 10.0;  // Gaussian command noise while moving (seeded)
  double rot_noise_deg_s = 2.0;
  double goal_reach_mm = 40.0;     // then it turns on the spot to the goal heading
  double goal_heading_deg = 3.0;   // then it stops
  double hold_at_goal_s = 3.0;     // and holds still, so the stop is in the data
  double backup_clearance_mm = 60.0;  // closer than this in front: back away
  uint64_t seed = 0;
};

// Phase of the operator's drive.
enum class OperatorPhase { kFollow, kBackUp, kAlign, kHold, kDone };

// A demonstrator that drives the simulated robot from ground truth the learner
// never sees (the true pose, the world's route and goal): pure pursuit along
// the route at teleoperation speeds, a reaction delay, a lagging hand and
// small seeded command noise. It stops facing the goal wall at qf, or, on a
// loop route (wall following), laps forever. Call Command once per scan.
class ScriptedOperator {
 public:
  // `goal` is ignored for a loop route. `clearance` must outlive the operator.
  ScriptedOperator(const Route& route, const sim::Goal& goal, const ClearanceMap* clearance,
                   const OperatorOptions& options);

  // Takes the stick at `time_s` with the robot at `pose` moving at
  // `current` (a takeover or the start of a demonstration): finds its place
  // on the route; until the reaction delay has passed the robot keeps
  // `current`. `s_hint_mm`: the robot's tracked arc length, so the operator
  // resumes on the right leg of the route (global projection without it).
  void TakeOver(double time_s, const Pose2D& pose, const sim::Twist2D& current,
                std::optional<double> s_hint_mm = std::nullopt);
  // The command to send at `time_s` given the true pose now.
  sim::Twist2D Command(double time_s, const Pose2D& pose);
  // Whether the operator's own commands act yet (the reaction delay is over).
  bool InControl(double time_s) const { return time_s >= takeover_s_ + options_.reaction_delay_s - 1e-9; }
  // Stopped at the goal and held it.
  bool Done() const { return phase_ == OperatorPhase::kDone; }
  OperatorPhase phase() const { return phase_; }
  // Arc length of the robot along the route.
  double route_s_mm() const { return s_mm_; }

 private:
  sim::Twist2D Intended(double time_s, const Pose2D& pose);

  const Route& route_;
  const sim::Goal goal_;
  const ClearanceMap* clearance_;
  const OperatorOptions options_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  OperatorPhase phase_ = OperatorPhase::kFollow;
  double s_mm_ = 0.0;
  double takeover_s_ = 0.0;
  double hold_since_s_ = 0.0;
  double last_time_s_ = 0.0;
  sim::Twist2D before_;  // what the robot did when the operator took over
  sim::Twist2D acting_;  // the intention acting now (after the delay)
  sim::Twist2D hand_;    // the lagged stick position
  std::deque<std::pair<double, sim::Twist2D>> pending_;  // intended commands, oldest first
};

}  // namespace experiments
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_EXPERIMENTS_SCRIPTED_OPERATOR_H_
