#ifndef BAYES_IMITATION_CORE_CONFLICT_H_
#define BAYES_IMITATION_CORE_CONFLICT_H_

#include <cstddef>
#include <vector>

#include "bayes_imitation/core/model_file.h"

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
struct CellConflict {
  int cell = 0;
  int teachers = 0;  // contributions (session segments) of the cell
  double translation_score = 0.0;
  double rotation_score = 0.0;
  double score = 0.0;  // max of the two
};

// The conflict of one cell; all zeros without provenance.
CellConflict ConflictOf(const Model& model, int cell, const ConflictOptions& options = {});

// Cells with score >= min_score, worst first (ties: lower cell), at most
// max_cells of them.
std::vector<CellConflict> WorstConflicts(const Model& model, double min_score, size_t max_cells,
                                         const ConflictOptions& options = {});

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_CONFLICT_H_
