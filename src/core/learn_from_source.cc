#include "bayes_imitation/core/learn_from_source.h"

#include "bayes_imitation/core/scan_log.h"

namespace bayes_imitation {

ModelInput LearnFromSource(RecordSourceInterface* source, Learner* learner,
                           const LearnProgress& progress) {
  const int64_t skipped_before = learner->skipped_no_cell();
  ScanLogRecord record;
  int64_t count = 0;
  while (source->Next(&record)) {
    learner->Add(record.scan, record.trans_mm_s, record.rot_deg_s);
    if (progress && ++count % kLearnProgressEvery == 0) progress(*source);
  }
  ModelInput input;
  input.path = source->Description();
  input.bytes = source->Bytes();
  input.records = source->records_read();
  input.skipped_no_cell = learner->skipped_no_cell() - skipped_before;
  input.skipped_bad = source->bad_records_skipped();
  return input;
}

}  // namespace bayes_imitation
