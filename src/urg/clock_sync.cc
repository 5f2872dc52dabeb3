#include "bayes_imitation/urg/clock_sync.h"

#include <algorithm>

namespace bayes_imitation {
namespace urg {

double ClockSync::Update(uint32_t sensor_ms, double host_receive_s) {
  constexpr int64_t kWrap = int64_t{1} << 24;
  sensor_ms &= 0xFFFFFFu;
  // A stamp that goes back without wrapping means the timer was reset (RS).
  if (initialized_ && sensor_ms < last_raw_ms_ && sensor_ms + kWrap / 2 >= last_raw_ms_) {
    initialized_ = false;
  }
  if (!initialized_) {
    initialized_ = true;
    wraps_ = 0;
    last_raw_ms_ = sensor_ms;
    last_host_s_ = host_receive_s;
    offset_s_ = host_receive_s - sensor_ms * 1e-3;
    return host_receive_s;
  }
  // A stamp much smaller than the last one is a 24-bit wrap (every 4.66 h).
  if (sensor_ms + kWrap / 2 < last_raw_ms_) ++wraps_;
  last_raw_ms_ = sensor_ms;
  const double sensor_s = (wraps_ * kWrap + sensor_ms) * 1e-3;
  const double elapsed = std::max(0.0, host_receive_s - last_host_s_);
  last_host_s_ = host_receive_s;
  offset_s_ = std::min(offset_s_ + drift_rate_ * elapsed, host_receive_s - sensor_s);
  return sensor_s + offset_s_;
}

}  // namespace urg
}  // namespace bayes_imitation
