#include "bayes_imitation/core/paper_feature_model.h"

#include <cmath>
#include <sstream>

#include "bayes_imitation/core/reading.h"

namespace bayes_imitation {

std::optional<PaperFeatureModel::Features> PaperFeatureModel::Compute(const Scan& scan) const {
  Features f;
  f.cone_min_mm.fill(kMaxRangeMm);
  int valid = 0;
  for (int i = 0; i < kScanBeams; ++i) {
    const std::optional<double> r = ValidReadingMm(scan.ranges_mm[i]);
    if (!r) continue;
    ++valid;
    double& cone_min = f.cone_min_mm[ConeOfBeam(i)];
    if (*r < cone_min) cone_min = *r;
  }
  // "Fewer than half of its readings valid": 2 * valid < 161.
  if (2 * valid < kScanBeams) return std::nullopt;

  // Order cones by (m[k], k): strict < keeps the lower index on ties.
  int a = 0;
  for (int k = 1; k < kCones; ++k) {
    if (f.cone_min_mm[k] < f.cone_min_mm[a]) a = k;
  }
  int b = (a == 0) ? 1 : 0;
  for (int k = 0; k < kCones; ++k) {
    if (k != a && f.cone_min_mm[k] < f.cone_min_mm[b]) b = k;
  }
  f.first_cone = a;
  f.second_cone = b;
  f.distance = DistanceOf(f.cone_min_mm[a]);
  f.angle = AngleOf(a, b);
  f.cell = kAngles * (f.distance - 1) + f.angle;
  return f;
}

std::optional<int> PaperFeatureModel::Cell(const Scan& scan) const {
  const std::optional<Features> f = Compute(scan);
  if (!f) return std::nullopt;
  return f->cell;
}

int PaperFeatureModel::DistanceOf(double nearest_mm) {
  const double clipped = nearest_mm < kDistanceClipMm ? nearest_mm : kDistanceClipMm;
  // std::lround rounds halves away from zero, i.e. up for our positive values.
  const long d = std::lround(clipped / 100.0);
  return d < 1 ? 1 : static_cast<int>(d);
}

void PaperFeatureModel::ConesOfAngle(int angle, int* a, int* b) {
  *a = angle / 5;
  const int rest = angle % 5;
  *b = rest < *a ? rest : rest + 1;
}

std::string PaperFeatureModel::DescribeCell(int cell) const {
  std::ostringstream out;
  if (cell < 0 || cell >= kCells) {
    out << "invalid cell " << cell;
    return out.str();
  }
  const int distance = cell / kAngles + 1;
  const int angle = cell % kAngles;
  int a = 0, b = 0;
  ConesOfAngle(angle, &a, &b);
  out << "D=" << distance << " A=" << angle << " (cones " << a << "," << b << ")";
  return out.str();
}

}  // namespace bayes_imitation
