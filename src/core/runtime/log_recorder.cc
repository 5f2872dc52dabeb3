#include "bayes_imitation/core/runtime/log_recorder.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace bayes_imitation {

LogRecorder::LogRecorder(const std::string& path, bool overwrite,
                         std::shared_ptr<const FeatureModelInterface> live_model)
    : path_(path) {
  std::error_code no_file;
  const uintmax_t existing_bytes = std::filesystem::file_size(path, no_file);
  if (!no_file && existing_bytes > 0 && !overwrite) {
    throw std::runtime_error(path + ": log exists; choose another ~log or set ~overwrite_log");
  }
  writer_ = std::make_unique<ScanLogWriter>(path);  // throws naming the path
  if (live_model) {
    learner_ = std::make_unique<SessionLearner>(Model(std::move(live_model)), path, SessionTotals::kRecordOrder);
  }
}

void LogRecorder::Record(const RecordedStep& step) {
  if (!VelocityProblem(step.velocities.trans_mm_s, step.velocities.rot_deg_s).empty()) {
    ++skipped_bad_velocity_;
    return;
  }
  ScanLogRecord record;
  if (!first_s_) first_s_ = step.scan.time_s;
  record.scan_id = records_ + 1;
  record.time_s = step.scan.time_s - *first_s_;
  record.run_time_s = step.context.run_time_s;  // the session's clock: a takeover does not restart it
  record.trans_mm_s = step.velocities.trans_mm_s;
  record.rot_deg_s = step.velocities.rot_deg_s;
  if (step.context.odometry) record.robot_global = *step.context.odometry;
  record.scan = step.scan;
  record.scan.time_s = record.time_s;
  writer_->Write(record);
  ++records_;
  if (learner_) {
    learner_->Add(record, live_context_.Next(record));
  }
}

}  // namespace bayes_imitation
