#ifndef BAYES_IMITATION_HAL_RANGE_DEVICE_H_
#define BAYES_IMITATION_HAL_RANGE_DEVICE_H_

#include <optional>

#include "bayes_imitation/core/features/scan.h"

namespace bayes_imitation {

// A laser that holds its latest reading, shaped like ARIA's ArRangeDevice.
// Implemented by the simulated laser and the URG driver.
class RangeDeviceInterface {
 public:
  virtual ~RangeDeviceInterface() = default;

  // The latest scan in the paper's 161-beam geometry with its time stamp, or
  // nullopt if none has arrived yet.
  virtual std::optional<Scan> LatestScan() const = 0;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_HAL_RANGE_DEVICE_H_
