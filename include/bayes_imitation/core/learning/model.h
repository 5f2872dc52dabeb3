#ifndef BAYES_IMITATION_CORE_LEARNING_MODEL_H_
#define BAYES_IMITATION_CORE_LEARNING_MODEL_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/learning/cell_table.h"

namespace bayes_imitation {

// A run of consecutive records of one teaching session (see
// learn_from_source.h for where a segment starts): one operator takeover in
// run mode, or the stretch between two pauses of a teaching drive.
struct ModelSegment {
  int id = 0;                   // 1, 2, ... within its session
  int64_t records = 0;          // good records in the segment
  int64_t skipped_no_cell = 0;  // of which had no cell
  int64_t skipped_not_localised = 0;  // of those, because the place was not known
  int64_t first_scan_id = 0;    // scanIId: of its first and last record
  int64_t last_scan_id = 0;
  double start_s = 0.0;         // time: of its first and last record, s
  double end_s = 0.0;
};

// Provenance of one input of a learned model. With provenance an input is
// one teaching session.
struct ModelInput {
  std::string path;             // as given to the learn tool
  uint64_t bytes = 0;           // file size
  int64_t records = 0;          // good records read
  int64_t skipped_no_cell = 0;  // records whose scan had no cell
  // Of those, the steps a localising model could not place yet
  // (FeatureLearnerInterface::PlaceUnknown); the rest had too few valid
  // readings. The file writes it only when it is not 0.
  int64_t skipped_not_localised = 0;
  int64_t skipped_bad = 0;      // malformed records skipped (--skip-bad-records)
  // Session id (1, 2, ...; unique in the model, never reused after an
  // unlearn). 0: learned before provenance; such inputs share one
  // contribution of segment 0 and have no segments.
  int session = 0;
  std::vector<ModelSegment> segments;  // in time order; empty without provenance
};

// When within its segment a contribution was taught: the first and last
// record of the segment that fell into the cell.
struct ContributionRange {
  double first_s = 0.0, last_s = 0.0;  // their time:, s since the start of the log
  int64_t first_scan_id = 0, last_scan_id = 0;  // their scanIId:
};

// What one segment of one session taught one cell: its own accumulators.
struct CellContribution {
  int cell = 0;
  int session = 0;  // ModelInput::session
  int segment = 0;  // ModelSegment::id; 0 for session 0
  CellStats stats;
  // Unknown for session 0 (learned before provenance).
  std::optional<ContributionRange> range;
};

// A learned model: its feature model (one shared, immutable instance, built
// once from a registered name or by LoadModel), its CPT and where it came
// from (the provenance). The model file (io/model_file.h) only serialises it.
class Model {
 public:
  // An empty model of `features`; throws std::invalid_argument when null.
  explicit Model(std::shared_ptr<const FeatureModelInterface> features);
  // An empty model of the registered feature model `name` (or an alias);
  // throws UnknownFeatureModelError listing the registered names.
  static Model Named(const std::string& name);

  const FeatureModelInterface& features() const { return *features_; }
  const std::shared_ptr<const FeatureModelInterface>& shared_features() const { return features_; }
  // Replaces the feature model by the same model with more learned beside
  // the CPT (FeatureLearnerInterface::Learned, a model file's learned
  // section). Throws std::invalid_argument when `features` is null or not
  // SameFeatureModel as the current one.
  void SetLearnedFeatures(std::shared_ptr<const FeatureModelInterface> features);
  // The registered name of its feature model, as model files store it.
  std::string feature_model_name() const { return features_->Name(); }

  // The CPT: CellCount() of the feature model cells.
  CellTable table;
  std::vector<ModelInput> inputs;
  // With provenance, every sample of `table` is in exactly one contribution
  // and each cell's total equals the merge of its contributions up to
  // rounding (CheckProvenance): bit for bit in the order below after learn,
  // unlearn and merge (provenance.h keeps it so), in record order in a model
  // `teach` wrote (SessionTotals). Without (version 1 files, models built by
  // hand) `contributions` is empty and unused.
  bool has_provenance = false;
  std::vector<CellContribution> contributions;  // sorted by cell, session, segment
  // With provenance: the id the next session gets. Ids are never reused, so
  // after an unlearn "session 3" still means the removed one in notes and
  // screenshots. 0: not recorded, derived from the sessions (NextSessionId).
  int next_session_id = 0;

 private:
  std::shared_ptr<const FeatureModelInterface> features_;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_LEARNING_MODEL_H_
