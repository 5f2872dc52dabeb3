#ifndef BAYES_IMITATION_CORE_LEARN_FROM_SOURCE_H_
#define BAYES_IMITATION_CORE_LEARN_FROM_SOURCE_H_

#include <cstdint>
#include <functional>

#include "bayes_imitation/core/feature_model.h"
#include "bayes_imitation/core/learner.h"
#include "bayes_imitation/core/model_file.h"
#include "bayes_imitation/core/record_source.h"

namespace bayes_imitation {

// Called every kLearnProgressEvery records with the source being read.
using LearnProgress = std::function<void(const RecordSourceInterface& source)>;
constexpr int64_t kLearnProgressEvery = 1024;

// Feeds every record of `source` to `learner` and returns the input's
// provenance for the model file (path, bytes, records, skipped counts).
// Exceptions of the source (bad records when not skipping) propagate.
ModelInput LearnFromSource(RecordSourceInterface* source, Learner* learner,
                           const LearnProgress& progress = {});

// Where the segments of a session start.
struct SegmentOptions {
  // A record more than gap_s after the one before it starts a new segment:
  // in run mode the node records only while the operator drives, so each
  // takeover is a segment; in learn mode a pause of the drive is one. A
  // record whose time goes backwards (logs concatenated) starts one too.
  double gap_s = 1.0;
};

// Learns every record of `source` as a new teaching session of `model`:
// gives it the next session id (NextSessionId), splits it into segments,
// keeps each segment's samples per cell as its own contribution, and sets
// each touched cell's total to the merge of its contributions, so removing
// the session later gives back exactly the model without it. A model without
// provenance gets it first (EnsureProvenance: its samples become session 0).
// Non-finite velocities throw std::invalid_argument naming the source and
// scan id; exceptions of the source propagate; either way `model` is
// unchanged. Returns the new input (the last of model->inputs).
const ModelInput& LearnSession(RecordSourceInterface* source,
                               const FeatureModelInterface& feature_model, Model* model,
                               const SegmentOptions& options = {},
                               const LearnProgress& progress = {});

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_LEARN_FROM_SOURCE_H_
