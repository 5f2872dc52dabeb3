#include "bayes_imitation/sim/laser.h"

#include <algorithm>
#include <cmath>

#include "bayes_imitation/core/features/scan_resampling.h"

namespace bayes_imitation {
namespace sim {
namespace {

// Keeps the closest hit that is not on the robot itself (flatland's callback):
// returning the fraction clips the ray, -1 ignores the fixture.
class ClosestHitCallback : public b2RayCastCallback {
 public:
  explicit ClosestHitCallback(const b2Body* robot) : robot_(robot) {}

  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float fraction) override {
    if (fixture->GetBody() == robot_ || fixture->IsSensor()) return -1.0f;
    fraction_ = fraction;
    return fraction;
  }

  void Clear() { fraction_ = 2.0f; }
  float fraction() const { return fraction_; }

 private:
  const b2Body* robot_;
  float fraction_ = 2.0f;  // > 1: no hit
};

}  // namespace

SimLaser::SimLaser(const LaserParams& params, const Pose2D& mount, uint64_t seed)
    : params_(params),
      mount_(mount),
      mount_m_(static_cast<float>(mount.x_mm / 1000.0), static_cast<float>(mount.y_mm / 1000.0)),
      ranges_mm_(params.beams, params.max_range_mm),
      paper_geometry_(params.beams == kScanBeams && params.first_beam_deg == kFirstBeamDeg &&
                      params.beam_step_deg == kBeamStepDeg && mount.theta_deg == 0.0),
      rng_(seed),
      noise_(0.0, params.noise_stddev_mm > 0 ? params.noise_stddev_mm : 1.0),
      uniform_(0.0, 1.0) {
  directions_.reserve(params.beams);
  for (int j = 0; j < params.beams; ++j) {
    // The mount's yaw is folded in here so each scan only rotates by the body angle.
    const double angle =
        (mount.theta_deg + params.first_beam_deg + j * params.beam_step_deg) * M_PI / 180.0;
    directions_.emplace_back(static_cast<float>(std::cos(angle)), static_cast<float>(std::sin(angle)));
  }
}

const std::vector<double>& SimLaser::SenseRaw(const b2World& world, const b2Body* robot) {
  const b2Transform& pose = robot->GetTransform();
  const b2Vec2 origin = b2Mul(pose, mount_m_);
  const float range_m = static_cast<float>(params_.max_range_mm / 1000.0);
  ClosestHitCallback callback(robot);
  const bool noisy = params_.noise_stddev_mm > 0.0;
  const bool dropouts = params_.dropout_probability > 0.0;
  for (size_t j = 0; j < directions_.size(); ++j) {
    const b2Vec2 end = origin + range_m * b2Mul(pose.q, directions_[j]);
    callback.Clear();
    world.RayCast(&callback, origin, end);
    double range_mm = params_.max_range_mm;
    if (callback.fraction() <= 1.0f) {
      range_mm = callback.fraction() * params_.max_range_mm;
      if (noisy) range_mm += noise_(rng_);
      range_mm = std::clamp(std::round(range_mm), 0.0, params_.max_range_mm);
    }
    if (dropouts && uniform_(rng_) < params_.dropout_probability) range_mm = 0.0;  // URG error code
    ranges_mm_[j] = range_mm;
  }
  return ranges_mm_;
}

Scan SimLaser::Sense(const b2World& world, const b2Body* robot, double time_s) {
  const std::vector<double>& raw = SenseRaw(world, robot);
  if (!paper_geometry_) {
    LaserGeometry geometry;
    geometry.angle_min_deg = mount_.theta_deg + params_.first_beam_deg;
    geometry.angle_increment_deg = params_.beam_step_deg;
    return ResampleToPaperBeams(raw, geometry, time_s);
  }
  Scan scan;
  scan.time_s = time_s;
  std::copy(raw.begin(), raw.end(), scan.ranges_mm.begin());
  return scan;
}

}  // namespace sim
}  // namespace bayes_imitation
