#ifndef BAYES_IMITATION_CORE_EXPLAIN_EXPLAIN_H_
#define BAYES_IMITATION_CORE_EXPLAIN_EXPLAIN_H_

#include <cstdint>
#include <string>
#include <vector>

#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/core/inference/policy.h"

namespace bayes_imitation {

// One session segment that taught a cell, with its share of the cell.
struct CellTeacher {
  int session = 0;
  int segment = 0;               // 0: session 0 (learned before provenance)
  std::string path;              // the session's input ("" for session 0 without inputs)
  bool has_time = false;         // start_s / end_s are known (not session 0)
  // When in its log the segment taught the cell: its first and last record
  // in the cell (the whole segment for a contribution without a range).
  double start_s = 0.0, end_s = 0.0;
  int64_t first_scan_id = 0, last_scan_id = 0;  // and their scan ids
  CellStats stats;               // what it taught the cell
  double share = 0.0;            // its samples / the cell's samples, 0..1
};

// Who taught `cell`, largest share first (ties: session, segment order).
// Empty without provenance or when the cell is unseen.
std::vector<CellTeacher> TeachersOf(const Model& model, int cell);

// "3" for a session of one segment, "3.2" for segment 2 of a session of
// several: the id the unlearn tool takes.
std::string TeacherId(const Model& model, const CellTeacher& teacher);

// "mm:ss" ("h:mm:ss" from an hour on), seconds rounded down.
std::string FormatClock(double seconds);
// "mm:ss-mm:ss", or one "mm:ss" when both are the same second.
std::string FormatTimeRange(double start_s, double end_s);

// One line for the rviz text: "taught by session 3 at 02:15-02:40 (80%),
// session 1.2 at 00:10-00:12 (20%)", at most `max_teachers` named then
// "+N more"; "not taught (unseen cell)" or "taught by: unknown (model without
// provenance)" otherwise.
std::string TaughtBySummary(const Model& model, int cell, int max_teachers = 2);

// TaughtBySummary of every cell, for a node that looks it up per scan.
std::vector<std::string> TaughtBySummaries(const Model& model, int max_teachers = 2);

// The one-line explanation of each policy decision for a running robot (the
// imitation node publishes it): which cell the command came from and who
// taught that cell. The per-cell summaries are computed once from the model,
// so a decision costs a string concatenation.
class DecisionExplainer {
 public:
  explicit DecisionExplainer(const Model& model, int max_teachers = 2);

  // "cell 75: taught by session 3 at 02:15-02:40 (100%)"; for a fallback
  // "cell 76 unseen, using cell 75: taught by ..."; for a stop "cell 76
  // unseen: stop, nothing taught it" or "no cell (fewer than half the
  // readings valid): stop".
  std::string Explain(const PolicyDecision& decision) const;
  // TaughtBySummary of `cell`; "" outside the model.
  const std::string& TaughtBy(int cell) const;

 private:
  std::vector<std::string> summaries_;
};

// Several lines about `cell`: its description (Distance, Angle, ...), n,
// mean and standard deviation of both velocities, and a line per teacher
// with its id, path, time range, scan ids, n, share and means; says when the
// model has no provenance.
std::string ExplainCell(const Model& model, const FeatureModelInterface& feature_model, int cell);

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_EXPLAIN_EXPLAIN_H_
