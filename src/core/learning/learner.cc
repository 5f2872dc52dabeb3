#include "bayes_imitation/core/learning/learner.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace bayes_imitation {
namespace {

const FeatureModelInterface& CheckedModel(
    const std::shared_ptr<const FeatureModelInterface>& model) {
  if (!model) throw std::invalid_argument("Learner needs a feature model");
  return *model;
}

}  // namespace

std::optional<int> LearningCell(const FeatureModelInterface& model, const Scan& scan,
                                const StepContext& context, const Velocities& taught) {
  const std::optional<int> cell = model.Cell(scan, context);
  if (!cell || model.Components() <= 1) return cell;
  return *cell + model.Component(taught);
}

std::optional<int> LearningCell(const FeatureModelInterface& model, FeatureLearnerInterface* learner,
                                const Scan& scan, const StepContext& context, const Velocities& taught) {
  if (!learner) return LearningCell(model, scan, context, taught);
  const std::optional<int> cell = learner->Cell(scan, context);
  if (!cell || model.Components() <= 1) return cell;
  return *cell + model.Component(taught);
}

Learner::Learner(std::shared_ptr<const FeatureModelInterface> model)
    : model_(std::move(model)),
      feature_learner_(CheckedModel(model_).NewFeatureLearner()),
      table_(model_->CellCount()) {}

void Learner::ObserveTruth(const Pose2D& world_pose) {
  if (feature_learner_) feature_learner_->ObserveTruth(world_pose);
}

std::shared_ptr<const FeatureModelInterface> Learner::features() const {
  return feature_learner_ ? feature_learner_->Learned() : model_;
}

bool Learner::Add(const Scan& scan, double trans_mm_s, double rot_deg_s) {
  return Add(scan, StepContext(), trans_mm_s, rot_deg_s);
}

bool Learner::Add(const Scan& scan, const StepContext& context, double trans_mm_s, double rot_deg_s) {
  if (!std::isfinite(trans_mm_s) || !std::isfinite(rot_deg_s)) {
    throw std::invalid_argument("non-finite velocity (translation " + std::to_string(trans_mm_s) +
                                " mm/s, rotation " + std::to_string(rot_deg_s) + " deg/s)");
  }
  const std::optional<int> cell =
      LearningCell(*model_, feature_learner_.get(), scan, context, {trans_mm_s, rot_deg_s});
  if (!cell) {
    ++skipped_no_cell_;
    return false;
  }
  table_.Add(*cell, trans_mm_s, rot_deg_s);
  ++added_;
  return true;
}

}  // namespace bayes_imitation
