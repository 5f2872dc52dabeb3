#ifndef BAYES_IMITATION_CORE_FEATURES_CONE_VIEW_H_
#define BAYES_IMITATION_CORE_FEATURES_CONE_VIEW_H_

#include <array>
#include <optional>

#include "bayes_imitation/core/features/scan.h"

namespace bayes_imitation {

// The paper's six cones over the 161 beams (docs/models.md), right to left.
inline constexpr int kConeCount = 6;

// Everything the paper's cell is made of for one scan, for tools and rviz.
struct ConeFeatures {
  std::array<double, kConeCount> cone_min_mm{};  // m[k], 3995 for a cone with no valid reading
  int distance = 0;                              // D, 1..6
  int first_cone = 0;                            // a
  int second_cone = 0;                           // b
  int angle = 0;                                 // A, 0..29
  int cell = 0;                                  // 30 * (D - 1) + A
};

// Optional hooks of a feature model whose cells are the paper's Distance x
// Angle grid (FeatureModelInterface::ConeView()): what the rviz markers draw
// and the grid coordinates inspect and the coverage plot show. A separate
// interface because most models have no such view.
class ConeViewInterface {
 public:
  virtual ~ConeViewInterface() = default;
  // The cone minima and chosen cones of a scan; nullopt when it has no cell.
  virtual std::optional<ConeFeatures> ConesOf(const Scan& scan) const = 0;
  // Distance (1..6) and Angle (0..29) of one of the model's cells.
  virtual int DistanceOfCell(int cell) const = 0;
  virtual int AngleOfCell(int cell) const = 0;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_FEATURES_CONE_VIEW_H_
