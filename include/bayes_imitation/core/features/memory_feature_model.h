#ifndef BAYES_IMITATION_CORE_FEATURES_MEMORY_FEATURE_MODEL_H_
#define BAYES_IMITATION_CORE_FEATURES_MEMORY_FEATURE_MODEL_H_

#include <memory>
#include <optional>
#include <string>

#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/features/paper_feature_model.h"
#include "bayes_imitation/core/features/scan.h"
#include "bayes_imitation/core/features/step_context.h"

namespace bayes_imitation {

// The paper's cell refined by the previous step's turn (docs/models.md,
// "memory"): cell = 3 P + rb(previous rotation), 180 x 3 = 540 cells. The
// same scan while already turning and while driving straight are different
// situations for the operator; this keeps their Gaussians apart.
class MemoryFeatureModel : public FeatureModelInterface {
 public:
  static constexpr int kRotationBins = 3;  // 0 right, 1 straight, 2 left
  static constexpr int kStraight = 1;
  static constexpr double kStraightBandDegS = 5.0;
  static constexpr int kCells = PaperFeatureModel::kCells * kRotationBins;

  // The rotation bin rb(w) of a rotation velocity in deg/s, shared with the
  // mixture model: 0 (right) if w < -5, 2 (left) if w > 5, else 1 (straight;
  // the band's ends -5 and 5 included, and NaN, whose comparisons are false).
  static constexpr int RotationBin(double rot_deg_s) {
    return rot_deg_s < -kStraightBandDegS ? 0 : rot_deg_s > kStraightBandDegS ? 2 : kStraight;
  }
  // "right", "straight" or "left" for bins 0, 1, 2.
  static const char* RotationBinName(int bin);

  std::string Name() const override { return "memory"; }
  int CellCount() const override { return kCells; }
  // Without context the previous step counts as straight: 3 P + 1.
  std::optional<int> Cell(const Scan& scan) const override;
  // 3 P + rb(context.previous->rot_deg_s), straight when previous is nullopt.
  std::optional<int> Cell(const Scan& scan, const StepContext& context) const override;
  // e.g. "D=3 A=15 (cones 3,0) | previous: left".
  std::string DescribeCell(int cell) const override;

  std::shared_ptr<const FeatureModelInterface> Coarse() const override { return paper_; }
  int CoarseCell(int cell) const override { return cell / kRotationBins; }

 private:
  std::shared_ptr<const PaperFeatureModel> paper_ = std::make_shared<PaperFeatureModel>();
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_FEATURES_MEMORY_FEATURE_MODEL_H_
