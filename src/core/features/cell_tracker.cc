#include "bayes_imitation/core/learning/cell_table.h"
#include "bayes_imitation/core/features/feature_model.h"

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

}  // namespace bayes_imitation
