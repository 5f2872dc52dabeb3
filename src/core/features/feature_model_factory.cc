#include "bayes_imitation/core/features/feature_model.h"

#include "bayes_imitation/core/features/config_feature_model.h"
#include "bayes_imitation/core/features/cones_feature_model.h"
#include "bayes_imitation/core/features/memory_feature_model.h"
#include "bayes_imitation/core/features/mixture_feature_model.h"
#include "bayes_imitation/core/features/paper_feature_model.h"
#include "bayes_imitation/core/features/phase_feature_model.h"
#include "bayes_imitation/core/features/side_weighted_feature_model.h"

namespace bayes_imitation {

std::unique_ptr<FeatureModelInterface> CreateFeatureModel(const std::string& name) {
  if (name == "paper") return std::make_unique<PaperFeatureModel>();
  if (name == "side_weighted" || name == "side") return std::make_unique<SideWeightedFeatureModel>();
  if (name == "cones") return std::make_unique<ConesFeatureModel>();
  if (name == "memory") return std::make_unique<MemoryFeatureModel>();
  if (name == "config") return std::make_unique<ConfigFeatureModel>();
  if (name == "mixture") return std::make_unique<MixtureFeatureModel>();
  if (name == "phase") return std::make_unique<PhaseFeatureModel>();
  return nullptr;
}

std::string KnownFeatureModelNames() { return "paper, side_weighted, cones, memory, config, mixture, phase"; }

}  // namespace bayes_imitation
