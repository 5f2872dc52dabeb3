#ifndef BAYES_IMITATION_CORE_LEARNING_LEARN_FROM_SOURCE_H_
#define BAYES_IMITATION_CORE_LEARNING_LEARN_FROM_SOURCE_H_

#include <cstdint>
#include <functional>

#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/core/learning/record_source.h"
#include "bayes_imitation/core/learning/session_learner.h"
#include "bayes_imitation/core/runtime/run_clock.h"

namespace bayes_imitation {

// Called every kLearnProgressEvery records with the source being read.
using LearnProgress = std::function<void(const RecordSourceInterface& source)>;
constexpr int64_t kLearnProgressEvery = 1024;

// Rebuilds the StepContext of each record of a log, in order
// (docs/models.md, "Context from a log"), by the runtime's one rule
// (RunClock): a record starts a new run when it is the first, its time goes
// backwards or it comes more than gap_s after the one before; run_time_s
// counts from the run's first record; the action in force is each record's
// velocities, so previous is the record before's within the run; odometry
// is robotGlobal.
class LogContext {
 public:
  explicit LogContext(double gap_s = kRunGapS) : clock_(gap_s) {}
  StepContext Next(const ScanLogRecord& record);
  // Whether the last record started a run (a segment of learning).
  bool new_run() const { return clock_.new_run(); }

 private:
  RunClock clock_;
};

// Learns every record of `source` as a new teaching session of `model`
// (SessionLearner with merged totals), each with the step context LogContext
// rebuilds: the new input gets the next session id and its segments; each
// segment's samples per cell are kept as a contribution, and each touched
// cell's total is the merge of its contributions, so removing the session
// later gives back exactly the model without it. A model without provenance
// gets it first (EnsureProvenance: its samples become session 0).
// Non-finite velocities throw std::invalid_argument naming the source and
// scan id; exceptions of the source propagate; either way `model` is
// unchanged. Returns the new input (the last of model->inputs).
// The cells are those of the model's own feature model.
const ModelInput& LearnSession(RecordSourceInterface* source, Model* model,
                               const SegmentOptions& options = {},
                               const LearnProgress& progress = {});

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_LEARNING_LEARN_FROM_SOURCE_H_
