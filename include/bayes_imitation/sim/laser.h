#ifndef BAYES_IMITATION_SIM_LASER_H_
#define BAYES_IMITATION_SIM_LASER_H_

#include <cstdint>
#include <random>
#include <vector>

#include <box2d/box2d.h>

#include "bayes_imitation/core/features/pose.h"
#include "bayes_imitation/core/io/robot_params.h"
#include "bayes_imitation/core/features/scan.h"

namespace bayes_imitation {
namespace sim {

// A simulated URG: ray casts into the Box2D world (b2World::RayCast) from the
// laser's mount on the robot body. As flatland's laser, beam directions are
// computed once and only rotated per scan. Readings are integers in mm; no
// hit within range reads max_range_mm; optional Gaussian noise and dropouts
// come from a seeded generator, so scans are reproducible.
class SimLaser {
 public:
  // `mount` is the laser pose on the robot (mm, deg), from the URDF.
  SimLaser(const LaserParams& params, const Pose2D& mount, uint64_t seed);

  // One scan of the world as seen from `robot`, whose own fixtures are ignored.
  // Raw readings in the laser's geometry, beam j at first_beam_deg + j * step.
  const std::vector<double>& SenseRaw(const b2World& world, const b2Body* robot);

  // The same readings by one b2World::RayCast per beam (the broad phase),
  // the reference the culled casts of SenseRaw are tested against.
  const std::vector<double>& SenseRawBroadPhase(const b2World& world, const b2Body* robot);

  // The same, in the paper's 161-beam geometry (resampled by nearest angle
  // when the laser's geometry differs), stamped `time_s`.
  Scan Sense(const b2World& world, const b2Body* robot, double time_s);

  const LaserParams& params() const { return params_; }
  const Pose2D& mount() const { return mount_; }
  void Reseed(uint64_t seed) { rng_.seed(seed); }

 private:
  // Hit fraction of every beam (> 1: no hit), by b2World::RayCast per beam.
  void CastAll(const b2World& world, const b2Body* robot, const b2Vec2& origin, const b2Rot& rotation,
               float range_m, std::vector<float>* fractions) const;
  // The same fractions by b2Fixture::RayCast on the fixtures in each beam's
  // sector; false (nothing written) when the world has too many fixtures.
  bool CastCulled(const b2World& world, const b2Body* robot, const b2Vec2& origin, const b2Rot& rotation,
                  float range_m, std::vector<float>* fractions);
  // Fractions to readings: mm, noise and dropouts in beam order (the seeded stream).
  void ToRanges(const std::vector<float>& fractions);

  const LaserParams params_;
  const Pose2D mount_;
  b2Vec2 mount_m_;
  std::vector<b2Vec2> directions_;  // unit vectors in the robot frame
  double first_beam_rad_ = 0.0;  // beam 0 from the body's x axis
  double beam_step_rad_ = 0.0;
  std::vector<double> ranges_mm_;
  std::vector<float> fractions_;
  std::vector<uint64_t> masks_;  // per beam: candidate fixtures (scratch of CastCulled)
  bool paper_geometry_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_;
  std::uniform_real_distribution<double> uniform_;
};

}  // namespace sim
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_SIM_LASER_H_
