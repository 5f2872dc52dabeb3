#include "bayes_imitation/sim/pacer.h"

#include <thread>

namespace bayes_imitation {
namespace sim {

RealTimePacer::RealTimePacer(double speed)
    : speed_(speed > 0 ? speed : 1.0), start_(std::chrono::steady_clock::now()) {}

void RealTimePacer::WaitUntil(double sim_time_s) {
  const auto due = start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                std::chrono::duration<double>(sim_time_s / speed_));
  std::this_thread::sleep_until(due);
}

}  // namespace sim
}  // namespace bayes_imitation
