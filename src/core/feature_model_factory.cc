#include "bayes_imitation/core/feature_model.h"
#include "bayes_imitation/core/paper_feature_model.h"
#include "bayes_imitation/core/side_weighted_feature_model.h"

namespace bayes_imitation {

std::unique_ptr<FeatureModelInterface> CreateFeatureModel(const std::string& name) {
  if (name == "paper") return std::make_unique<PaperFeatureModel>();
  if (name == "side_weighted") return std::make_unique<SideWeightedFeatureModel>();
  return nullptr;
}

std::string KnownFeatureModelNames() { return "paper, side_weighted"; }

}  // namespace bayes_imitation
