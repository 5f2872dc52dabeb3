#include "bayes_imitation/core/features/side_weighted_feature_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "bayes_imitation/core/features/reading.h"
#include "bayes_imitation/core/features/feature_model_registry.h"

namespace bayes_imitation {
namespace {

// |sin| of every beam's angle, computed once.
std::array<double, kScanBeams> AbsSines() {
  std::array<double, kScanBeams> s{};
  for (int i = 0; i < kScanBeams; ++i) s[i] = std::abs(std::sin(BeamAngleDeg(i) * M_PI / 180.0));
  return s;
}

// Smallest lateral distance r |sin| (or reading, lateral = false) of the valid
// readings of beams [begin, end); 3995 when none is valid. Counts valid ones.
double SectorMin(const Scan& scan, int begin, int end, bool lateral, int* valid) {
  static const std::array<double, kScanBeams> kAbsSin = AbsSines();
  double best = kMaxRangeMm;
  for (int i = begin; i < end; ++i) {
    const std::optional<double> r = ValidReadingMm(scan.ranges_mm[i]);
    if (!r) continue;
    ++*valid;
    best = std::min(best, lateral ? *r * kAbsSin[i] : *r);
  }
  return best;
}

}  // namespace

std::optional<SideWeightedFeatureModel::Features> SideWeightedFeatureModel::Compute(const Scan& scan) const {
  Features f;
  int valid = 0;
  f.right_mm = SectorMin(scan, 0, kRightEnd, true, &valid);
  f.front_mm = SectorMin(scan, kRightEnd, kFrontEnd, false, &valid);
  f.left_front_mm = SectorMin(scan, kFrontEnd, kLeftRearBegin, true, &valid);
  f.left_rear_mm = SectorMin(scan, kLeftRearBegin, kScanBeams, true, &valid);
  // "Fewer than half of its readings valid": 2 * valid < 161, as the paper model.
  if (2 * valid < kScanBeams) return std::nullopt;
  f.left_mm = std::min(f.left_front_mm, f.left_rear_mm);
  f.left_distance = std::min(kLeftDistances - 1, static_cast<int>(std::floor(f.left_mm / kLeftBinMm)));
  const double delta = std::min(f.left_front_mm, kOrientationCapMm) - std::min(f.left_rear_mm, kOrientationCapMm);
  f.left_orientation = delta < -kParallelBandMm ? 0 : delta > kParallelBandMm ? 2 : 1;
  f.front_distance = f.front_mm < kFrontNearMm ? 0 : f.front_mm < kFrontMidMm ? 1 : 2;
  f.right_distance = f.right_mm < kRightNearMm ? 0 : 1;
  f.cell = CellOf(f.left_distance, f.left_orientation, f.front_distance, f.right_distance);
  return f;
}

std::optional<int> SideWeightedFeatureModel::Cell(const Scan& scan) const {
  const std::optional<Features> f = Compute(scan);
  if (!f) return std::nullopt;
  return f->cell;
}

std::string SideWeightedFeatureModel::DescribeCell(int cell) const {
  std::ostringstream out;
  if (cell < 0 || cell >= kCells) {
    out << "invalid cell " << cell;
    return out.str();
  }
  const int ld = cell / 18, lo = cell / 6 % 3, fd = cell / 2 % 3, rd = cell % 2;
  static const char* const kOrientation[] = {"closing", "parallel", "opening"};
  static const char* const kFront[] = {"near", "mid", "far"};
  out << "LD=" << ld << " (" << ld * 100 << (ld == kLeftDistances - 1 ? "+" : "-" + std::to_string(ld * 100 + 99))
      << " mm) LO=" << kOrientation[lo] << " FD=" << kFront[fd] << " RD=" << (rd == 0 ? "near" : "far");
  return out.str();
}

BAYES_IMITATION_REGISTER_FEATURE_MODEL(SideWeightedFeatureModel, "side_weighted", 1,
                                       "wall following (paper, Section 3.3): the sides weighted over the front, 144 cells", "side")

}  // namespace bayes_imitation
