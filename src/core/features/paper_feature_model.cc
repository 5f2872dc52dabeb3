#include "bayes_imitation/core/features/paper_feature_model.h"

#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <sstream>
#include <tuple>

#include "bayes_imitation/core/features/feature_model_registry.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace bayes_imitation {

namespace {

// kConeBegin[k] is the first beam of cone k, kConeBegin[6] = 161, from
// cone(i) = min(5, floor(6 i / 160)): {0, 27, 54, 80, 107, 134, 161}.
constexpr std::array<int, PaperFeatureModel::kCones + 1> ConeBegins() {
  std::array<int, PaperFeatureModel::kCones + 1> begins{};
  for (int i = kScanBeams - 1; i >= 0; --i) begins[PaperFeatureModel::ConeOfBeam(i)] = i;
  begins[PaperFeatureModel::kCones] = kScanBeams;
  return begins;
}
constexpr std::array<int, PaperFeatureModel::kCones + 1> kConeBegin = ConeBegins();

// The reading as the cone minimum sees it: an invalid reading (below 20 mm,
// NaN: the comparison is false) becomes 3995, which is what a cone without
// valid readings reads anyway; above 3995 and +inf are clipped to 3995.
inline double ConeValue(double r) {
  const double clipped = r < kMaxRangeMm ? r : kMaxRangeMm;
  return r >= kMinValidRangeMm ? clipped : kMaxRangeMm;
}

// Two readings at a time (GCC/Clang vector extension: SSE2 on x86-64, NEON
// on arm64, plain code elsewhere). The features must cost under 100 ns a scan
// (>= 10 M scans/s); scalar code needs about 125 ns for the 161 readings.
typedef double Double2 __attribute__((vector_size(16)));
typedef long long Mask2 __attribute__((vector_size(16)));

// +inf in the lanes that are not valid (x + 0 = x exactly; NaN stays NaN),
// two operations instead of a three-operation select.
inline Double2 Ignore(Double2 x, Mask2 valid) {
  const Mask2 inf = {0x7ff0000000000000LL, 0x7ff0000000000000LL};
  return x + reinterpret_cast<Double2>(~valid & inf);
}

// Lane-wise a < b ? a : b; b where a is NaN (minpd's rule; the minima never are).
inline Double2 Min(Double2 a, Double2 b) {
#if defined(__SSE2__)
  return reinterpret_cast<Double2>(_mm_min_pd(reinterpret_cast<__m128d>(a), reinterpret_cast<__m128d>(b)));
#else
  return a < b ? a : b;
#endif
}

// Smallest valid reading of beams [begin, end) (3995 when none is valid),
// adding the number of valid readings to *valid. Same rule as ConeValue.
// The last 1-3 readings of a cone are one more block of four that ends at
// `end` and overlaps readings already seen: a minimum does not mind seeing a
// reading twice, the count takes only the new lanes. Without the scalar tail
// the features cost 80 instead of 110 ns (>= 12 M scans/s, issue 16).
inline double ConeMin(const double* r, int begin, int end, int* valid) {
  const Double2 lo = {kMinValidRangeMm, kMinValidRangeMm};
  const Double2 hi = {kMaxRangeMm, kMaxRangeMm};
  Double2 m = hi, n = hi;  // two independent minima: 4 readings a step
  Mask2 count2 = {0, 0};
  int i = begin;
  for (; i + 4 <= end; i += 4) {
    Double2 x, y;
    std::memcpy(&x, r + i, sizeof(x));
    std::memcpy(&y, r + i + 2, sizeof(y));
    const Mask2 ok_x = x >= lo;  // all ones where valid; false for NaN
    const Mask2 ok_y = y >= lo;
    // The minima start at 3995, so readings above it (and +inf) need no clip.
    m = Min(Ignore(x, ok_x), m);
    n = Min(Ignore(y, ok_y), n);
    count2 -= ok_x;
    count2 -= ok_y;
  }
  if (i < end) {
    const int from = end - 4;  // >= begin: every cone has at least 4 beams
    Double2 x, y;
    std::memcpy(&x, r + from, sizeof(x));
    std::memcpy(&y, r + from + 2, sizeof(y));
    const Mask2 ok_x = x >= lo;
    const Mask2 ok_y = y >= lo;
    m = Min(Ignore(x, ok_x), m);
    n = Min(Ignore(y, ok_y), n);
    // Lane k holds beam from + k; beams below i were counted by the loop.
    const Mask2 lane_x = {from, from + 1};
    const Mask2 lane_y = {from + 2, from + 3};
    const Mask2 first_new = {i, i};
    count2 -= ok_x & (lane_x >= first_new);
    count2 -= ok_y & (lane_y >= first_new);
  }
  m = n < m ? n : m;
  *valid += static_cast<int>(count2[0] + count2[1]);
  return m[0] < m[1] ? m[0] : m[1];
}

constexpr bool EveryConeHasFourBeams() {
  for (int k = 0; k < PaperFeatureModel::kCones; ++k) {
    if (kConeBegin[k + 1] - kConeBegin[k] < 4) return false;
  }
  return true;
}
static_assert(EveryConeHasFourBeams(), "ConeMin reads blocks of four beams inside a cone");

}  // namespace

