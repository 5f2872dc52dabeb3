#ifndef BAYES_IMITATION_CORE_LEARNING_LEARNER_H_
#define BAYES_IMITATION_CORE_LEARNING_LEARNER_H_

#include <cstdint>
#include <memory>

#include "bayes_imitation/core/learning/cell_table.h"
#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/features/scan.h"

namespace bayes_imitation {

// The cell a taught sample goes to: Cell(scan, context), plus the component
// of its velocities for a mixture model; nullopt when the scan has no cell.
std::optional<int> LearningCell(const FeatureModelInterface& model, const Scan& scan,
                                const StepContext& context, const Velocities& taught);
// The same for a model that learns beside the CPT: the cell comes from its
// learning pass `learner` (NewFeatureLearner), which may learn from the step.
std::optional<int> LearningCell(const FeatureModelInterface& model, FeatureLearnerInterface* learner,
                                const Scan& scan, const StepContext& context, const Velocities& taught);

// Learning phase of the paper: each (scan, velocities) sample goes into the
// accumulators of the scan's cell. Works with any feature model.
class Learner {
 public:
  // Throws std::invalid_argument when model is null.
  explicit Learner(std::shared_ptr<const FeatureModelInterface> model);

  // Adds one sample; returns false (and counts it) when the scan has no cell.
  // Throws std::invalid_argument for non-finite velocities, which would
  // poison the cell's mean and variance.
  bool Add(const Scan& scan, double trans_mm_s, double rot_deg_s);
  // The same with the step's context, for models with parents beyond the
  // scan (docs/models.md): the sample goes to Cell(scan, context), and for a
  // mixture model to the component its velocities belong to.
  bool Add(const Scan& scan, const StepContext& context, double trans_mm_s, double rot_deg_s);

  // The true world pose of the sample just added (simulator teaching), for
  // models that record where their learned frame lies in the world.
  void ObserveTruth(const Pose2D& world_pose);

  const FeatureModelInterface& model() const { return *model_; }
  // The feature model with what it learned beside the CPT so far (the place
  // model's map); the one given for models that learn nothing else.
  std::shared_ptr<const FeatureModelInterface> features() const;
  const CellTable& table() const { return table_; }
  // Samples that went into the table.
  int64_t added() const { return added_; }
  // Samples whose scan had no cell (fewer than half the readings valid).
  int64_t skipped_no_cell() const { return skipped_no_cell_; }

 private:
  std::shared_ptr<const FeatureModelInterface> model_;
  std::unique_ptr<FeatureLearnerInterface> feature_learner_;  // null: the cell is model_->Cell
  CellTable table_;
  int64_t added_ = 0;
  int64_t skipped_no_cell_ = 0;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_LEARNING_LEARNER_H_
