#include "bayes_imitation/core/feature_model.h"
#include "bayes_imitation/core/paper_feature_model.h"

namespace bayes_imitation {

std::unique_ptr<FeatureModelInterface> CreateFeatureModel(const std::string& name) {
  if (name == "paper") return std::make_unique<PaperFeatureModel>();
  return nullptr;
}

}  // namespace bayes_imitation
