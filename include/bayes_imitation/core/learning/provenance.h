#ifndef BAYES_IMITATION_CORE_LEARNING_PROVENANCE_H_
#define BAYES_IMITATION_CORE_LEARNING_PROVENANCE_H_

#include <optional>
#include <string>
#include <vector>

#include "bayes_imitation/core/io/model_file.h"

namespace bayes_imitation {

// Names a session ("3") or one segment of it ("3.2") of a model.
struct ContributionId {
  int session = 0;
  int segment = 0;  // 0: the whole session
};

// Parses "3" or "3.2". Throws std::invalid_argument naming the text.
ContributionId ParseContributionId(const std::string& text);
// "3" or "3.2".
std::string ToString(const ContributionId& id);

// The contributions of `cell`, in file order (session, segment); empty
// without provenance.
std::vector<const CellContribution*> ContributionsOf(const Model& model, int cell);

// The input of session `session`, nullptr if there is none.
const ModelInput* FindSession(const Model& model, int session);
// The segment `segment` of `input`, nullptr if there is none.
const ModelSegment* FindSegment(const ModelInput& input, int segment);

// The id the next session gets: the smallest above every id in the model and
// at least model.next_session_id (ids of removed sessions are not reused; 1
// for a new model).
int NextSessionId(const Model& model);

// Gives a model without provenance one: its whole table becomes the single
// contribution (per cell) of session 0, segment 0, and its inputs become
// session 0, so sessions learned later can still be told apart and removed.
// A model that already has provenance is unchanged.
void EnsureProvenance(Model* model);

// The accumulator of w's moments only (Welford::FromMoments), as a model
// file gives it back.
Welford Normalized(const Welford& w);

// Sets the total of each of `cells` to the merge of its contributions'
// moments in order (the empty accumulator when none is left), which depends
// only on what the model file holds. Other cells keep their bits.
void RecomputeTotals(Model* model, const std::vector<int>& cells);

// What RemoveContribution took out.
struct Removal {
  int64_t samples = 0;      // samples removed from the table
  int64_t records = 0;      // records of the removed session or segment
  std::vector<int> cells;   // cells that lost samples, ascending
  int cells_emptied = 0;    // of which have no sample left
};

// Un-teaches a session or a segment: drops its contributions, recomputes the
// touched cells from the remaining ones (so the result equals learning
// without it), and removes the session, or the segment and its records from
// its session (the session too when no segment is left). The removed
// session's id is not given to a later session (next_session_id). Throws
// std::invalid_argument when the model has no provenance or the id names
// nothing (the message lists the sessions there are).
Removal RemoveContribution(Model* model, const ContributionId& id);

// Adds `other` (same feature model and cell count) to `model`: with
// provenance on both, `other`'s sessions get new ids after `model`'s (session
// 0 stays 0 and is merged); if either has none, the result has none and the
// tables are merged as before. Returns the session id offset applied to
// `other` (0 when provenance was dropped). Throws std::invalid_argument when
// the feature models differ or learned different things beside the CPT
// (SameLearnedState: two place maps; `model` is then unchanged).
int MergeModelInto(Model* model, const Model& other);

// Empty when `model`'s provenance is consistent, else what is wrong: sessions
// unique, segments unique and adding up to their input's records,
// contributions sorted, naming existing sessions and segments, with n > 0 and
// equal translation and rotation counts, adding up to each cell's n, and
// their merged mean matching the cell's mean up to rounding.
std::string CheckProvenance(const Model& model);

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_LEARNING_PROVENANCE_H_
