#ifndef BAYES_IMITATION_EXPERIMENTS_LOCALISATION_CHECK_H_
#define BAYES_IMITATION_EXPERIMENTS_LOCALISATION_CHECK_H_

#include <cstdint>
#include <optional>

#include "bayes_imitation/core/features/pose.h"

namespace bayes_imitation {
namespace experiments {

// When a localising model's estimate counts as right (issue 17's target).
struct LocalisationBounds {
  double position_mm = 150.0;
  double heading_deg = 10.0;
};

// Whether `estimate` is within the bounds of `truth` (both world mm, deg;
// the heading difference wrapped to (-180, 180]).
bool WithinLocalisationBounds(const Pose2D& estimate, const Pose2D& truth, const LocalisationBounds& bounds);

// Counts, over one trial's steps, how often a model's place estimate (its
// world pose) was within the bounds of the truth, and after the robot was
// moved (lift or kidnap) how long the estimate took to be back within them.
class LocalisationCounter {
 public:
  explicit LocalisationCounter(const LocalisationBounds& bounds = LocalisationBounds()) : bounds_(bounds) {}

  // One step at `time_s`: the estimate's world pose (nullopt: the model has
  // none this step; not counted) and the true pose.
  void Add(double time_s, const std::optional<Pose2D>& estimate, const Pose2D& truth);
  // The robot was put down elsewhere at `time_s`: the recovery clock starts.
  void Moved(double time_s);

  int64_t steps() const { return steps_; }    // steps with an estimate
  int64_t within() const { return within_; }  // of those, within the bounds
  // within / steps; nullopt without any step with an estimate.
  std::optional<double> Share() const;
  // Seconds from the last move to the first step within the bounds at or
  // after it; nullopt when never moved or not (yet) back.
  std::optional<double> recovery_s() const { return recovery_s_; }
  bool moved() const { return moved_at_s_.has_value(); }

 private:
  LocalisationBounds bounds_;
  int64_t steps_ = 0;
  int64_t within_ = 0;
  std::optional<double> moved_at_s_;
  std::optional<double> recovery_s_;
};

}  // namespace experiments
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_EXPERIMENTS_LOCALISATION_CHECK_H_
