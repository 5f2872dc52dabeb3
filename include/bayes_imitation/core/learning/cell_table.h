#ifndef BAYES_IMITATION_CORE_LEARNING_CELL_TABLE_H_
#define BAYES_IMITATION_CORE_LEARNING_CELL_TABLE_H_

#include <vector>

#include "bayes_imitation/core/learning/welford.h"

namespace bayes_imitation {

// The two Gaussians of one cell of the CPT, in ARIA units.
struct CellStats {
  Welford translation_mm_s;  // translation velocity, mm/s
  Welford rotation_deg_s;    // rotation velocity, deg/s, counter-clockwise positive
};

// The learned CPT: one CellStats per cell of a feature model. The table knows
// only the cell count, so any feature model fits.
class CellTable {
 public:
  // Throws std::invalid_argument when cell_count < 0.
  explicit CellTable(int cell_count);

  int CellCount() const { return static_cast<int>(cells_.size()); }

  // Adds one sample to `cell`. Throws std::out_of_range for a cell outside
  // 0 .. CellCount() - 1.
  void Add(int cell, double trans_mm_s, double rot_deg_s);
  // Throw std::out_of_range for a cell outside 0 .. CellCount() - 1.
  const CellStats& At(int cell) const;
  CellStats& Mutable(int cell);
  // Exact merge cell by cell. Throws std::invalid_argument when the cell
  // counts differ.
  void Merge(const CellTable& other);
  // Exact inverse of Merge cell by cell (Welford::Unmerge). Throws
  // std::invalid_argument when the cell counts differ or a cell of `part` has
  // more samples than this table's; then this table is unchanged.
  void Unmerge(const CellTable& part);
  // Number of cells with at least one sample (translation n > 0).
  int SeenCells() const;

 private:
  std::vector<CellStats> cells_;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_LEARNING_CELL_TABLE_H_
