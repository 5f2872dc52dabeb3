#ifndef BAYES_IMITATION_CORE_EXPLAIN_CONFLICT_H_
#define BAYES_IMITATION_CORE_EXPLAIN_CONFLICT_H_

#include <cstddef>
#include <vector>

#include "bayes_imitation/core/io/model_file.h"

namespace bayes_imitation {

// From this score on a cell is flagged: its teachers disagree.
constexpr double kConflictThreshold = 0.5;

// Noise floors of the conflict score: differences between the segments'
// means well below these are driving noise, not disagreement.
struct ConflictOptions {
  double translation_floor_mm_s = 50.0;
  double rotation_floor_deg_s = 5.0;
};

// How much the session segments that taught a cell disagree. For each
// velocity, with the segments' counts n_i, means m_i and M2_i, the cell's
// n and mean m:
//   between = sum n_i (m_i - m)^2 / n     (spread of the segments' means)
//   within  = sum M2_i / n                (spread inside the segments)
//   score   = between / (between + within + floor^2)
// 0 when all segments agree (or one taught the cell alone), towards 1 when
// each segment is consistent but they command different things (one turns
// left where another turns right: the Gaussian's mean is then a command none
// of them gave). The cell's score is the larger of the two velocities'.
//
// The odd one out is the teacher whose mean, in the velocity with the higher
// score, lies furthest from the mean of all the other teachers' samples
// (ties: fewer samples, then session and segment order). It is only named
// with three or more teachers: of two that disagree, neither is a minority.
struct CellConflict {
  int cell = 0;
  int teachers = 0;  // contributions (session segments) of the cell
  double translation_score = 0.0;
  double rotation_score = 0.0;
  double score = 0.0;  // max of the two
  bool has_odd_one_out = false;
  int odd_session = 0, odd_segment = 0;  // CellContribution::session / segment
};

// How often a teacher is the odd one out of the flagged cells.
struct OddTeacher {
  int session = 0, segment = 0;
  int cells = 0;  // flagged cells where it is the odd one out
};

// The conflict of one cell; all zeros without provenance.
CellConflict ConflictOf(const Model& model, int cell, const ConflictOptions& options = {});

// Cells with score >= min_score, worst first (ties: lower cell), at most
// max_cells of them.
std::vector<CellConflict> WorstConflicts(const Model& model, double min_score, size_t max_cells,
                                         const ConflictOptions& options = {});

// Over `conflicts` (e.g. all of WorstConflicts): the teachers that are the
// odd one out, most cells first (ties: session, segment order). The first is
// the demonstration to look at first.
std::vector<OddTeacher> OddTeachers(const std::vector<CellConflict>& conflicts);

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_EXPLAIN_CONFLICT_H_
