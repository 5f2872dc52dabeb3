#include "bayes_imitation/core/features/config_feature_model.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "bayes_imitation/core/features/feature_model_registry.h"

namespace bayes_imitation {
namespace {

// clamp(floor(v / 1000), 0, last), clamped as a double so that huge values
// never overflow the int.
int DistanceBin(double v_mm, int last) {
  const double bin = std::floor(v_mm / ConfigFeatureModel::kBinMm);
  return static_cast<int>(std::clamp(bin, 0.0, static_cast<double>(last)));
}

// "1000-1999", the first bin "0-999" (it also holds the negative values),
// the last "7000+".
std::string RangeText(int bin, int last) {
  const int from = bin * static_cast<int>(ConfigFeatureModel::kBinMm);
  if (bin == last) return std::to_string(from) + "+";
  return std::to_string(from) + "-" + std::to_string(from + static_cast<int>(ConfigFeatureModel::kBinMm) - 1);
}

}  // namespace

std::optional<int> ConfigFeatureModel::PoseBin(const Pose2D& odometry) {
  if (!std::isfinite(odometry.x_mm) || !std::isfinite(odometry.y_mm) || !std::isfinite(odometry.theta_deg)) {
    return std::nullopt;
  }
  const int xb = DistanceBin(odometry.x_mm, kXBins - 1);
  const int yb = DistanceBin(odometry.y_mm, kYBins - 1);
  // fmod by a full turn first keeps lround in range for any heading; it is
  // exact and keeps the sign, so the rounding (halves away from zero) and
  // the result mod 4 are those of lround(theta / 90).
  const long step = std::lround(std::fmod(odometry.theta_deg, 360.0) / kHeadingStepDeg);
  const int hb = static_cast<int>((step % kHeadings + kHeadings) % kHeadings);
  return kYBins * kHeadings * xb + kHeadings * yb + hb;
}

std::optional<int> ConfigFeatureModel::Cell(const Scan& scan) const {
  (void)scan;
  return std::nullopt;
}

std::optional<int> ConfigFeatureModel::Cell(const Scan& scan, const StepContext& context) const {
  if (!context.odometry) return std::nullopt;
  const std::optional<int> pose = PoseBin(*context.odometry);
  if (!pose) return std::nullopt;
  const std::optional<int> paper = paper_->Cell(scan);
  if (!paper) return std::nullopt;
  return kPoseBins * *paper + *pose;
}

std::string ConfigFeatureModel::DescribeCell(int cell) const {
  std::ostringstream out;
  if (cell < 0 || cell >= kCells) {
    out << "invalid cell " << cell;
    return out.str();
  }
  static const char* const kHeadingNames[8] = {"east",  "north-east", "north", "north-west",
                                               "west",  "south-west", "south", "south-east"};
  const int pose = cell % kPoseBins;
  const int xb = pose / (kYBins * kHeadings), yb = pose / kHeadings % kYBins, hb = pose % kHeadings;
  out << paper_->DescribeCell(CoarseCell(cell)) << " | pose x " << RangeText(xb, kXBins - 1) << " mm, y "
      << RangeText(yb, kYBins - 1) << " mm, heading " << kHeadingNames[hb * 8 / kHeadings];
  return out.str();
}

BAYES_IMITATION_REGISTER_FEATURE_MODEL(ConfigFeatureModel, "config", 4,
                                       "the paper's cell x a coarse odometry pose = 23040 cells")

}  // namespace bayes_imitation
