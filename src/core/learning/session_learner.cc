#include "bayes_imitation/core/learning/session_learner.h"

#include <algorithm>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "bayes_imitation/core/learning/learner.h"
#include "bayes_imitation/core/learning/provenance.h"

namespace bayes_imitation {
namespace {

const Model& Checked(const Model& model) {
  const FeatureModelInterface& features = model.features();
  if (features.CellCount() != model.table.CellCount()) {
    throw std::invalid_argument("feature model '" + features.Name() + "' has " +
                                std::to_string(features.CellCount()) + " cells, the model's table " +
                                std::to_string(model.table.CellCount()));
  }
  return model;
}

}  // namespace

SessionLearner::SessionLearner(const Model& model, std::string path, SessionTotals totals,
                               const SegmentOptions& options)
    : model_(Checked(model)),
      path_(std::move(path)),
      totals_(totals),
      segments_(options.gap_s),
      live_(model.table),
      segment_cells_(static_cast<size_t>(model.table.CellCount())),
      segment_ranges_(segment_cells_.size()),
      // Models that learn beside the CPT (place: a map) go on from what the
      // model learned so far.
      feature_learner_(model.features().NewFeatureLearner()) {
  EnsureProvenance(&model_);
  input_.session = NextSessionId(model_);
  if (input_.session >= kMaxSessionId) {  // the file's next_session would be too large
    throw std::invalid_argument("the model already has session " + std::to_string(input_.session - 1) +
                                ": session ids end at " + std::to_string(kMaxSessionId - 1));
  }
}

bool SessionLearner::Add(const ScanLogRecord& record, const StepContext& context) {
  // Sources other than the log reader (a rosbag, a node) may pass anything.
  const std::string problem = VelocityProblem(record.trans_mm_s, record.rot_deg_s);
  if (!problem.empty()) {
    throw std::invalid_argument(path_ + ": scan " + std::to_string(record.scan_id) +
                                ": velocities: " + problem);
  }
  segments_.Next(record.time_s);
  if (segments_.new_run()) {  // a segment is a run
    const int next_id = segment_.id + 1;
    CloseSegment();
    segment_ = ModelSegment();
    segment_.id = next_id;
    segment_.first_scan_id = record.scan_id;
    segment_.start_s = record.time_s;
  }
  segment_.last_scan_id = record.scan_id;
  segment_.end_s = record.time_s;
  ++segment_.records;
  ++records_;
  const std::optional<int> cell =
      LearningCell(model_.features(), feature_learner_.get(), record.scan, context,
                   {record.trans_mm_s, record.rot_deg_s});
  const Sample sample{record.scan_id, record.time_s, record.trans_mm_s, record.rot_deg_s};
  const int64_t call = feature_learner_ ? learner_calls_++ : -1;
  if (!cell) {
    ++segment_.skipped_no_cell;
    ++input_.skipped_no_cell;
    if (feature_learner_ && feature_learner_->PlaceUnknown()) {
      ++segment_.skipped_not_localised;
      ++input_.skipped_not_localised;
      waiting_.push_back({call, sample});
    }
  } else {
    AddSample(*cell, sample);
  }
  if (feature_learner_) AddLateCells(call);
  return cell.has_value();
}

void SessionLearner::AddLateCells(int64_t call) {
  // Steps of the open segment that waited for their place and got it now.
  for (const FeatureLearnerInterface::LateCell& late : feature_learner_->TakeLateCells()) {
    const int64_t wanted = call - late.steps_back;
    const auto it = std::find_if(waiting_.begin(), waiting_.end(),
                                 [wanted](const WaitingSample& w) { return w.call == wanted; });
    if (it == waiting_.end()) continue;  // of a closed segment, or no sample
    AddSample(late.cell, it->sample);
    --segment_.skipped_no_cell;
    --input_.skipped_no_cell;
    --segment_.skipped_not_localised;
    --input_.skipped_not_localised;
    waiting_.erase(it);
  }
}

void SessionLearner::AddSample(int cell, const Sample& sample) {
  CellStats& stats = segment_cells_[static_cast<size_t>(cell)];
  ContributionRange& range = segment_ranges_[static_cast<size_t>(cell)];
  if (stats.translation_mm_s.n() == 0) {
    segment_touched_.push_back(cell);
    range.first_s = range.last_s = sample.time_s;
    range.first_scan_id = range.last_scan_id = sample.scan_id;
  }
  // A late sample may come before the cell's others.
  if (sample.time_s < range.first_s) range.first_s = sample.time_s, range.first_scan_id = sample.scan_id;
  if (sample.time_s >= range.last_s) range.last_s = sample.time_s, range.last_scan_id = sample.scan_id;
  stats.translation_mm_s.Add(sample.trans_mm_s);
  stats.rotation_deg_s.Add(sample.rot_deg_s);
  if (totals_ == SessionTotals::kRecordOrder) live_.Add(cell, sample.trans_mm_s, sample.rot_deg_s);
}

void SessionLearner::CloseSegment() {
  waiting_.clear();
  if (segment_.id == 0) return;
  for (int cell : segment_touched_) {
    CellContribution c;
    c.cell = cell;
    c.session = input_.session;
    c.segment = segment_.id;
    // Kept as the file keeps it: the in-memory model equals its reload.
    CellStats& stats = segment_cells_[static_cast<size_t>(cell)];
    c.stats.translation_mm_s = Normalized(stats.translation_mm_s);
    c.stats.rotation_deg_s = Normalized(stats.rotation_deg_s);
    stats = CellStats();
    c.range = segment_ranges_[static_cast<size_t>(cell)];
    added_.push_back(std::move(c));
  }
  segment_touched_.clear();
  input_.segments.push_back(segment_);
  segment_ = ModelSegment();
}

void SessionLearner::ObserveTruth(const Pose2D& world_pose) {
  if (feature_learner_) feature_learner_->ObserveTruth(world_pose);
}

std::shared_ptr<const FeatureModelInterface> SessionLearner::features() const {
  return feature_learner_ ? feature_learner_->Learned() : model_.shared_features();
}

Model SessionLearner::Snapshot(uint64_t bytes, int64_t skipped_bad) const {
  SessionLearner copy = *this;
  return std::move(copy).Finish(bytes, skipped_bad);
}

Model SessionLearner::Finish(uint64_t bytes, int64_t skipped_bad) && {
  CloseSegment();
  input_.path = path_;
  input_.bytes = bytes;
  input_.records = records_;  // = the sum over its segments
  input_.skipped_bad = skipped_bad;

  std::vector<int> touched;
  for (const CellContribution& c : added_) touched.push_back(c.cell);
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  model_.contributions.insert(model_.contributions.end(), added_.begin(), added_.end());
  std::sort(model_.contributions.begin(), model_.contributions.end(),
            [](const CellContribution& a, const CellContribution& b) {
              return std::tie(a.cell, a.session, a.segment) < std::tie(b.cell, b.session, b.segment);
            });
  if (totals_ == SessionTotals::kRecordOrder) {
    model_.table = std::move(live_);
  } else {
    RecomputeTotals(&model_, touched);
  }
  if (feature_learner_) model_.SetLearnedFeatures(feature_learner_->Learned());
  model_.next_session_id = input_.session + 1;
  model_.inputs.push_back(std::move(input_));
  return std::move(model_);
}

}  // namespace bayes_imitation
