#include "bayes_imitation/core/runtime/drive_arbiter.h"

namespace bayes_imitation {

std::string ToString(Driver driver) {
  switch (driver) {
    case Driver::kRobot:
      return "robot";
    case Driver::kOperator:
      return "operator";
    case Driver::kPaused:
      return "paused";
  }
  return "unknown";
}

DriveArbiter::DriveArbiter(const DriveArbiterOptions& options)
    : options_(options), autonomy_enabled_(!options.start_paused) {}

void DriveArbiter::OnOperatorCommand(double now_s) { last_operator_command_s_ = now_s; }

void DriveArbiter::OnValidScan(double now_s, std::optional<double> steady_s) {
  last_valid_scan_s_ = now_s;
  if (steady_s) last_valid_scan_steady_s_ = steady_s;
}

void DriveArbiter::SetAutonomyEnabled(bool enabled) {
  autonomy_enabled_ = enabled;
  if (enabled) EndTakeover();
}

void DriveArbiter::EndTakeover() { last_operator_command_s_.reset(); }

bool DriveArbiter::OperatorActive(double now_s) const {
  if (!last_operator_command_s_) return false;
  if (options_.takeover_quiet_s <= 0.0) return true;
  return now_s - *last_operator_command_s_ < options_.takeover_quiet_s;
}

Driver DriveArbiter::CurrentDriver(double now_s) const {
  if (OperatorActive(now_s)) return Driver::kOperator;
  return autonomy_enabled_ ? Driver::kRobot : Driver::kPaused;
}

bool DriveArbiter::ScanWatchdogExpired(double now_s, std::optional<double> steady_s) const {
  if (!last_valid_scan_s_ || now_s - *last_valid_scan_s_ > options_.scan_timeout_s) return true;
  return steady_s && last_valid_scan_steady_s_ &&
         *steady_s - *last_valid_scan_steady_s_ > options_.scan_timeout_s;
}

}  // namespace bayes_imitation
