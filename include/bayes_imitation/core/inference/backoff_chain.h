#ifndef BAYES_IMITATION_CORE_INFERENCE_BACKOFF_CHAIN_H_
#define BAYES_IMITATION_CORE_INFERENCE_BACKOFF_CHAIN_H_

#include <memory>
#include <vector>

#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/learning/cell_table.h"

namespace bayes_imitation {

// One level of a model's back-off chain (docs/models.md, "Back-off"): the
// coarse model Coarse(), Coarse()->Coarse(), ... and its table, the exact
// merge of the finer level's (CoarseTable).
struct BackOffLevel {
  std::shared_ptr<const FeatureModelInterface> model;
  CellTable table{0};
};

// The whole chain of `model` with `table` merged level by level; empty for a
// model without a coarse model. Throws std::invalid_argument when the table
// does not fit the model.
std::vector<BackOffLevel> BackOffChain(const std::shared_ptr<const FeatureModelInterface>& model,
                                       const CellTable& table);

// Where a cell's draw comes from: `level` 0 is the fine cell itself, k the
// chain's k-th level; `cell` is that level's cell.
struct BackOffStep {
  int level = 0;
  int cell = 0;
};

// The walk of the back-off chain that the policy does and explain shows: the
// fine cell when it has at least `min_samples`, else the first level whose
// cell has that many, else the last level's cell (seen or not: the caller's
// fallback decides there). `passed`, when given, receives the thin levels
// walked past before that one (level >= 1). Without a chain: the fine cell.
BackOffStep ResolveBackOff(const FeatureModelInterface& model, const CellTable& table,
                           const std::vector<BackOffLevel>& chain, int cell, int min_samples,
                           std::vector<BackOffStep>* passed = nullptr);

// The near cell a thin cell draws from before its back-off (docs/models.md
// "Near cells"): the first of the tracker's `near_cells` (nearest first) in
// the table with at least `min_samples`; -1 when none is.
int FirstTaughtNearCell(const CellTable& table, const std::vector<int>& near_cells, int min_samples);

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_INFERENCE_BACKOFF_CHAIN_H_
