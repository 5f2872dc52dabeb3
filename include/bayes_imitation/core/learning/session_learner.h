#ifndef BAYES_IMITATION_CORE_LEARNING_SESSION_LEARNER_H_
#define BAYES_IMITATION_CORE_LEARNING_SESSION_LEARNER_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/features/pose.h"
#include "bayes_imitation/core/features/step_context.h"
#include "bayes_imitation/core/io/scan_log.h"
#include "bayes_imitation/core/learning/model.h"
#include "bayes_imitation/core/runtime/run_clock.h"

namespace bayes_imitation {

// Where the segments of a session start (a segment is also a run for the
// step context: see LogContext).
struct SegmentOptions {
  // A segment is a run of RunClock: a record more than gap_s after the one
  // before it, or whose time goes backwards (logs concatenated), starts one.
  double gap_s = kRunGapS;
};

// How the cells' totals of a learned session are formed. Both agree up to
// rounding (CheckProvenance checks it); they differ in the last bits.
enum class SessionTotals {
  // Each touched cell's total is the merge of its contributions (in cell,
  // session, segment order), which depends only on what the model file
  // holds: unlearning the session later gives back the model without it bit
  // for bit. `learn`, `unlearn --log`, the node's learn-on-exit.
  kMergedContributions,
  // Each cell's total takes the samples one by one in record order: a live
  // table a policy can drive from while the session goes on (`teach`, whose
  // autonomous runs drive from it, and the recorder's live table).
  kRecordOrder,
};

// The one learning path: learns records, one at a time, as a new teaching
// session of a model. Gives the session the next session id, splits it into
// segments at RunClock's runs of the record times, keeps each segment's
// samples per cell as its own contribution (so `unlearn` can take the
// session or a segment out again) and forms the totals as `totals` says.
// LearnSession runs it over a record source; teach feeds it its operator's
// steps as the simulator makes them.
class SessionLearner {
 public:
  // Learns into a copy of `model` (given provenance first when it has none:
  // its samples become session 0). `path` names the input in the model file
  // and in errors. Throws std::invalid_argument when the model's table does
  // not fit its feature model or the session ids are used up.
  SessionLearner(const Model& model, std::string path,
                 SessionTotals totals = SessionTotals::kMergedContributions,
                 const SegmentOptions& options = {});

  // Learns one record, with the step context its cell is computed from (the
  // record's time starts segments). Returns false (and counts it) when the
  // scan has no cell. Throws std::invalid_argument naming the path and scan
  // id for non-finite or absurd velocities, learning nothing.
  bool Add(const ScanLogRecord& record, const StepContext& context);

  // The true world pose of the record just added (simulator teaching), for
  // models that record where their learned frame lies in the world.
  void ObserveTruth(const Pose2D& world_pose);
  // The feature model with what it learned beside the CPT so far (the place
  // model's map; the model's own for others): what a policy driving from
  // table() during the session needs.
  std::shared_ptr<const FeatureModelInterface> features() const;

  // kRecordOrder: the model's table with every sample so far added in record
  // order. kMergedContributions: the model's table before the session.
  const CellTable& table() const { return live_; }
  int64_t records() const { return records_; }
  int64_t skipped_no_cell() const { return input_.skipped_no_cell; }

  // The model with the session so far (its open segment closed), its input
  // (the last of inputs) with `bytes` and `skipped_bad` for the file.
  Model Snapshot(uint64_t bytes = 0, int64_t skipped_bad = 0) const;
  // The same, without the copy; the learner is spent afterwards.
  Model Finish(uint64_t bytes = 0, int64_t skipped_bad = 0) &&;

 private:
  struct Sample {
    int64_t scan_id;
    double time_s;
    double trans_mm_s, rot_deg_s;
  };
  void CloseSegment();
  void AddSample(int cell, const Sample& sample);
  // The feature learner's late cells after its call number `call`.
  void AddLateCells(int64_t call);

  Model model_;
  std::string path_;
  SessionTotals totals_;
  RunClock segments_;
  CellTable live_;
  ModelInput input_;
  ModelSegment segment_;  // the open one; id 0 before the first record
  // The open segment's samples and time range per cell, and the cells it
  // touched in order of their first sample.
  std::vector<CellStats> segment_cells_;
  std::vector<ContributionRange> segment_ranges_;
  std::vector<int> segment_touched_;
  std::vector<CellContribution> added_;  // of the closed segments
  int64_t records_ = 0;
  // The learning pass of a model that learns beside the CPT (null for the
  // others); shared by Snapshot's copies, which only read what it learned.
  std::shared_ptr<FeatureLearnerInterface> feature_learner_;
  // Records of the open segment the feature learner could not place yet
  // (FeatureLearnerInterface::TakeLateCells), by its call number.
  struct WaitingSample {
    int64_t call;
    Sample sample;
  };
  std::vector<WaitingSample> waiting_;
  int64_t learner_calls_ = 0;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_LEARNING_SESSION_LEARNER_H_
