#include "bayes_imitation/sim/laser.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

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
  first_beam_rad_ = (mount.theta_deg + params.first_beam_deg) * M_PI / 180.0;
  beam_step_rad_ = params.beam_step_deg * M_PI / 180.0;
  directions_.reserve(params.beams);
  for (int j = 0; j < params.beams; ++j) {
    // The mount's yaw is folded in here so each scan only rotates by the body angle.
    const double angle =
        (mount.theta_deg + params.first_beam_deg + j * params.beam_step_deg) * M_PI / 180.0;
    directions_.emplace_back(static_cast<float>(std::cos(angle)), static_cast<float>(std::sin(angle)));
  }
}

// Why not b2World::RayCast for every beam: its dynamic-tree walk and virtual
// callbacks were most of a scan's 15 us, for a world of a dozen polygons. All
// 161 beams start at one point, so the fixtures a beam can hit are known from
// each fixture's bounding box: the angular sector it covers and its nearest
// distance. Each beam then asks only those fixtures, nearest box first, with
// Box2D's own b2Fixture::RayCast. b2World::RayCast reports the smallest
// fraction over the same fixture ray casts (a fixture's fraction does not
// depend on the clip), so the readings are bit for bit the same
// (laser_test compares both on random poses).
namespace {

constexpr int kMaxCulledFixtures = 64;  // one bit each in a beam's candidate mask
// Conservative margins: a box is a candidate one beam step early and late, and
// is skipped only when its nearest point is 1 mm behind the best hit so far.
constexpr double kSkipMarginM = 0.001;

struct Candidate {
  const b2Fixture* fixture;
  int child;
  double near_m;  // distance from the laser to the fixture's bounding box
  b2AABB box;
};

}  // namespace

void SimLaser::CastAll(const b2World& world, const b2Body* robot, const b2Vec2& origin, const b2Rot& rotation,
                       float range_m, std::vector<float>* fractions) const {
  fractions->assign(directions_.size(), 2.0f);  // > 1: no hit
  ClosestHitCallback callback(robot);
  for (size_t j = 0; j < directions_.size(); ++j) {
    const b2Vec2 end = origin + range_m * b2Mul(rotation, directions_[j]);
    callback.Clear();
    world.RayCast(&callback, origin, end);
    (*fractions)[j] = callback.fraction();
  }
}

