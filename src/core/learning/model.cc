#include "bayes_imitation/core/learning/model.h"

#include <stdexcept>
#include <utility>

#include "bayes_imitation/core/features/feature_model_registry.h"

namespace bayes_imitation {
namespace {

const std::shared_ptr<const FeatureModelInterface>& Checked(const std::shared_ptr<const FeatureModelInterface>& f) {
  if (!f) throw std::invalid_argument("a model needs a feature model");
  return f;
}

}  // namespace

Model::Model(std::shared_ptr<const FeatureModelInterface> features)
    : table(Checked(features)->CellCount()), features_(std::move(features)) {}

void Model::SetLearnedFeatures(std::shared_ptr<const FeatureModelInterface> features) {
  if (!features || !SameFeatureModel(*features, *features_)) {
    throw std::invalid_argument("the learned feature model is not the model's own '" + features_->Name() + "'");
  }
  features_ = std::move(features);
}

Model Model::Named(const std::string& name) { return Model(CreateFeatureModel(name)); }

}  // namespace bayes_imitation
