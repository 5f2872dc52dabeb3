#ifndef BAYES_IMITATION_URG_CLOCK_SYNC_H_
#define BAYES_IMITATION_URG_CLOCK_SYNC_H_

#include <cstdint>

namespace bayes_imitation {
namespace urg {

// Maps the URG's 24-bit millisecond time stamps to host time. The offset is
// the smallest (host receive time - sensor time) seen, the sample with the
// least transmission delay, allowed to creep up slowly so clock drift and a
// sensor timer reset do not freeze it; a stamp never lies after its receipt.
class ClockSync {
 public:
  // `drift_rate` is how fast (s per s) the offset may grow.
  explicit ClockSync(double drift_rate = 1e-3) : drift_rate_(drift_rate) {}

  // Host time (s, same clock as `host_receive_s`) at which the scan with
  // sensor stamp `sensor_ms` was taken.
  double Update(uint32_t sensor_ms, double host_receive_s);
  // Forgets everything (after a reconnect the sensor clock restarts).
  void Reset() { initialized_ = false; }

 private:
  double drift_rate_;
  bool initialized_ = false;
  uint32_t last_raw_ms_ = 0;
  int64_t wraps_ = 0;
  double last_host_s_ = 0.0;
  double offset_s_ = 0.0;
};

}  // namespace urg
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_URG_CLOCK_SYNC_H_