bool SimLaser::CastCulled(const b2World& world, const b2Body* robot, const b2Vec2& origin, const b2Rot& rotation,
                          float range_m, std::vector<float>* fractions) {
  Candidate candidates[kMaxCulledFixtures];
  int count = 0;
  for (const b2Body* body = world.GetBodyList(); body != nullptr; body = body->GetNext()) {
    if (body == robot) continue;
    for (const b2Fixture* f = body->GetFixtureList(); f != nullptr; f = f->GetNext()) {
      if (f->IsSensor()) continue;
      for (int child = 0; child < f->GetShape()->GetChildCount(); ++child) {
        b2AABB box;
        f->GetShape()->ComputeAABB(&box, body->GetTransform(), child);  // includes the polygon skin
        const double dx = std::max({0.0, static_cast<double>(box.lowerBound.x) - origin.x,
                                    static_cast<double>(origin.x) - box.upperBound.x});
        const double dy = std::max({0.0, static_cast<double>(box.lowerBound.y) - origin.y,
                                    static_cast<double>(origin.y) - box.upperBound.y});
        const double near_m = std::hypot(dx, dy);
        if (near_m > range_m + kSkipMarginM) continue;  // out of range for every beam
        if (count == kMaxCulledFixtures) return false;
        candidates[count++] = Candidate{f, child, near_m, box};
      }
    }
  }
  // Nearest box first: bit i of a beam's mask is the i-th nearest candidate.
  std::sort(candidates, candidates + count,
            [](const Candidate& a, const Candidate& b) { return a.near_m < b.near_m; });

  const int beams = static_cast<int>(directions_.size());
  masks_.assign(directions_.size(), 0);
  // Beam j points at angle first + j * step from the body's x axis (mount yaw included).
  const double body_angle = std::atan2(rotation.s, rotation.c);
  const double first = body_angle + first_beam_rad_;
  for (int i = 0; i < count; ++i) {
    const uint64_t bit = uint64_t{1} << i;
    const b2AABB& box = candidates[i].box;
    if (candidates[i].near_m == 0.0 || std::abs(beam_step_rad_) < 1e-9) {
      for (int j = 0; j < beams; ++j) masks_[j] |= bit;  // the laser inside the box: every beam
      continue;
    }
    // Seen from outside, the box covers less than 180 degrees around the
    // direction of its centre; its corners give the sector.
    const double cx = 0.5 * (box.lowerBound.x + box.upperBound.x) - origin.x;
    const double cy = 0.5 * (box.lowerBound.y + box.upperBound.y) - origin.y;
    double min_rel = 0.0, max_rel = 0.0;
    for (int corner = 0; corner < 4; ++corner) {
      const double x = (corner & 1 ? box.upperBound.x : box.lowerBound.x) - origin.x;
      const double y = (corner & 2 ? box.upperBound.y : box.lowerBound.y) - origin.y;
      const double rel = std::atan2(cx * y - cy * x, cx * x + cy * y);
      min_rel = std::min(min_rel, rel);
      max_rel = std::max(max_rel, rel);
    }
    const double centre = std::remainder(std::atan2(cy, cx) - first, 2.0 * M_PI);
    for (double wrap : {-2.0 * M_PI, 0.0, 2.0 * M_PI}) {
      const double a = (centre + wrap + min_rel) / beam_step_rad_;
      const double b = (centre + wrap + max_rel) / beam_step_rad_;
      const double from = std::min(a, b) - 1.0, to = std::max(a, b) + 1.0;
      if (to < 0.0 || from > beams - 1) continue;
      const int first_beam = std::max(0, static_cast<int>(std::floor(from)));
      const int last_beam = std::min(beams - 1, static_cast<int>(std::ceil(to)));
      for (int j = first_beam; j <= last_beam; ++j) masks_[j] |= bit;
    }
  }

  fractions->assign(directions_.size(), 2.0f);
  b2RayCastInput input;
  input.p1 = origin;
  input.maxFraction = 1.0f;
  for (int j = 0; j < beams; ++j) {
    input.p2 = origin + range_m * b2Mul(rotation, directions_[j]);  // as b2World::RayCast gets it
    float best = 2.0f;
    for (uint64_t mask = masks_[j]; mask != 0; mask &= mask - 1) {
      const Candidate& c = candidates[__builtin_ctzll(mask)];
      if (best <= 1.0f && c.near_m > best * range_m + kSkipMarginM) break;  // all further boxes are behind
      b2RayCastOutput output;
      if (c.fixture->RayCast(&output, input, c.child) && output.fraction < best) best = output.fraction;
    }
    (*fractions)[j] = best;
  }
  return true;
}

const std::vector<double>& SimLaser::SenseRaw(const b2World& world, const b2Body* robot) {
  const b2Transform& pose = robot->GetTransform();
  const b2Vec2 origin = b2Mul(pose, mount_m_);
  const float range_m = static_cast<float>(params_.max_range_mm / 1000.0);
  if (!CastCulled(world, robot, origin, pose.q, range_m, &fractions_)) {
    CastAll(world, robot, origin, pose.q, range_m, &fractions_);
  }
  ToRanges(fractions_);
  return ranges_mm_;
}

const std::vector<double>& SimLaser::SenseRawBroadPhase(const b2World& world, const b2Body* robot) {
  const b2Transform& pose = robot->GetTransform();
  const b2Vec2 origin = b2Mul(pose, mount_m_);
  const float range_m = static_cast<float>(params_.max_range_mm / 1000.0);
  CastAll(world, robot, origin, pose.q, range_m, &fractions_);
  ToRanges(fractions_);
  return ranges_mm_;
}

void SimLaser::ToRanges(const std::vector<float>& fractions) {
  const bool noisy = params_.noise_stddev_mm > 0.0;
  const bool dropouts = params_.dropout_probability > 0.0;
  for (size_t j = 0; j < fractions.size(); ++j) {
    double range_mm = params_.max_range_mm;
    if (fractions[j] <= 1.0f) {
      range_mm = fractions[j] * params_.max_range_mm;
      if (noisy) range_mm += noise_(rng_);
      range_mm = std::clamp(std::round(range_mm), 0.0, params_.max_range_mm);
    }
    if (dropouts && uniform_(rng_) < params_.dropout_probability) range_mm = 0.0;  // URG error code
    ranges_mm_[j] = range_mm;
  }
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
