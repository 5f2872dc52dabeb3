#include "bayes_imitation/sim/scan_feed.h"

namespace bayes_imitation {
namespace sim {

std::optional<Scan> ScanFeed::Next(const Simulator& sim) {
  if (sim.scan_count() == seen_count_) return std::nullopt;
  seen_count_ = sim.scan_count();
  const std::optional<Scan> scan = sim.LatestScan();
  if (!scan || (last_time_s_ && !(scan->time_s > *last_time_s_))) return std::nullopt;
  last_time_s_ = scan->time_s;
  return scan;
}

}  // namespace sim
}  // namespace bayes_imitation
