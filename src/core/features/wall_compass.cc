#include "bayes_imitation/core/features/wall_compass.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace bayes_imitation {
namespace {

using G = WallCompassGeometry;
constexpr double kDegToRad = M_PI / 180.0;
constexpr int kBins = static_cast<int>(90.0 / G::kBinDeg);

// A reading that hit something: valid and short of the range limit (a
// reading at the limit is "nothing seen").
bool Surface(double r) { return std::isfinite(r) && r >= kMinValidRangeMm && r < kMaxRangeMm; }

// The beams' directions, computed once (a scan's trigonometry was most of
// the compass's time).
struct BeamDirections {
  std::array<double, kScanBeams> cos{}, sin{};
  BeamDirections() {
    for (int i = 0; i < kScanBeams; ++i) {
      cos[static_cast<size_t>(i)] = std::cos(BeamAngleDeg(i) * kDegToRad);
      sin[static_cast<size_t>(i)] = std::sin(BeamAngleDeg(i) * kDegToRad);
    }
  }
};

// (x, y) rotated by deg.
Pose2D Rotated(double x, double y, double deg, double theta_deg) {
  const double c = std::cos(deg * kDegToRad), s = std::sin(deg * kDegToRad);
  return {c * x - s * y, s * x + c * y, theta_deg};
}

}  // namespace

double WrapQuarterDeg(double x_deg) { return x_deg - 90.0 * std::floor((x_deg + 45.0) / 90.0); }

std::optional<WallDirection> WallDirectionOf(const Scan& scan) {
  static const BeamDirections beams;
  std::array<double, kScanBeams> x{}, y{};
  std::array<bool, kScanBeams> surface{};
  for (int i = 0; i < kScanBeams; ++i) {
    const double r = scan.ranges_mm[static_cast<size_t>(i)];
    surface[static_cast<size_t>(i)] = Surface(r);
    x[static_cast<size_t>(i)] = r * beams.cos[static_cast<size_t>(i)];
    y[static_cast<size_t>(i)] = r * beams.sin[static_cast<size_t>(i)];
  }
  // Directions of the flat chords, modulo 90, and their histogram.
  // cos and sin of 4 x the direction (from the chord's unit vector by the
  // double-angle formula twice: no trigonometry per chord).
  std::array<double, kScanBeams> directions{}, cos4{}, sin4{};
  int chords = 0;
  std::array<int, kBins> votes{};
  for (int i = 0; i < kScanBeams; ++i) {
    if (!surface[static_cast<size_t>(i)]) continue;
    int j = i + 1;
    for (; j < kScanBeams && j <= i + G::kMaxChordBeams && surface[static_cast<size_t>(j)]; ++j) {
      const double dx = x[j] - x[i], dy = y[j] - y[i];
      if (dx * dx + dy * dy >= G::kChordMm * G::kChordMm) break;
    }
    // No chord: the range ends, a gap, a jump at the next beam, or too short.
    if (j >= kScanBeams || j > i + G::kMaxChordBeams || !surface[static_cast<size_t>(j)] || j - i < 2) continue;
    const double dx = x[j] - x[i], dy = y[j] - y[i];
    const double length = std::hypot(dx, dy);
    const int m = (i + j) / 2;
    const double off_line = std::abs(dx * (y[m] - y[i]) - dy * (x[m] - x[i])) / length;
    if (off_line > G::kFlatMm) continue;
    const double d = WrapQuarterDeg(std::atan2(dy, dx) / kDegToRad);
    const double c = dx / length, s = dy / length;
    const double c2 = c * c - s * s, s2 = 2.0 * c * s;
    cos4[static_cast<size_t>(chords)] = c2 * c2 - s2 * s2;
    sin4[static_cast<size_t>(chords)] = 2.0 * c2 * s2;
    directions[static_cast<size_t>(chords++)] = d;
    ++votes[static_cast<size_t>(std::min(kBins - 1, static_cast<int>((d + 45.0) / G::kBinDeg)))];
  }
  if (chords < G::kMinSupport) return std::nullopt;
  int peak = 0, best = -1;
  for (int b = 0; b < kBins; ++b) {  // a bin with its two neighbours, round the circle
    const int sum = votes[static_cast<size_t>((b + kBins - 1) % kBins)] + votes[static_cast<size_t>(b)] +
                    votes[static_cast<size_t>((b + 1) % kBins)];
    if (sum > best) best = sum, peak = b;
  }
  const double centre = -45.0 + (peak + 0.5) * G::kBinDeg;
  double sum_cos = 0.0, sum_sin = 0.0;
  int support = 0;
  for (int k = 0; k < chords; ++k) {
    const double d = directions[static_cast<size_t>(k)];
    if (std::abs(WrapQuarterDeg(d - centre)) > G::kWindowDeg) continue;
    sum_cos += cos4[static_cast<size_t>(k)];
    sum_sin += sin4[static_cast<size_t>(k)];
    ++support;
  }
  if (support < G::kMinSupport || support < G::kMinShare * chords) return std::nullopt;
  // Four times the direction is a full turn per 90 degrees: its circular mean.
  return WallDirection{WrapQuarterDeg(std::atan2(sum_sin, sum_cos) / kDegToRad / 4.0), support, chords};
}

