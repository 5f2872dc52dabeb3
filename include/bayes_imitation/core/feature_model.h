#ifndef BAYES_IMITATION_CORE_FEATURE_MODEL_H_
#define BAYES_IMITATION_CORE_FEATURE_MODEL_H_

#include <memory>
#include <optional>
#include <string>

#include "bayes_imitation/core/scan.h"

namespace bayes_imitation {

// Maps a scan to one discrete cell of the CPT. The learner and the policy only
// see this interface, so models with other cell counts plug in unchanged.
class FeatureModelInterface {
 public:
  virtual ~FeatureModelInterface() = default;

  // Name stored in model files, e.g. "paper".
  virtual std::string Name() const = 0;
  // Number of cells; cells are 0 .. CellCount() - 1.
  virtual int CellCount() const = 0;
  // The scan's cell, or nullopt when the scan has too few valid readings.
  virtual std::optional<int> Cell(const Scan& scan) const = 0;
  // Human-readable description of a cell for tools and rviz, e.g. "D=3 A=15 (3,0)".
  virtual std::string DescribeCell(int cell) const = 0;
};

// Creates a feature model by name ("paper", "side_weighted"); returns nullptr
// for an unknown name.
std::unique_ptr<FeatureModelInterface> CreateFeatureModel(const std::string& name);

// The names CreateFeatureModel knows, comma separated ("paper, side_weighted"),
// for error messages that list the choices.
std::string KnownFeatureModelNames();

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_FEATURE_MODEL_H_
