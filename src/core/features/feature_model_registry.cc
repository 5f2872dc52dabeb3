#include "bayes_imitation/core/features/feature_model_registry.h"

#include <algorithm>
#include <utility>

namespace bayes_imitation {

UnknownFeatureModelError::UnknownFeatureModelError(const std::string& name)
    : std::invalid_argument("unknown feature model '" + name + "' (known: " +
                            FeatureModelRegistry::Instance().NamesText() + ")"),
      name_(name) {}

FeatureModelRegistry& FeatureModelRegistry::Instance() {
  // A function-local static: models register from other files' static
  // initialisers, whose order C++ leaves open.
  static FeatureModelRegistry registry;
  return registry;
}

bool FeatureModelRegistry::Add(FeatureModelRegistration registration) {
  std::vector<std::string> names = registration.aliases;
  names.push_back(registration.name);
  for (const std::string& name : names) {
    if (name.empty() || Find(name)) throw std::logic_error("feature model name '" + name + "' registered twice");
  }
  if (!registration.create) throw std::logic_error("feature model '" + registration.name + "' has no factory");
  registrations_.push_back(std::move(registration));
  return true;
}

const FeatureModelRegistration* FeatureModelRegistry::Find(const std::string& name_or_alias) const {
  for (const FeatureModelRegistration& r : registrations_) {
    if (r.name == name_or_alias ||
        std::find(r.aliases.begin(), r.aliases.end(), name_or_alias) != r.aliases.end()) {
      return &r;
    }
  }
  return nullptr;
}

std::shared_ptr<const FeatureModelInterface> FeatureModelRegistry::Create(const std::string& name_or_alias) const {
  const FeatureModelRegistration* r = Find(name_or_alias);
  if (!r) throw UnknownFeatureModelError(name_or_alias);
  return r->create();
}

std::vector<const FeatureModelRegistration*> FeatureModelRegistry::All() const {
  std::vector<const FeatureModelRegistration*> all;
  for (const FeatureModelRegistration& r : registrations_) all.push_back(&r);
  std::stable_sort(all.begin(), all.end(), [](const FeatureModelRegistration* a, const FeatureModelRegistration* b) {
    return a->list_position < b->list_position;
  });
  return all;
}

std::string FeatureModelRegistry::NamesText() const {
  std::string text;
  for (const FeatureModelRegistration* r : All()) {
    if (!text.empty()) text += ", ";
    text += r->name;
    for (const std::string& alias : r->aliases) text += " (alias " + alias + ")";
  }
  return text;
}

std::shared_ptr<const FeatureModelInterface> CreateFeatureModel(const std::string& name_or_alias) {
  return FeatureModelRegistry::Instance().Create(name_or_alias);
}

}  // namespace bayes_imitation
