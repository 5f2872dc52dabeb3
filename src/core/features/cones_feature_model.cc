#include "bayes_imitation/core/features/cones_feature_model.h"

#include <sstream>

#include "bayes_imitation/core/features/feature_model_registry.h"

namespace bayes_imitation {

std::optional<int> ConesFeatureModel::Cell(const Scan& scan) const {
  // The paper's scan rules and cone minima (3995 for a cone without a valid
  // reading, nullopt for a scan with too few valid readings).
  const std::optional<PaperFeatureModel::Features> f = paper_.Compute(scan);
  if (!f) return std::nullopt;
  int cell = 0;
  for (int k = PaperFeatureModel::kCones - 1; k >= 0; --k) cell = kLevels * cell + LevelOf(f->cone_min_mm[k]);
  return cell;
}

std::string ConesFeatureModel::DescribeCell(int cell) const {
  std::ostringstream out;
  if (cell < 0 || cell >= kCells) {
    out << "invalid cell " << cell;
    return out.str();
  }
  out << "cones R->L";
  for (int k = 0; k < PaperFeatureModel::kCones; ++k, cell /= kLevels) out << ' ' << cell % kLevels;
  out << " (<500/500-1000/>=1000 mm)";
  return out.str();
}

BAYES_IMITATION_REGISTER_FEATURE_MODEL(ConesFeatureModel, "cones", 2,
                                       "each of the paper's six cones' minimum in 3 levels = 729 cells")

}  // namespace bayes_imitation
