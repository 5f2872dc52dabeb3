#ifndef BAYES_IMITATION_CORE_FEATURES_READING_H_
#define BAYES_IMITATION_CORE_FEATURES_READING_H_

#include <cmath>
#include <optional>

#include "bayes_imitation/core/features/scan.h"

namespace bayes_imitation {

// The spec's validity rule for one raw reading in mm: values in [20, 3995] are
// kept, anything above 3995 (and +inf) reads 3995, values below 20 mm (URG
// error codes), NaN and -inf are invalid (nullopt).
inline std::optional<double> ValidReadingMm(double raw_mm) {
  if (std::isnan(raw_mm) || raw_mm < kMinValidRangeMm) return std::nullopt;
  return raw_mm > kMaxRangeMm ? kMaxRangeMm : raw_mm;
}

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_FEATURES_READING_H_
