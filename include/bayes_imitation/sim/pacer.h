#ifndef BAYES_IMITATION_SIM_PACER_H_
#define BAYES_IMITATION_SIM_PACER_H_

#include <chrono>

namespace bayes_imitation {
namespace sim {

// Real-time mode: sleeps so simulated time runs `speed` times wall-clock
// time. Headless runs simply do not use one (as fast as possible).
class RealTimePacer {
 public:
  explicit RealTimePacer(double speed = 1.0);
  // Blocks until wall-clock time has caught up with `sim_time_s`.
  void WaitUntil(double sim_time_s);

 private:
  double speed_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace sim
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_SIM_PACER_H_