std::optional<PaperFeatureModel::Features> PaperFeatureModel::Compute(const Scan& scan) const {
  // Same rule as ValidReadingMm (reading.h), applied per cone without branches.
  Features f;
  int valid = 0;
  const double* r = scan.ranges_mm.data();
  for (int k = 0; k < kCones; ++k) {
    f.cone_min_mm[k] = ConeMin(r, kConeBegin[k], kConeBegin[k + 1], &valid);
  }
  // "Fewer than half of its readings valid": 2 * valid < 161.
  if (2 * valid < kScanBeams) return std::nullopt;

  // Order cones by (m[k], k): strict < keeps the lower index on ties. One
  // pass keeps the two smallest (a cone's index is larger than all before it,
  // so "<" on the values alone is the order on (m[k], k)).
  const std::array<double, kCones>& c = f.cone_min_mm;
  int a = 0, b = 1;
  double best = c[0], second = c[1];
  if (c[1] < c[0]) {
    a = 1;
    b = 0;
    best = c[1];
    second = c[0];
  }
  for (int k = 2; k < kCones; ++k) {
    if (c[k] < best) {
      second = best;
      b = a;
      best = c[k];
      a = k;
    } else if (c[k] < second) {
      second = c[k];
      b = k;
    }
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
  // For 0 <= x (x - floor(x) is exact) the same without the libm call.
  const double x = clipped / 100.0;
  long d;
  if (x >= 0.0) {
    d = static_cast<long>(x);
    if (x - static_cast<double>(d) >= 0.5) ++d;
  } else {
    d = std::lround(x);
  }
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

std::vector<FeatureModelParameter> PaperFeatureModel::Parameters() const {
  return {{"beams", kScanBeams},
          {"first_beam_deg", kFirstBeamDeg},
          {"beam_step_deg", kBeamStepDeg},
          {"min_valid_range_mm", kMinValidRangeMm},
          {"max_range_mm", kMaxRangeMm},
          {"cones", kCones},
          {"distances", kDistances},
          {"angles", kAngles},
          {"distance_clip_mm", kDistanceClipMm}};
}

namespace {

// The documented order key of candidate `other` for `cell` (policy.h).
std::tuple<int, int, int, int, int> NearestKey(int cell, int other) {
  int a = 0, b = 0, a2 = 0, b2 = 0;
  PaperFeatureModel::ConesOfAngle(cell % PaperFeatureModel::kAngles, &a, &b);
  PaperFeatureModel::ConesOfAngle(other % PaperFeatureModel::kAngles, &a2, &b2);
  const int d = cell / PaperFeatureModel::kAngles + 1;
  const int d2 = other / PaperFeatureModel::kAngles + 1;
  return {std::abs(a2 - a), std::abs(b2 - b), std::abs(d2 - d), d2, other};
}

}  // namespace

bool PaperFeatureModel::NearerCell(int cell, int x, int y) const {
  // Both keys end with the candidate itself: a strict total order.
  return NearestKey(cell, x) < NearestKey(cell, y);
}

BAYES_IMITATION_REGISTER_FEATURE_MODEL(PaperFeatureModel, "paper", 0,
                                       "the paper's network: 6 Distances x 30 cone-pair Angles = 180 cells")

}  // namespace bayes_imitation
