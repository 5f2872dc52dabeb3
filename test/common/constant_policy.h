#ifndef BAYES_IMITATION_TEST_COMMON_CONSTANT_POLICY_H_
#define BAYES_IMITATION_TEST_COMMON_CONSTANT_POLICY_H_

// A policy whose every decision is known by hand, for the tests of what
// drives a policy (session, PolicyLoop in the simulator and on the emulated
// robot): one copy instead of one a test.
#include <memory>

#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/core/inference/policy.h"
#include "bayes_imitation/core/learning/cell_table.h"

namespace bayes_imitation {
namespace testing_util {

// Every cell of the paper model saw (300 mm/s, 10 deg/s) twice: zero
// variance, so every decision is exactly that.
inline std::unique_ptr<Policy> ConstantPolicy() {
  std::shared_ptr<const FeatureModelInterface> model = CreateFeatureModel("paper");
  CellTable table(model->CellCount());
  for (int cell = 0; cell < model->CellCount(); ++cell) {
    table.Add(cell, 300, 10);
    table.Add(cell, 300, 10);
  }
  return std::make_unique<Policy>(model, table, PolicyOptions());
}

}  // namespace testing_util
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_TEST_COMMON_CONSTANT_POLICY_H_
