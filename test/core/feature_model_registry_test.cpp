// The registry of feature models: every model of docs/models.md's table
// registered once, under its name, with its cell count; aliases, unknown
// names and double registrations.
#include "bayes_imitation/core/features/feature_model_registry.h"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "bayes_imitation/core/features/cone_view.h"
#include "bayes_imitation/core/learning/model.h"

namespace bayes_imitation {
namespace {

TEST(FeatureModelRegistryTest, EveryModelOfTheDocsIsRegisteredInOrder) {
  // docs/models.md, the table of models: name and cells.
  const std::vector<std::pair<std::string, int>> expected = {
      {"paper", 180}, {"side_weighted", 144}, {"cones", 729}, {"memory", 540},
      {"config", 23040}, {"mixture", 540}, {"phase", 5400}, {"place", 115200},
      {"config_side", 97344}, {"place_side", 92304}, {"config_place", 121860}, {"trail", 4608}};
  const std::vector<const FeatureModelRegistration*> all = FeatureModelRegistry::Instance().All();
  ASSERT_EQ(all.size(), expected.size());
  for (size_t i = 0; i < all.size(); ++i) {
    SCOPED_TRACE(expected[i].first);
    EXPECT_EQ(all[i]->name, expected[i].first);
    EXPECT_FALSE(all[i]->help.empty());
    EXPECT_EQ(all[i]->help.find('\n'), std::string::npos);  // one line
    const auto model = all[i]->create();
    ASSERT_NE(model, nullptr);
    EXPECT_EQ(model->Name(), expected[i].first);  // what model files store
    EXPECT_EQ(model->CellCount(), expected[i].second);
    // Only the paper's own cells are its cone grid; the refining models reach it through Coarse().
    EXPECT_EQ(model->ConeView() != nullptr, expected[i].first == "paper");
  }
}

TEST(FeatureModelRegistryTest, HasFeatureLearnerSaysWhatNewFeatureLearnerDoes) {
  // docs/models.md: the models that learn a map beside the CPT (place and those built on it, trail) or
  // keep a per-run frame while learning (config_side's walls' frame) have a learning pass in order.
  const std::vector<std::string> in_order = {"place", "config_side", "place_side", "config_place", "trail"};
  for (const FeatureModelRegistration* r : FeatureModelRegistry::Instance().All()) {
    SCOPED_TRACE(r->name);
    const auto model = r->create();
    const bool expected = std::find(in_order.begin(), in_order.end(), r->name) != in_order.end();
    EXPECT_EQ(model->HasFeatureLearner(), expected);
    EXPECT_EQ(model->NewFeatureLearner() != nullptr, expected);
  }
}

TEST(FeatureModelRegistryTest, AliasesNamesAndUnknownModels) {
  const FeatureModelRegistry& registry = FeatureModelRegistry::Instance();
  ASSERT_NE(registry.Find("side"), nullptr);
  EXPECT_EQ(registry.Find("side"), registry.Find("side_weighted"));
  EXPECT_EQ(CreateFeatureModel("side")->Name(), "side_weighted");
  EXPECT_EQ(registry.Find("Paper"), nullptr);  // names are exact
  EXPECT_EQ(registry.NamesText(),
            "paper, side_weighted (alias side), cones, memory, config, mixture, phase, place, config_side, "
            "place_side, config_place, trail");
  try {
    CreateFeatureModel("fancy");
    ADD_FAILURE() << "no exception";
  } catch (const UnknownFeatureModelError& e) {
    EXPECT_EQ(e.name(), "fancy");
    EXPECT_EQ(std::string(e.what()), "unknown feature model 'fancy' (known: " + registry.NamesText() + ")");
  }
}

TEST(FeatureModelRegistryTest, ANameOrAliasCannotBeTakenTwice) {
  FeatureModelRegistration twin{"paper", {}, "a second paper", 99, [] { return CreateFeatureModel("cones"); }};
  EXPECT_THROW(FeatureModelRegistry::Instance().Add(twin), std::logic_error);
  FeatureModelRegistration alias{"another", {"side"}, "takes side", 99, [] { return CreateFeatureModel("cones"); }};
  EXPECT_THROW(FeatureModelRegistry::Instance().Add(alias), std::logic_error);
  EXPECT_EQ(FeatureModelRegistry::Instance().Find("another"), nullptr);
}

TEST(FeatureModelRegistryTest, AModelOwnsOneSharedFeatureModel) {
  const Model model = Model::Named("memory");
  EXPECT_EQ(model.feature_model_name(), "memory");
  EXPECT_EQ(model.table.CellCount(), 540);
  const Model copy = model;  // copies share the one immutable instance
  EXPECT_EQ(copy.shared_features().get(), model.shared_features().get());
  EXPECT_THROW(Model(nullptr), std::invalid_argument);
  EXPECT_THROW(Model::Named("fancy"), UnknownFeatureModelError);
  EXPECT_TRUE(SameFeatureModel(*CreateFeatureModel("side"), *CreateFeatureModel("side_weighted")));
  EXPECT_FALSE(SameFeatureModel(*CreateFeatureModel("memory"), *CreateFeatureModel("mixture")));  // both 540 cells
}

}  // namespace
}  // namespace bayes_imitation
