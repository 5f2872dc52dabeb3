// The defaults of FeatureModelInterface: a stateless tracker, the nearest
// cells by index.
#include "bayes_imitation/core/features/feature_model.h"

#include <cstdlib>
#include <stdexcept>
#include <utility>

#include "bayes_imitation/core/learning/cell_table.h"

namespace bayes_imitation {
namespace {

// The tracker of a model without hidden state: each step's cell is
// Cell(scan, context).
class StatelessTracker : public CellTrackerInterface {
 public:
  explicit StatelessTracker(const FeatureModelInterface& model) : model_(model) {}

  std::optional<int> Update(const Scan& scan, const StepContext& context) override {
    return model_.Cell(scan, context);
  }

 private:
  const FeatureModelInterface& model_;
};

}  // namespace

std::unique_ptr<CellTrackerInterface> FeatureModelInterface::NewTracker(const CellTable& table) const {
  (void)table;
  return std::make_unique<StatelessTracker>(*this);
}

std::shared_ptr<const FeatureModelInterface> FeatureModelInterface::WithLearnedText(const std::string& text) const {
  (void)text;
  throw std::invalid_argument("feature model '" + Name() + "' learns nothing beside its cells");
}

bool FeatureModelInterface::NearerCell(int cell, int x, int y) const {
  return std::make_pair(std::abs(x - cell), x) < std::make_pair(std::abs(y - cell), y);
}

bool SameFeatureModel(const FeatureModelInterface& a, const FeatureModelInterface& b) {
  if (a.Name() != b.Name() || a.CellCount() != b.CellCount()) return false;
  const std::vector<FeatureModelParameter> pa = a.Parameters(), pb = b.Parameters();
  if (pa.size() != pb.size()) return false;
  for (size_t i = 0; i < pa.size(); ++i) {
    if (pa[i].name != pb[i].name || pa[i].value != pb[i].value) return false;
  }
  return true;
}

bool SameLearnedState(const FeatureModelInterface& a, const FeatureModelInterface& b) {
  return a.LearnedText() == b.LearnedText();
}

}  // namespace bayes_imitation
