#include "bayes_imitation/core/runtime/run_clock.h"

namespace bayes_imitation {

StepContext RunClock::Next(double time_s, const std::optional<Pose2D>& odometry) {
  new_run_ = !started_ || time_s < last_s_ || time_s - last_s_ > gap_s_;
  if (new_run_) {
    run_start_s_ = time_s;
    in_force_.reset();  // what was in force before the gap is not this run's action
  }
  started_ = true;
  last_s_ = time_s;
  StepContext context;
  context.odometry = odometry;
  context.previous = in_force_;
  context.run_time_s = time_s - run_start_s_;
  return context;
}

}  // namespace bayes_imitation
