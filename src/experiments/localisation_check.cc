#include "bayes_imitation/experiments/localisation_check.h"

#include <cmath>

#include "bayes_imitation/sim/world.h"

namespace bayes_imitation {
namespace experiments {

bool WithinLocalisationBounds(const Pose2D& estimate, const Pose2D& truth, const LocalisationBounds& bounds) {
  return std::hypot(estimate.x_mm - truth.x_mm, estimate.y_mm - truth.y_mm) <= bounds.position_mm &&
         std::abs(sim::AngleDiffDeg(estimate.theta_deg, truth.theta_deg)) <= bounds.heading_deg;
}

void LocalisationCounter::Add(double time_s, const std::optional<Pose2D>& estimate, const Pose2D& truth) {
  if (!estimate) return;
  ++steps_;
  if (!WithinLocalisationBounds(*estimate, truth, bounds_)) return;
  ++within_;
  if (moved_at_s_ && !recovery_s_) recovery_s_ = time_s - *moved_at_s_;
}

void LocalisationCounter::Moved(double time_s) {
  moved_at_s_ = time_s;
  recovery_s_.reset();
}

std::optional<double> LocalisationCounter::Share() const {
  if (steps_ == 0) return std::nullopt;
  return static_cast<double>(within_) / static_cast<double>(steps_);
}

}  // namespace experiments
}  // namespace bayes_imitation
