#include "bayes_imitation/core/learning/cell_table.h"

#include <stdexcept>
#include <string>

namespace bayes_imitation {
namespace {

void CheckCell(int cell, int cell_count) {
  if (cell < 0 || cell >= cell_count) {
    throw std::out_of_range("cell " + std::to_string(cell) + " outside 0.." +
                            std::to_string(cell_count - 1));
  }
}

}  // namespace

CellTable::CellTable(int cell_count) {
  if (cell_count < 0) {
    throw std::invalid_argument("negative cell count " + std::to_string(cell_count));
  }
  cells_.resize(static_cast<size_t>(cell_count));
}

void CellTable::Add(int cell, double trans_mm_s, double rot_deg_s) {
  CellStats& stats = Mutable(cell);
  stats.translation_mm_s.Add(trans_mm_s);
  stats.rotation_deg_s.Add(rot_deg_s);
}

const CellStats& CellTable::At(int cell) const {
  CheckCell(cell, CellCount());
  return cells_[static_cast<size_t>(cell)];
}

CellStats& CellTable::Mutable(int cell) {
  CheckCell(cell, CellCount());
  return cells_[static_cast<size_t>(cell)];
}

void CellTable::Merge(const CellTable& other) {
  if (other.CellCount() != CellCount()) {
    throw std::invalid_argument("cannot merge a table of " + std::to_string(other.CellCount()) +
                                " cells into one of " + std::to_string(CellCount()));
  }
  for (size_t i = 0; i < cells_.size(); ++i) {
    cells_[i].translation_mm_s.Merge(other.cells_[i].translation_mm_s);
    cells_[i].rotation_deg_s.Merge(other.cells_[i].rotation_deg_s);
  }
}

void CellTable::Unmerge(const CellTable& part) {
  if (part.CellCount() != CellCount()) {
    throw std::invalid_argument("cannot remove a table of " + std::to_string(part.CellCount()) +
                                " cells from one of " + std::to_string(CellCount()));
  }
  // Check every cell first so a failure leaves the table as it was.
  for (size_t i = 0; i < cells_.size(); ++i) {
    if (part.cells_[i].translation_mm_s.n() > cells_[i].translation_mm_s.n() ||
        part.cells_[i].rotation_deg_s.n() > cells_[i].rotation_deg_s.n()) {
      throw std::invalid_argument("cell " + std::to_string(i) + ": cannot remove " +
                                  std::to_string(part.cells_[i].translation_mm_s.n()) +
                                  " samples, it has " +
                                  std::to_string(cells_[i].translation_mm_s.n()));
    }
  }
  for (size_t i = 0; i < cells_.size(); ++i) {
    cells_[i].translation_mm_s.Unmerge(part.cells_[i].translation_mm_s);
    cells_[i].rotation_deg_s.Unmerge(part.cells_[i].rotation_deg_s);
  }
}

int CellTable::SeenCells() const {
  int seen = 0;
  for (const CellStats& stats : cells_) {
    if (stats.translation_mm_s.n() > 0) ++seen;
  }
  return seen;
}

}  // namespace bayes_imitation
