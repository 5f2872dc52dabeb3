#include "bayes_imitation/core/learning/learn_from_source.h"

#include <utility>

#include "bayes_imitation/core/io/scan_log.h"

namespace bayes_imitation {

StepContext LogContext::Next(const ScanLogRecord& record) {
  StepContext context = clock_.Next(record.time_s, record.robot_global);
  // The recorder's own run clock, where the log has it: a takeover (a gap
  // in the log, not in the run) goes on counting, as in teach in process.
  if (record.run_time_s) context.run_time_s = *record.run_time_s;
  clock_.Act(Velocities{record.trans_mm_s, record.rot_deg_s});
  return context;
}

const ModelInput& LearnSession(RecordSourceInterface* source, Model* model,
                               const SegmentOptions& options, const LearnProgress& progress) {
  // The learner works on a copy, so an error leaves the model as it was.
  SessionLearner learner(*model, source->Description(), SessionTotals::kMergedContributions, options);
  ScanLogRecord record;
  LogContext context(options.gap_s);
  while (source->Next(&record)) {
    learner.Add(record, context.Next(record));
    if (progress && learner.records() % kLearnProgressEvery == 0) progress(*source);
  }
  *model = std::move(learner).Finish(source->Bytes(), source->bad_records_skipped());
  return model->inputs.back();
}

}  // namespace bayes_imitation
