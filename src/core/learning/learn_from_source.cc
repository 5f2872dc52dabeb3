#include "bayes_imitation/core/learning/learn_from_source.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "bayes_imitation/core/learning/provenance.h"
#include "bayes_imitation/core/io/scan_log.h"

namespace bayes_imitation {

StepContext LogContext::Next(const ScanLogRecord& record) {
  const StepContext context = clock_.Next(record.time_s, record.robot_global);
  clock_.Act(Velocities{record.trans_mm_s, record.rot_deg_s});
  return context;
}

ModelInput LearnFromSource(RecordSourceInterface* source, Learner* learner,
                           const LearnProgress& progress) {
  const int64_t skipped_before = learner->skipped_no_cell();
  ScanLogRecord record;
  int64_t count = 0;
  LogContext context;
  while (source->Next(&record)) {
    const std::string problem = VelocityProblem(record.trans_mm_s, record.rot_deg_s);
    if (!problem.empty()) {
      throw std::invalid_argument(source->Description() + ": scan " + std::to_string(record.scan_id) +
                                  ": velocities: " + problem);
    }
    learner->Add(record.scan, context.Next(record), record.trans_mm_s, record.rot_deg_s);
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

const ModelInput& LearnSession(RecordSourceInterface* source, Model* model,
                               const SegmentOptions& options, const LearnProgress& progress) {
  const FeatureModelInterface& feature_model = model->features();
  if (feature_model.CellCount() != model->table.CellCount()) {
    throw std::invalid_argument("feature model '" + feature_model.Name() + "' has " +
                                std::to_string(feature_model.CellCount()) +
                                " cells, the model's table " +
                                std::to_string(model->table.CellCount()));
  }
  // Work on a copy so an error leaves the model as it was.
  Model updated = *model;
  EnsureProvenance(&updated);
  ModelInput input;
  input.session = NextSessionId(updated);
  if (input.session >= kMaxSessionId) {  // the file's next_session would be too large
    throw std::invalid_argument("the model already has session " + std::to_string(input.session - 1) +
                                ": session ids end at " + std::to_string(kMaxSessionId - 1));
  }

  // The current segment's samples per cell, flushed into contributions when
  // the next segment starts.
  std::vector<CellStats> segment_cells(static_cast<size_t>(feature_model.CellCount()));
  std::vector<ContributionRange> segment_ranges(segment_cells.size());
  std::vector<int> segment_touched;
  std::vector<CellContribution> added;
  ModelSegment segment;
  const auto flush = [&]() {
    if (segment.id == 0) return;
    for (int cell : segment_touched) {
      CellContribution c;
      c.cell = cell;
      c.session = input.session;
      c.segment = segment.id;
      // Kept as the file keeps it: the in-memory model equals its reload.
      CellStats& stats = segment_cells[static_cast<size_t>(cell)];
      c.stats.translation_mm_s = Normalized(stats.translation_mm_s);
      c.stats.rotation_deg_s = Normalized(stats.rotation_deg_s);
      stats = CellStats();
      c.range = segment_ranges[static_cast<size_t>(cell)];
      added.push_back(std::move(c));
    }
    segment_touched.clear();
    input.segments.push_back(segment);
  };

  ScanLogRecord record;
  int64_t records = 0;
  LogContext context(options.gap_s);
  // Models that learn beside the CPT (place: a map) go on from what the
  // model learned so far.
  const std::unique_ptr<FeatureLearnerInterface> feature_learner = feature_model.NewFeatureLearner();
  while (source->Next(&record)) {
    // Sources other than the log reader (a rosbag, a node) may pass anything.
    const std::string problem = VelocityProblem(record.trans_mm_s, record.rot_deg_s);
    if (!problem.empty()) {
      throw std::invalid_argument(source->Description() + ": scan " + std::to_string(record.scan_id) +
                                  ": velocities: " + problem);
    }
    const StepContext step_context = context.Next(record);
    if (context.new_run()) {  // a segment is a run
      const int next_id = segment.id + 1;
      flush();
      segment = ModelSegment();
      segment.id = next_id;
      segment.first_scan_id = record.scan_id;
      segment.start_s = record.time_s;
    }
    segment.last_scan_id = record.scan_id;
    segment.end_s = record.time_s;
    ++segment.records;
    const std::optional<int> cell =
        LearningCell(feature_model, feature_learner.get(), record.scan, step_context,
                     {record.trans_mm_s, record.rot_deg_s});
    if (cell) {
      CellStats& stats = segment_cells[static_cast<size_t>(*cell)];
      ContributionRange& range = segment_ranges[static_cast<size_t>(*cell)];
      if (stats.translation_mm_s.n() == 0) {
        segment_touched.push_back(*cell);
        range.first_s = record.time_s;
        range.first_scan_id = record.scan_id;
      }
      range.last_s = record.time_s;
      range.last_scan_id = record.scan_id;
      stats.translation_mm_s.Add(record.trans_mm_s);
      stats.rotation_deg_s.Add(record.rot_deg_s);
    } else {
      ++segment.skipped_no_cell;
      ++input.skipped_no_cell;
    }
    ++records;
    if (progress && records % kLearnProgressEvery == 0) progress(*source);
  }
  flush();
  input.path = source->Description();
  input.bytes = source->Bytes();
  input.records = records;  // = the sum over its segments
  input.skipped_bad = source->bad_records_skipped();

  std::vector<int> touched;
  for (const CellContribution& c : added) touched.push_back(c.cell);
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  updated.contributions.insert(updated.contributions.end(), added.begin(), added.end());
  std::sort(updated.contributions.begin(), updated.contributions.end(),
            [](const CellContribution& a, const CellContribution& b) {
              return std::tie(a.cell, a.session, a.segment) <
                     std::tie(b.cell, b.session, b.segment);
            });
  RecomputeTotals(&updated, touched);
  if (feature_learner) updated.SetLearnedFeatures(feature_learner->Learned());
  updated.next_session_id = input.session + 1;
  updated.inputs.push_back(std::move(input));
  *model = std::move(updated);
  return model->inputs.back();
}

}  // namespace bayes_imitation
