#ifndef BAYES_IMITATION_SIM_SCAN_FEED_H_
#define BAYES_IMITATION_SIM_SCAN_FEED_H_

#include <cstdint>
#include <optional>

#include "bayes_imitation/core/features/scan.h"
#include "bayes_imitation/sim/simulator.h"

namespace bayes_imitation {
namespace sim {

// Which of the simulator's scans a scan topic gets (sim_node): each new scan
// once, and never two with the same stamp. A placement (set_pose, reset)
// takes a scan at once; right after a step that took a scheduled scan that
// one is already out with the same time, and a second message with its stamp
// would break the one-scan-per-stamp rule of a laser driver (a URG sends one
// scan per period; consumers key on the stamp). Such a placement scan is left
// out: the next scheduled scan, one period later, shows the placed robot.
class ScanFeed {
 public:
  // The simulator's latest scan when it is new since the last call and later
  // than the last scan returned; nullopt otherwise.
  std::optional<Scan> Next(const Simulator& sim);

 private:
  int64_t seen_count_ = 0;
  std::optional<double> last_time_s_;
};

}  // namespace sim
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_SIM_SCAN_FEED_H_