std::optional<Pose2D> WallAlignedOdometry::Aligned(const Scan& scan, const Pose2D& odometry) {
  const std::optional<WallDirection> wall = WallDirectionOf(scan);
  if (!wall) return odometry;
  // The heading the walls say, modulo 90, minus the odometry's.
  const double correction = WrapQuarterDeg(-wall->direction_deg - odometry.theta_deg);
  return Rotated(odometry.x_mm, odometry.y_mm, correction, odometry.theta_deg + correction);
}

std::optional<Pose2D> WallAlignedOdometry::Update(const Scan& scan, const StepContext& context) {
  if (!context.odometry) return std::nullopt;
  const Pose2D& odometry = *context.odometry;
  const bool new_run = !last_run_time_s_ || context.run_time_s <= *last_run_time_s_;
  last_run_time_s_ = context.run_time_s;
  if (new_run) {
    run_start_s_ = context.run_time_s;
    correction_deg_ = 0.0;
    aligned_ = false;
    last_odometry_.reset();
  }
  const std::optional<WallDirection> wall = WallDirectionOf(scan);
  const bool settling = !aligned_ || context.run_time_s - run_start_s_ < kSettleS;
  if (settling) {
    if (wall) {
      correction_deg_ = WrapQuarterDeg(-wall->direction_deg - odometry.theta_deg);
      aligned_ = true;
    }
    pose_ = Rotated(odometry.x_mm, odometry.y_mm, correction_deg_, 0.0);
  } else {
    // The increment as the odometry measured it, turned by the correction.
    const Pose2D step = Rotated(odometry.x_mm - last_odometry_->x_mm, odometry.y_mm - last_odometry_->y_mm,
                                correction_deg_, 0.0);
    pose_.x_mm += step.x_mm;
    pose_.y_mm += step.y_mm;
    if (wall) {
      const double residual = WrapQuarterDeg(-wall->direction_deg - odometry.theta_deg - correction_deg_);
      if (std::abs(residual) <= kGateDeg) correction_deg_ += kGain * residual;
    }
  }
  last_odometry_ = odometry;
  pose_.theta_deg = odometry.theta_deg + correction_deg_;
  return pose_;
}

Pose2D WallAlignedOdometry::Reanchor(const Pose2D& pose) {
  if (last_odometry_) correction_deg_ = std::remainder(pose.theta_deg - last_odometry_->theta_deg, 360.0);
  aligned_ = true;
  pose_ = pose;
  return pose_;
}

}  // namespace bayes_imitation
