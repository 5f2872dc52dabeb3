#ifndef BAYES_IMITATION_CORE_FEATURES_FEATURE_MODEL_REGISTRY_H_
#define BAYES_IMITATION_CORE_FEATURES_FEATURE_MODEL_REGISTRY_H_

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "bayes_imitation/core/features/feature_model.h"

namespace bayes_imitation {

// What a feature model tells the registry about itself, in its own file.
struct FeatureModelRegistration {
  std::string name;                  // stored in model files, e.g. "paper"
  std::vector<std::string> aliases;  // also accepted on command lines, e.g. "side"
  std::string help;                  // one line for --list-models and --help texts
  // Where the model stands in lists: the order in which the models joined the
  // project (the paper's first), so every list reads the same.
  int list_position = 0;
  std::function<std::shared_ptr<const FeatureModelInterface>()> create;
};

// A name no registered model has or aliases; what() lists the known names.
class UnknownFeatureModelError : public std::invalid_argument {
 public:
  explicit UnknownFeatureModelError(const std::string& name);
  const std::string& name() const { return name_; }

 private:
  std::string name_;
};

// The feature models this build knows. Each model adds itself at start-up
// (BAYES_IMITATION_REGISTER_FEATURE_MODEL in its .cc file), so adding a model
// touches no list elsewhere: tools, nodes, error messages and
// scripts/compare_models (through `learn --list-models`) read it from here.
class FeatureModelRegistry {
 public:
  static FeatureModelRegistry& Instance();

  // Adds a model; throws std::logic_error when its name or an alias is taken.
  // Returns true (for the registration macro's static initialiser).
  bool Add(FeatureModelRegistration registration);

  // The registration of a name or alias, nullptr when unknown.
  const FeatureModelRegistration* Find(const std::string& name_or_alias) const;
  // A new instance of the model; throws UnknownFeatureModelError.
  std::shared_ptr<const FeatureModelInterface> Create(const std::string& name_or_alias) const;
  // All registrations in list order.
  std::vector<const FeatureModelRegistration*> All() const;
  // "paper, side_weighted (alias side), ..." for messages and --help texts.
  std::string NamesText() const;

 private:
  FeatureModelRegistry() = default;
  std::vector<FeatureModelRegistration> registrations_;
};

// The registered feature model `name_or_alias`; throws UnknownFeatureModelError.
std::shared_ptr<const FeatureModelInterface> CreateFeatureModel(const std::string& name_or_alias);

}  // namespace bayes_imitation

// Registers a model at start-up, in the model's own .cc file (inside
// namespace bayes_imitation), with its list position, help line and aliases:
//   BAYES_IMITATION_REGISTER_FEATURE_MODEL(SideWeightedFeatureModel, "side_weighted", 1,
//                                          "wall following (paper, Section 3.3)", "side")
#define BAYES_IMITATION_REGISTER_FEATURE_MODEL(Class, name, position, help, ...)                 \
  namespace {                                                                                     \
  [[maybe_unused]] const bool registered_##Class = FeatureModelRegistry::Instance().Add(           \
      {name, {__VA_ARGS__}, help, position, [] { return std::make_shared<const Class>(); }});     \
  }

#endif  // BAYES_IMITATION_CORE_FEATURES_FEATURE_MODEL_REGISTRY_H_
