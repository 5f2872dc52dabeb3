#include "bayes_imitation/core/inference/backoff_chain.h"

#include "bayes_imitation/core/inference/policy.h"

namespace bayes_imitation {

std::vector<BackOffLevel> BackOffChain(const std::shared_ptr<const FeatureModelInterface>& model,
                                       const CellTable& table) {
  std::vector<BackOffLevel> chain;
  const FeatureModelInterface* finer = model.get();
  const CellTable* finer_table = &table;
  for (std::shared_ptr<const FeatureModelInterface> level = model ? model->Coarse() : nullptr; level;
       level = level->Coarse()) {
    chain.push_back(BackOffLevel{level, CoarseTable(*finer, *finer_table)});
    finer = level.get();
    finer_table = &chain.back().table;
  }
  return chain;
}

BackOffStep ResolveBackOff(const FeatureModelInterface& model, const CellTable& table,
                           const std::vector<BackOffLevel>& chain, int cell, int min_samples,
                           std::vector<BackOffStep>* passed) {
  if (chain.empty() || table.At(cell).translation_mm_s.n() >= min_samples) return {0, cell};
  const FeatureModelInterface* finer = &model;
  int level_cell = cell;
  for (size_t k = 0; k < chain.size(); ++k) {
    level_cell = finer->CoarseCell(level_cell);
    finer = chain[k].model.get();
    const BackOffStep step{static_cast<int>(k) + 1, level_cell};
    if (k + 1 == chain.size() || chain[k].table.At(level_cell).translation_mm_s.n() >= min_samples) return step;
    if (passed) passed->push_back(step);
  }
  return {0, cell};  // not reached: the loop returns at the last level
}

int FirstTaughtNearCell(const CellTable& table, const std::vector<int>& near_cells, int min_samples) {
  for (int near : near_cells) {
    if (near >= 0 && near < table.CellCount() && table.At(near).translation_mm_s.n() >= min_samples) return near;
  }
  return -1;
}

}  // namespace bayes_imitation
