#ifndef BAYES_IMITATION_CORE_FEATURES_ANCHORED_WALL_ODOMETRY_H_
#define BAYES_IMITATION_CORE_FEATURES_ANCHORED_WALL_ODOMETRY_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bayes_imitation/core/features/place_estimate.h"
#include "bayes_imitation/core/features/pose.h"
#include "bayes_imitation/core/features/scan.h"
#include "bayes_imitation/core/features/step_context.h"
#include "bayes_imitation/core/features/wall_compass.h"
#include "bayes_imitation/core/localisation/particle_filter.h"
#include "bayes_imitation/core/localisation/place_localiser.h"
#include "bayes_imitation/core/localisation/place_map.h"

namespace bayes_imitation {

// config_side's position source at run time (docs/models.md, "config_side",
// "Recovering from a kidnap"): the wall-aligned odometry of the run (W, the
// pose since the run's start in the walls' frame), re-anchored from the
// place filter when the laser clearly contradicts it. In normal driving W is
// exactly WallAlignedOdometry's; the filter runs beside it in the map
// learned from the teaching data (the frame M of the first taught run).
//
// The anchor A is where this run's wall frame lies in the map:
//   A = M o W^-1, fixed once the filter is confident (kAnchorSteps running,
//   after its start scans), then followed by kFollowGain of each step's
//   A = M o W^-1 while A o W and M agree (within kAgreeMm, kAgreeDeg): the
//   odometry's scale error and the map's offsets move it slowly.
// A surprise is a step where the filter is confident and explains the scan
// (likelihood at M >= kFilterLikelihood) while the odometry's pose in the map,
// A o W, explains it much worse (likelihood < kSurpriseRatio x M's: in a
// corridor a pose displaced along it still explains the side walls, so no
// absolute threshold) and lies far from M
// (> kSurpriseMm or > kSurpriseDeg), both A o W and M on what was taught
// (PlaceMap::HasNodeNear: a robot that strays off it sees walls the map
// lacks). After kSurpriseSteps surprises running
// W is re-anchored from the filter, W := A^-1 o M (a kidnap: the robot is
// where the laser says, relative to where this run began), and A is kept.
// Lifted and put back at the start (a person lifts the robot back to where
// the run began): from the onset of a surprise (the odometry's pose explains
// the scan less than kOnsetRatio x its running level, kept while it fits) the run's start
// pose, moved on by the odometry since the onset, is a second hypothesis;
// when it explains the scan (>= kFilterLikelihood) and the odometry's pose
// less than kOnsetRatio x as well, kSurpriseSteps running, W is put there. It needs no filter, so it does not wait for the filter's recovery.
// Kidnapped where the filter does not recover (it may lock onto a
// look-alike or onto the 180-degree twin, where the map holds taught poses
// facing that way: the mapper's registration errors): kSurpriseSteps after
// the onset a second filter starts, spread over the taught poses that lie
// on the taught way in this run's wall frame (`taught_way`, for config_side:
// a pose bin the CPT has samples in, so the priors come from what the
// operator drove, not from the map's errors), and re-anchors as the first
// one does. Both re-anchor only onto a pose on the taught way.
// Without a map (an old model file) W is WallAlignedOdometry's and nothing
// else runs.
//
// A 180-degree twin (scenarios 1 and 2 are point-symmetric): A is fixed
// from the filter at the run's start, where the start prior tells a pose
// from its twin; a filter that later sits on the twin of the truth still
// explains the scan at A o W as well, so no surprise re-anchors onto it.
class AnchoredWallOdometry {
 public:
  static constexpr double kConfidentMm = 150.0;  // the filter's mode-cluster spread...
  static constexpr double kConfidentDeg = 10.0;
  static constexpr double kConfidentWeight = 0.5;  // ... and weight, as config_place's gate
  static constexpr double kFilterLikelihood = 0.6;
  static constexpr int kAnchorSteps = 10;
  static constexpr double kFollowGain = 0.05;
  static constexpr double kAgreeMm = 300.0;
  static constexpr double kAgreeDeg = 20.0;
  static constexpr double kSurpriseRatio = 0.5;
  static constexpr double kSurpriseMm = 500.0;
  static constexpr double kSurpriseDeg = 30.0;
  static constexpr int kSurpriseSteps = 5;
  static constexpr double kOnsetRatio = 0.8;
  static constexpr double kReferenceGain = 0.1;  // the odometry pose's running likelihood level

  // Whether a pose of this run's wall frame lies on the taught way.
  using TaughtWay = std::function<bool(const Pose2D& w)>;

  // `map` may be null or empty: then only the wall-aligned odometry runs.
  // Without `taught_way` every pose is on it.
  AnchoredWallOdometry(std::shared_ptr<const localisation::PlaceMap> map, const localisation::FilterOptions& options,
                       uint64_t seed, TaughtWay taught_way = nullptr);

  // The step's pose in this run's wall frame; nullopt without odometry.
  std::optional<Pose2D> Update(const Scan& scan, const StepContext& context);

  // The filter's belief after the last Update (nullopt without a map or
  // before its first estimate).
  std::optional<PlaceEstimate> Place() const;
  // e.g. "wall frame: odometry heading +1.2 deg | anchored, 1 re-anchor,
  // place (1200, -300 mm, 90 deg) +-40 mm 3 deg".
  std::string Describe() const;

  const WallAlignedOdometry& frame() const { return frame_; }
  const std::optional<Pose2D>& anchor() const { return anchor_; }
  int reanchors() const { return reanchors_; }
  int surprise_steps() const { return surprise_steps_; }

  // The pure rules, public for tests by hand.
  static bool Confident(const localisation::FilterEstimate& estimate);
  // Whether poses a and b lie within mm and deg of each other.
  static bool Within(const Pose2D& a, const Pose2D& b, double mm, double deg);
  // a moved by `gain` of the way to b (positions linearly, the heading along
  // the shorter arc).
  static Pose2D Blend(const Pose2D& a, const Pose2D& b, double gain);

 private:
  void StartRun();
  Pose2D Reanchor(const Pose2D& pose);
  void StartRecovery(const Scan& scan);
  // Whether filter estimate e, explaining the scan, contradicts the
  // odometry's pose in the map (the surprise of the header comment).
  bool Contradicts(const localisation::FilterEstimate& e, double likelihood, const Pose2D& odometry_in_map,
                   double odometry_likelihood) const;

  std::shared_ptr<const localisation::PlaceMap> map_;
  localisation::FilterOptions options_;
  uint64_t seed_;
  TaughtWay taught_way_;
  WallAlignedOdometry frame_;
  std::unique_ptr<localisation::PlaceLocaliser> localiser_;
  std::optional<localisation::FilterEstimate> estimate_;
  std::optional<Pose2D> anchor_;
  Pose2D start_w_;                  // W at the run's first step
  std::optional<Pose2D> onset_w_;   // W at the onset of a surprise
  double reference_likelihood_ = 0.0;
  int start_steps_ = 0;
  int onset_steps_ = 0;
  std::optional<Pose2D> last_odometry_;
  std::unique_ptr<localisation::ParticleFilter> recovery_;
  std::vector<Pose2D> recovery_priors_;  // in the map
  int recovery_steps_ = 0;
  std::optional<double> last_run_time_s_;
  int runs_ = 0;
  int scans_ = 0;
  int confident_steps_ = 0;
  int surprise_steps_ = 0;
  int reanchors_ = 0;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_FEATURES_ANCHORED_WALL_ODOMETRY_H_
