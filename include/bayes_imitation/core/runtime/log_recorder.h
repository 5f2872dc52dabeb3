#ifndef BAYES_IMITATION_CORE_RUNTIME_LOG_RECORDER_H_
#define BAYES_IMITATION_CORE_RUNTIME_LOG_RECORDER_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/learning/learn_from_source.h"
#include "bayes_imitation/core/learning/session_learner.h"
#include "bayes_imitation/core/runtime/session.h"
#include "bayes_imitation/core/io/scan_log.h"

namespace bayes_imitation {

// Records a session's steps as a scan log (the robot's teaching and
// corrections logs): scan ids from 1, times from the first record, odometry
// as robotGlobal, each record flushed (Ctrl-C or a crash loses nothing
// written). Optionally learns each record live into a table (rviz shows its
// statistics) on the one learning path (SessionLearner, record order) with
// the context the log itself gives (LogContext), so the table holds what
// `learn` makes of the file (up to rounding: `learn` merges per segment).
class LogRecorder : public StepRecorderInterface {
 public:
  // Throws std::runtime_error naming the path when the file exists, is not
  // empty and `overwrite` is false (hours of teaching must not vanish
  // because a launch was repeated), or cannot be written.
  LogRecorder(const std::string& path, bool overwrite,
              std::shared_ptr<const FeatureModelInterface> live_model = nullptr);

  // Records whose velocities are non-finite or beyond any robot (the limits
  // `learn` refuses, VelocityProblem) are not written (counted).
  void Record(const RecordedStep& step) override;

  int64_t records() const { return records_; }
  int64_t skipped_bad_velocity() const { return skipped_bad_velocity_; }
  // The live table; null without a live model.
  const CellTable* live_table() const { return learner_ ? &learner_->table() : nullptr; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::unique_ptr<ScanLogWriter> writer_;
  std::unique_ptr<SessionLearner> learner_;
  LogContext live_context_;
  std::optional<double> first_s_;
  int64_t records_ = 0;
  int64_t skipped_bad_velocity_ = 0;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_RUNTIME_LOG_RECORDER_H_
